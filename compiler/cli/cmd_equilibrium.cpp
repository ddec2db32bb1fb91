// sinew equilibrium SPEC [--set n=v]... [--cable NAME=LENGTH]... [--guess q] [--json]:
// the static equilibrium of any spec. Inextensible cables are held at a length (their
// tensions are unknowns); elastic cables and springs act through the potential, so a spec
// without inextensible cables gets a critical point of U. Exit status 0 for a valid
// equilibrium, 3 when the solve did not converge or gives no physical equilibrium.
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "compiler/cli/analyses.h"
#include "compiler/cli/cli_util.h"
#include "compiler/cli/commands.h"

namespace sinew::cli {

namespace {

struct Opts {
  std::string spec;
  std::vector<std::string> set;
  EquilibriumArgs args;
  bool json = false;
};

void print_text(const StaticSession& s, const EquilibriumResult& r) {
  const Mechanism& mech = s.mech();
  std::cout << std::setprecision(10);
  std::cout << (!r.converged ? "last iterate (NOT an equilibrium: the solve did not converge)"
                : !r.valid   ? "q (NOT a valid equilibrium: see the last line)"
                             : "q")
            << ":\n";
  for (int i = 0; i < r.q.size(); ++i)
    std::cout << "  " << s.q_names()[i] << " = " << r.q[i] << ' '
              << (i < static_cast<int>(mech.coords.size()) ? mech.coords[i].unit : "") << '\n';
  if (!r.tensions.empty()) std::cout << "tensions (N):\n";
  for (const CableTension& t : r.tensions)  // + 0.0: a released cable prints 0, not -0
    std::cout << "  " << t.name << " = " << t.tension + 0.0 << (t.slack ? "  (slack: removed)" : "")
              << '\n';
  std::cout << "com = (" << r.com.x() << ", " << r.com.y() << ") m";
  if (const auto sup = s.statics->support(r.p.size() == s.statics->np() ? r.p : s.p))
    std::cout << ", x " << (r.com_over_support.value_or(false) ? "over" : "NOT over")
              << " the support [" << (*sup)[0] << ", " << (*sup)[1] << "]";
  for (const ActiveBound& b : r.active_bounds)
    std::cout << "\n" << b.coordinate << " held at its " << b.side << " bound " << b.value
              << " (the stop exerts " << format_number(b.reaction) << ")";
  if (r.q_solver.size() > 0) std::cout << "\n(angles wrapped for reading; as solved:" << [&] {
      std::ostringstream o;
      o << std::setprecision(10);
      for (int i = 0; i < r.q_solver.size(); ++i) o << ' ' << r.q_solver[i];
      return o.str();
    }() << ")";
  std::cout << "\nresidual = " << format_number(r.residual) << ", iterations = " << r.iterations
            << "\n"
            << r.message << '\n';
}

int run(const Opts& o) {
  const StaticSession s = open_static_session(o.spec, o.set);
  const EquilibriumResult r = run_equilibrium(s, o.args, std::cerr);
  if (o.json)
    std::cout << equilibrium_json(s, r).dump() << '\n';
  else
    print_text(s, r);
  return r.valid ? 0 : kNoResult;
}

}  // namespace

EquilibriumResult run_equilibrium(const StaticSession& s, const EquilibriumArgs& a,
                                  std::ostream& notes) {
  const StaticModel& m = *s.statics;
  const Eigen::VectorXd q0 =
      a.guess.empty() ? s.reference_q : parse_configuration(s, a.guess, "--guess");

  EquilibriumResult r;
  if (a.respect_ranges && !s.ranges.any())
    notes << "sinew: --respect-ranges: no joint of " << m.kernels().name()
          << " has a range; solving without bounds\n";
  if (a.respect_ranges && s.ranges.any()) {
    EquilibriumInput in;
    in.p = s.p;
    in.target_lengths =
        m.inextensible_cables().empty() ? Eigen::VectorXd(0) : held_lengths(s, a.cable, notes);
    if (m.inextensible_cables().empty() && !a.cable.empty()) held_lengths(s, a.cable, notes);
    in.q0 = q0;
    r = solve_bounded_equilibrium(m, in, s.ranges);
  } else if (m.inextensible_cables().empty()) {
    if (!a.cable.empty()) held_lengths(s, a.cable, notes);  // reports the unknown or elastic cable
    notes << "sinew: " << m.kernels().name()
          << " has no inextensible cable: solving for a critical point of the potential\n";
    r = solve_critical_point(m, s.p, q0);
  } else {
    EquilibriumInput in;
    in.p = s.p;
    in.target_lengths = held_lengths(s, a.cable, notes);
    in.q0 = q0;
    in.F0 = tension_guess(s, q0, s.p);
    r = solve_equilibrium(m, in);
  }
  review_equilibrium(s, q0, r);
  for (const std::string& w : r.warnings) notes << "sinew: warning: " << w << '\n';
  if (!r.converged)
    notes << "sinew: no equilibrium found: " << r.message << '\n';
  else if (!r.valid)
    notes << "sinew: not a valid equilibrium: " << r.message << '\n';
  return r;
}

Command add_equilibrium(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("equilibrium", "solve for the static equilibrium of a spec");
  sub->add_option("spec", o->spec, "spec file (YAML)")->required();
  sub->add_option("--set", o->set, "name=value for a parameter (repeatable)");
  sub->add_option("--cable", o->args.cable,
                  "NAME=LENGTH: hold inextensible cable NAME at LENGTH m (repeatable; default: "
                  "its length at reference_q)");
  sub->add_option("--guess", o->args.guess,
                  "initial configuration, comma-separated (default: reference_q)");
  sub->add_flag("--respect-ranges", o->args.respect_ranges,
                "solve with the joints' ranges as bounds (a local minimum of the potential "
                "on the box, SLSQP) and report the coordinates held at a bound");
  sub->add_flag("--json", o->json, "print one JSON document (docs/cli.md)");
  return {sub, [o] { return run(*o); }};
}

}  // namespace sinew::cli
