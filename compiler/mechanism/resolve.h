// The spec front end: YAML text -> checked Mechanism (pipeline stages parse + resolve).
// The spec format is documented in docs/spec.md. Every mistake in a spec is reported as a
// sinew::UserError with file:line:column, the element ("cable 'long'"), what is wrong and
// a hint; nothing is accepted silently.
#pragma once

#include <map>
#include <string>

#include "compiler/mechanism/mechanism.h"

namespace sinew {

struct LoadOptions {
  // --set name=value: replaces a parameter's definition by the number (same unit as the
  // spec's value). Unknown names are a UserError listing the known parameters.
  std::map<std::string, double> set;
};

// Reads and resolves the spec file at `path`; error locations name `path`.
Mechanism load_mechanism(const std::string& path, const LoadOptions& options = {});

// Resolves spec text; `file_name` is only used in error locations and Mechanism::file.
Mechanism parse_mechanism(const std::string& yaml_text, const std::string& file_name,
                          const LoadOptions& options = {});

// Human-readable summary for `sinew check`: counts, coordinates (actuated ones marked),
// parameters (symbolic ones marked), the body tree, pulleys, cables (path and model),
// springs, loops and contacts. Deterministic.
std::string summarize(const Mechanism& mechanism);

// The spec's spelling of a joint type: "revolute", "prismatic", "fixed", "planar_floating",
// "free".
const char* joint_type_name(JointType type);

}  // namespace sinew
