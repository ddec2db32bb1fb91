#include "compiler/spec/node_reader.h"

#include <algorithm>
#include <cctype>

#include "compiler/spec/spec_doc.h"
#include "compiler/spec/suggest.h"

namespace sinew {

static std::string join(const std::vector<std::string>& items) {
  std::string s;
  for (const std::string& item : items) s += (s.empty() ? "" : ", ") + item;
  return s;
}

std::vector<MapEntry> map_entries(const YAML::Node& node, const std::string& file,
                                  const std::string& element, const std::string& what) {
  if (!node.IsMap())
    throw UserError(loc_of(node, file), element,
                    what + " must be a mapping (key: value), found " + describe(node),
                    "write it as 'key: value' lines or as {key: value, ...}");
  std::vector<MapEntry> entries;
  for (const auto& kv : node) {
    if (!kv.first.IsScalar())
      throw UserError(loc_of(kv.first, file), element, "keys in " + what + " must be plain names",
                      "write 'name: value'");
    MapEntry entry{kv.first.Scalar(), kv.first, kv.second};
    for (const MapEntry& seen : entries)
      if (seen.key == entry.key)
        throw UserError(loc_of(kv.first, file), element,
                        "duplicate key '" + entry.key + "' in " + what + " (first at line " +
                            std::to_string(loc_of(seen.key_node, file).line) + ")",
                        "keep one '" + entry.key + ":' entry; YAML keys must be unique");
    entries.push_back(std::move(entry));
  }
  return entries;
}

MapReader::MapReader(const YAML::Node& node, const std::string& file, std::string element,
                     const std::vector<std::string>& allowed, const std::string& what)
    : node_(node), file_(file), element_(std::move(element)) {
  entries_ = map_entries(node, file, element_, what);
  for (const MapEntry& entry : entries_)
    if (std::find(allowed.begin(), allowed.end(), entry.key) == allowed.end())
      throw UserError(loc_of(entry.key_node, file_), element_,
                      "unknown key '" + entry.key + "' in " + what,
                      did_you_mean(entry.key, allowed) + "allowed keys: " + join(allowed));
}

bool MapReader::has(const std::string& key) const {
  for (const MapEntry& entry : entries_)
    if (entry.key == key) return true;
  return false;
}

YAML::Node MapReader::get(const std::string& key) const {
  for (const MapEntry& entry : entries_)
    if (entry.key == key) return entry.value;
  return YAML::Node(YAML::NodeType::Undefined);
}

YAML::Node MapReader::required(const std::string& key, const std::string& hint) const {
  if (!has(key)) throw UserError(loc(), element_, "missing '" + key + "'", hint);
  return get(key);
}

SourceLoc MapReader::loc() const { return loc_of(node_, file_); }

bool is_identifier(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string read_string(const YAML::Node& node, const std::string& file, const std::string& element,
                        const std::string& what) {
  if (!node.IsScalar() || node.Scalar().empty())
    throw UserError(loc_of(node, file), element,
                    what + " must be a plain name, found " + describe(node),
                    "write a plain name such as 'tibia'");
  return node.Scalar();
}

std::string read_name(const YAML::Node& node, const std::string& file, const std::string& element,
                      const std::string& what) {
  std::string name = read_string(node, file, element, what);
  if (!is_identifier(name))
    throw UserError(loc_of(node, file), element, what + " '" + name + "' is not a C identifier",
                    "use letters, digits and '_' only, not starting with a digit; names end up "
                    "in generated code");
  return name;
}

bool read_bool(const YAML::Node& node, const std::string& file, const std::string& element,
               const std::string& what) {
  bool value = false;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value))
    throw UserError(loc_of(node, file), element,
                    what + " must be true or false, found " + describe(node),
                    "write true or false");
  return value;
}

void expect_sequence(const YAML::Node& node, const std::string& file, const std::string& element,
                     const std::string& what, const std::string& hint) {
  if (!node.IsSequence())
    throw UserError(loc_of(node, file), element,
                    what + " must be a sequence, found " + describe(node), hint);
}

}  // namespace sinew
