#include "compiler/cli/session.h"

#include <iostream>

namespace sinew::cli {

std::map<std::string, double> folded_assignments(const CompiledSpec& spec,
                                                 const std::map<std::string, double>& set) {
  const KernelInputs& in = spec.kernels.in;
  auto is_input = [&](const std::string& n) {
    for (const auto& pn : in.p_names)
      if (pn == n) return true;
    return false;
  };
  std::map<std::string, double> folded;
  for (const auto& [name, value] : set)
    if (!is_input(name)) {
      if (spec.mech->find_param(name) < 0) {
        std::string known;
        for (const auto& prm : spec.mech->params) known += (known.empty() ? "" : ", ") + prm.name;
        for (const auto& pn : in.p_names) known += ", " + pn;
        throw UserError({}, "parameter '" + name + "'", "--set names an unknown parameter",
                        "known parameters: " + known);
      }
      folded[name] = value;
    }
  return folded;
}

Session open_session(const std::string& path, const std::map<std::string, double>& set,
                     Backend backend, bool verbose) {
  Session s;
  s.spec = compile_spec(path);
  CompileOptions folded;
  folded.load.set = folded_assignments(s.spec, set);
  if (!folded.load.set.empty()) {
    std::cerr << "sinew: recompiling " << path << " with folded parameter(s)";
    for (const auto& [name, value] : folded.load.set) std::cerr << ' ' << name << '=' << value;
    std::cerr << " (declare them symbolic: true to change them without recompiling)\n";
    s.spec = compile_spec(path, folded);  // unknown names are reported here
  }
  s.model = make_model(s.spec, backend, verbose);
  s.p = s.model->p_defaults();
  for (const auto& [name, value] : set) {
    const int i = s.model->find_param(name);
    if (i >= 0) s.p[i] = value;
  }
  return s;
}

ModelLabels labels_of(const KernelSet& ks) {
  ModelLabels l;
  for (const Kernel& k : ks.kernels) l.kernels[k.name] = KernelLabels{k.row_names, k.col_names};
  for (const auto& [key, values] : ks.meta)
    if (key == "cables") l.cables = values;
  return l;
}

}  // namespace sinew::cli
