// SpecDoc: stage 1 of the pipeline, the spec file as raw YAML nodes that still know where
// they came from (yaml-cpp marks). resolve() turns it into a checked Mechanism.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "compiler/diagnostics.h"

namespace sinew {

struct SpecDoc {
  std::string file;  // for error locations
  YAML::Node root;   // a mapping (checked by parse_spec_doc)
};

// Parses YAML text. Throws UserError on a syntax error, an empty file, a file with more
// than one YAML document, or a top level that is not a mapping.
SpecDoc parse_spec_doc(const std::string& yaml_text, const std::string& file_name);

// 1-based location of `node` (yaml-cpp marks are 0-based); line 0 when yaml-cpp has none.
SourceLoc loc_of(const YAML::Node& node, const std::string& file);

// "a mapping", "a sequence", "nothing" or "'text'": what the user wrote, for messages.
std::string describe(const YAML::Node& node);

}  // namespace sinew
