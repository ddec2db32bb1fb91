#include "compiler/cli/session.h"

#include <iostream>

namespace sinew::cli {

Session open_session(const std::string& path, const std::map<std::string, double>& set,
                     Backend backend, bool verbose) {
  Session s;
  s.spec = compile_spec(path);
  const KernelInputs& in = s.spec.kernels.in;
  auto is_input = [&](const std::string& n) {
    for (const auto& pn : in.p_names)
      if (pn == n) return true;
    return false;
  };
  CompileOptions folded;
  for (const auto& [name, value] : set)
    if (!is_input(name)) {
      if (s.spec.mech->find_param(name) < 0) {
        std::string known;
        for (const auto& prm : s.spec.mech->params) known += (known.empty() ? "" : ", ") + prm.name;
        for (const auto& pn : in.p_names) known += ", " + pn;
        throw UserError({}, "parameter '" + name + "'", "--set names an unknown parameter",
                        "known parameters: " + known);
      }
      folded.load.set[name] = value;
    }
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

}  // namespace sinew::cli
