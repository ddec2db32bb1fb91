// Checked access to YAML nodes. Every read names the spec element ("body 'tibia'") and
// throws UserError at the node's line:column when the shape is wrong, so resolve() never
// touches a node it has not checked.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "compiler/diagnostics.h"

namespace sinew {

struct MapEntry {
  std::string key;
  YAML::Node key_node;
  YAML::Node value;
};

// The entries of a mapping in file order. Throws when `node` is not a mapping, a key is not
// a plain scalar, or a key repeats (yaml-cpp 0.7 keeps both copies and would silently use
// the first). `what` names the expected thing for the message, e.g. "'parameters'".
std::vector<MapEntry> map_entries(const YAML::Node& node, const std::string& file,
                                  const std::string& element, const std::string& what);

// A mapping whose keys must all be in `allowed`: a misspelt key is an error whose hint
// lists the allowed keys.
class MapReader {
 public:
  MapReader(const YAML::Node& node, const std::string& file, std::string element,
            const std::vector<std::string>& allowed, const std::string& what);

  bool has(const std::string& key) const;
  // the value, or an undefined node when the key is absent
  YAML::Node get(const std::string& key) const;
  // the value; throws "missing 'key'" at the mapping when absent
  YAML::Node required(const std::string& key, const std::string& hint) const;

  SourceLoc loc() const;
  const std::string& element() const { return element_; }
  const std::string& file() const { return file_; }
  void set_element(std::string element) { element_ = std::move(element); }

 private:
  YAML::Node node_;
  std::string file_, element_;
  std::vector<MapEntry> entries_;
};

// letters, digits and '_', not starting with a digit
bool is_identifier(const std::string& s);

// A non-empty scalar; `what` names it in the message ("'parent'").
std::string read_string(const YAML::Node& node, const std::string& file, const std::string& element,
                        const std::string& what);
// A scalar that is a C identifier (names end up in generated code).
std::string read_name(const YAML::Node& node, const std::string& file, const std::string& element,
                      const std::string& what);
// true or false
bool read_bool(const YAML::Node& node, const std::string& file, const std::string& element,
               const std::string& what);
// Throws unless `node` is a sequence.
void expect_sequence(const YAML::Node& node, const std::string& file, const std::string& element,
                     const std::string& what, const std::string& hint);

}  // namespace sinew
