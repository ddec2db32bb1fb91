// Opening a spec for a command: compile it, turn it into a runtime model, and apply --set.
// A --set of a kernel input (a symbolic parameter, F_<cable>, active_<cable>) only changes
// the parameter vector p; a --set of a folded parameter recompiles the spec with the new
// value (the JIT cache keeps one shared object per distinct source) and says so.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compiler/pipeline.h"

namespace sinew::cli {

struct Session {
  CompiledSpec spec;
  std::shared_ptr<KernelModel> model;
  std::vector<double> p;  // kernel parameters with the --set values applied
};

Session open_session(const std::string& path, const std::map<std::string, double>& set,
                     Backend backend, bool verbose);

}  // namespace sinew::cli
