#include "compiler/cli/session.h"

#include <cmath>
#include <iostream>
#include <sstream>

#include "compiler/diagnostics.h"
#include "compiler/open_model.h"

namespace sinew::cli {

std::map<std::string, double> folded_assignments(const Mechanism& mech,
                                                 const std::map<std::string, double>& set) {
  const std::vector<std::string> inputs = kernel_parameter_names(mech);
  auto is_input = [&](const std::string& n) {
    for (const auto& pn : inputs)
      if (pn == n) return true;
    return false;
  };
  std::map<std::string, double> folded;
  for (const auto& [name, value] : set)
    if (!is_input(name)) {
      if (mech.find_param(name) < 0) {
        std::string known;
        for (const auto& prm : mech.params) known += (known.empty() ? "" : ", ") + prm.name;
        for (const auto& pn : inputs) known += ", " + pn;
        throw UserError({}, "parameter '" + name + "'", "--set names an unknown parameter",
                        "known parameters: " + known);
      }
      folded[name] = value;
    }
  return folded;
}

Session open_session(const std::string& path, const std::map<std::string, double>& set,
                     Backend backend, bool verbose, DynamicsMode dynamics, std::ostream* notes) {
  Session s;
  OpenOptions opt;  // opt.linked stays null: the spec's own kernels, compiled
  opt.backend = backend;
  opt.verbose = verbose;
  opt.compile.build.dynamics = dynamics;
  auto mech = std::make_shared<Mechanism>(load_mechanism(path));
  opt.compile.load.set = folded_assignments(*mech, set);
  if (!opt.compile.load.set.empty()) {
    std::ostream& out = notes ? *notes : std::cerr;
    out << "sinew: recompiling " << path << " with folded parameter(s)";
    for (const auto& [name, value] : opt.compile.load.set) out << ' ' << name << '=' << value;
    out << " (declare them symbolic: true to change them without recompiling)\n";
    mech = std::make_shared<Mechanism>(load_mechanism(path, opt.compile.load));
  }
  s.model = open_model(*mech, opt);
  s.mech = std::move(mech);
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
  const Mechanism& mech = *s.mech;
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

ModelLabels labels_of(const KernelModel& model) {
  const ModelDescription& d = model.description();
  ModelLabels l;
  for (const KernelDescription& k : d.kernels)
    l.kernels[k.name] = KernelLabels{k.row_names, k.col_names};
  l.cables = d.cable_names;
  return l;
}

}  // namespace sinew::cli
