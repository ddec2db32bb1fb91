#include "compiler/spec/spec_doc.h"

#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace sinew {

static SourceLoc loc_of_mark(const YAML::Mark& mark, const std::string& file) {
  if (mark.is_null() || mark.line < 0) return SourceLoc{file, 0, 0};
  return SourceLoc{file, mark.line + 1, mark.column + 1};
}

SourceLoc loc_of(const YAML::Node& node, const std::string& file) {
  if (!node.IsDefined()) return SourceLoc{file, 0, 0};
  return loc_of_mark(node.Mark(), file);
}

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a sequence";
  return "'" + node.Scalar() + "'";
}

namespace {

// Counts the documents of a YAML stream and where the second one's root node is, without
// building nodes. YAML::LoadAll cannot be used: on some malformed input (a stray ',' at the
// top level) yaml-cpp 0.7's parser returns an empty document without consuming the token,
// so LoadAll loops forever, collecting null documents (found by fuzz/fuzz_spec).
class DocumentCounter : public YAML::EventHandler {
 public:
  int documents = 0;
  bool second_root_seen = false, second_root_null = false;
  YAML::Mark second_root;

  void OnDocumentStart(const YAML::Mark&) override { ++documents; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { root(m, true); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { root(m, false); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    root(m, false);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    root(m, false);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    root(m, false);
  }
  void OnMapEnd() override {}

 private:
  void root(const YAML::Mark& m, bool null) {
    if (documents != 2 || second_root_seen) return;
    second_root_seen = true;
    second_root_null = null;
    second_root = m;
  }
};

}  // namespace

SpecDoc parse_spec_doc(const std::string& yaml_text, const std::string& file_name) {
  std::vector<YAML::Node> docs;
  DocumentCounter counter;
  try {
    docs.push_back(YAML::Load(yaml_text));
    std::istringstream in(yaml_text);
    YAML::Parser parser(in);
    // at most two documents: the second one is an error either way
    for (int i = 0; i < 2 && parser.HandleNextDocument(counter); ++i) {
    }
  } catch (const YAML::ParserException& e) {
    throw UserError(loc_of_mark(e.mark, file_name), "", "YAML syntax error: " + e.msg,
                    "check indentation, colons and closing brackets near this position");
  } catch (const YAML::Exception& e) {
    throw UserError(loc_of_mark(e.mark, file_name), "", "cannot read YAML: " + e.msg,
                    "check the file's YAML syntax");
  }
  const SourceLoc start{file_name, 1, 1};
  if (counter.documents > 1) {
    // a null "document" that does not start at a document marker is a token the parser
    // could not place (yaml-cpp reports no error for it)
    const YAML::Mark& m = counter.second_root;
    const char at = m.pos >= 0 && static_cast<size_t>(m.pos) < yaml_text.size() ? yaml_text[m.pos] : '\0';
    if (counter.second_root_seen && counter.second_root_null && at != '\0' && at != '-' &&
        at != '.' && at != '\n' && at != '\r' && at != '#')
      throw UserError(loc_of_mark(m, file_name), "",
                      std::string("YAML syntax error: unexpected '") + at + "'",
                      "check indentation, commas, colons and closing brackets near this position");
    if (!docs.empty() && !docs[0].IsNull())
      throw UserError(counter.second_root_seen ? loc_of_mark(m, file_name) : start, "",
                      "the file holds more than one YAML document",
                      "remove the second '---' document; one file describes one mechanism");
  }
  if (docs.empty() || docs[0].IsNull())
    throw UserError(start, "", "the spec is empty",
                    "a spec is a mapping with at least 'model:' and 'bodies:' (see docs/spec.md)");
  if (!docs[0].IsMap())
    throw UserError(loc_of(docs[0], file_name), "",
                    "the spec must be a mapping, found " + describe(docs[0]),
                    "start the file with 'model: <name>' (see docs/spec.md)");
  return SpecDoc{file_name, docs[0]};
}

}  // namespace sinew
