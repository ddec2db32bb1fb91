#include "compiler/cli/session.h"

#include <cmath>
#include <iostream>
#include <sstream>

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

std::vector<std::string> switch_warnings(const Session& s, const std::vector<double>& q,
                                         const std::vector<double>& p, double tol) {
  const KernelModel& m = *s.model;
  const int k = m.find("cable_wrap_angles");
  if (k < 0) return {};
  std::vector<double> angle(static_cast<size_t>(m.shape(k).size()));
  m.eval(k, q.data(), nullptr, p.data(), angle.data());
  std::vector<std::string> names;  // the kernel's rows: every wrap, cables in spec order
  const Mechanism& mech = *s.spec.mech;
  for (const Cable& c : mech.cables)
    for (const PathElement& e : c.path)
      if (e.kind == PathElement::Kind::Wrap) names.push_back(c.name + "' on pulley '" +
                                                             mech.pulleys[e.pulley].name);
  std::vector<std::string> out;
  for (size_t i = 0; i < angle.size() && i < names.size(); ++i)
    if (std::isfinite(angle[i]) && std::fabs(angle[i]) <= tol) {
      std::ostringstream w;
      w << "cable '" << names[i] << "' is on its lift-off switch (wrap angle " << angle[i]
        << " rad): the cable is about to leave or meet the pulley, the length is C1 there but "
           "its curvature jumps, so stiffness and stability hold on one side only";
      out.push_back(w.str());
    }
  return out;
}

ModelLabels labels_of(const KernelSet& ks) {
  ModelLabels l;
  for (const Kernel& k : ks.kernels) l.kernels[k.name] = KernelLabels{k.row_names, k.col_names};
  for (const auto& [key, values] : ks.meta)
    if (key == "cables") l.cables = values;
  return l;
}

}  // namespace sinew::cli
