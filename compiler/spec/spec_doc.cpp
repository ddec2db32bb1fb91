#include "compiler/spec/spec_doc.h"

#include <vector>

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

SpecDoc parse_spec_doc(const std::string& yaml_text, const std::string& file_name) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(yaml_text);
  } catch (const YAML::ParserException& e) {
    throw UserError(loc_of_mark(e.mark, file_name), "", "YAML syntax error: " + e.msg,
                    "check indentation, colons and closing brackets near this position");
  } catch (const YAML::Exception& e) {
    throw UserError(loc_of_mark(e.mark, file_name), "", "cannot read YAML: " + e.msg,
                    "check the file's YAML syntax");
  }
  const SourceLoc start{file_name, 1, 1};
  if (docs.empty() || docs[0].IsNull())
    throw UserError(start, "", "the spec is empty",
                    "a spec is a mapping with at least 'model:' and 'bodies:' (see docs/spec.md)");
  if (docs.size() > 1)
    throw UserError(loc_of(docs[1], file_name), "", "the file holds more than one YAML document",
                    "remove the second '---' document; one file describes one mechanism");
  if (!docs[0].IsMap())
    throw UserError(loc_of(docs[0], file_name), "",
                    "the spec must be a mapping, found " + describe(docs[0]),
                    "start the file with 'model: <name>' (see docs/spec.md)");
  return SpecDoc{file_name, docs[0]};
}

}  // namespace sinew
