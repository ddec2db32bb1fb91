// sinew stability SPEC --q ... [--set n=v]... [--order i,j,...] [--stiffness CABLE=K]... [--json]:
// the stiffness matrix at a configuration, its leading principal minors in a chosen order,
// its eigenvalues and the verdict (positive definite = strict local minimum).
//   H = potential_hessian + sum_i F_i d2 l_i/dq2 (inextensible cables, F_i = F_<cable> from
//       --set: the tension at that equilibrium) + sum_i K_i J_i^T J_i (--stiffness).
// Without --stiffness an inextensible cable is a constant force (a cable of negligible
// stiffness); the smallest stiffness that would make H definite is reported instead.
// --respect-ranges: a coordinate on a bound of its range whose stop pushes (carries the
// static residual into the range) is held by the stop: the verdict is on H over the free
// coordinates and the residual note on theirs; the held ones are listed with the reactions.
// Exit status 0 for either verdict.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>

#include "compiler/cli/analyses.h"
#include "compiler/cli/cli_util.h"
#include "compiler/cli/commands.h"
#include "runtime/analysis/result_json.h"
#include "runtime/analysis/stability.h"

namespace sinew::cli {

namespace {

struct Opts {
  std::string spec;
  std::vector<std::string> set;
  StabilityArgs args;
  bool json = false;
};

// A configuration this far from the static balance is probably not an equilibrium.
constexpr double kResidualNote = 1e-6;

// "2,1,q3": 1-based coordinate indices or coordinate names -> 0-based permutation.
std::vector<int> parse_order(const StaticSession& s, const std::string& text) {
  const int nq = s.statics->nq();
  std::vector<int> order;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    int index = -1;
    for (int i = 0; i < nq; ++i)
      if (s.q_names()[i] == item) index = i;
    if (index < 0 && !item.empty() && item.size() < 6 &&
        item.find_first_not_of("0123456789") == std::string::npos)
      index = std::stoi(item) - 1;
    if (index < 0 || index >= nq)
      throw UserError(
          {}, "--order " + text, "'" + item + "' is not a coordinate",
          "give 1-based indices 1.." + std::to_string(nq) + " or names (" + s.q_list() + ")");
    for (int seen : order)
      if (seen == index)
        throw UserError({}, "--order " + text, "coordinate '" + item + "' is given twice",
                        "give each coordinate once");
    order.push_back(index);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(order.size()) != nq)
    throw UserError(
        {}, "--order " + text,
        "expected all " + std::to_string(nq) + " coordinates, got " + std::to_string(order.size()),
        "give a permutation of " + s.q_list());
  return order;
}

nlohmann::json matrix_rows(const Eigen::MatrixXd& H) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < H.rows(); ++r) {
    nlohmann::json row = nlohmann::json::array();
    for (int c = 0; c < H.cols(); ++c) row.push_back(H(r, c));
    rows.push_back(row);
  }
  return rows;
}

// The text output, from the document (a null, a non-finite number, prints as nan).
void print_text(const StaticSession& s, const nlohmann::json& j) {
  auto num = [](const nlohmann::json& v) { return v.is_number() ? v.get<double>() : NAN; };
  const nlohmann::json& H = j["hessian"];
  std::cout << std::setprecision(10) << "stiffness matrix H (" << s.q_list() << "):\n";
  for (const nlohmann::json& row : H) {
    std::cout << ' ';
    for (const nlohmann::json& v : row) std::cout << "  " << std::setw(18) << num(v);
    std::cout << '\n';
  }
  std::cout << "leading principal minors (order";
  for (const nlohmann::json& n : j["order_names"]) std::cout << ' ' << n.get<std::string>();
  std::cout << "):\n";
  for (size_t k = 0; k < j["minors"].size(); ++k)
    std::cout << "  D" << k + 1 << " = " << num(j["minors"][k]) << '\n';
  std::cout << "eigenvalues:";
  for (const nlohmann::json& v : j["eigenvalues"]) std::cout << ' ' << num(v);
  std::cout << '\n'
            << (j["stable"].get<bool>() ? "stable: " : "NOT stable: ")
            << j["message"].get<std::string>() << '\n';
  for (const nlohmann::json& b : j.value("active_bounds", nlohmann::json::array()))
    std::cout << b["coordinate"].get<std::string>() << " held at its "
              << b["side"].get<std::string>() << " bound " << num(b["value"])
              << " (the stop exerts " << format_number(num(b["reaction"])) << ")\n";
  for (const nlohmann::json& o : j.value("outside_range", nlohmann::json::array()))
    std::cout << "NOT a valid configuration: " << o.get<std::string>() << '\n';
}

int run(const Opts& o) {
  const StaticSession s = open_static_session(o.spec, o.set);
  const nlohmann::json j = run_stability(s, o.args, std::cerr);
  if (o.json) {
    std::cout << j.dump() << '\n';
    return 0;
  }
  print_text(s, j);
  return 0;
}

}  // namespace

nlohmann::json run_stability(const StaticSession& s, const StabilityArgs& o, std::ostream& notes) {
  const StaticModel& m = *s.checked;  // every number printed comes from a checked evaluation
  const StaticModelInfo& info = m.info();
  if (o.q.empty())
    throw UserError({}, "--q", "a configuration is required",
                    "give " + std::to_string(m.nq()) + " comma-separated values (" + s.q_list() +
                        "), e.g. the q printed by sinew equilibrium");
  const Eigen::VectorXd q = parse_configuration(s, o.q, "--q");
  const std::map<int, double> stiffness = parse_stiffnesses(s, o.stiffness);
  StabilityOptions opt;
  if (!o.order.empty()) opt.order = parse_order(s, o.order);

  const Eigen::MatrixXd H0 = equilibrium_stiffness(m, q, s.p);
  const Eigen::MatrixXd H = H0 + cable_stiffness(s, stiffness, q, s.p);
  const Eigen::VectorXd q_report = wrap_for_report(s.ranges, q, s.reference_q);
  const Eigen::VectorXd static_res = m.static_residual(q, s.p);
  if (o.respect_ranges && !s.ranges.any())
    notes << "sinew: --respect-ranges: no joint of " << m.kernels().name()
          << " has a range; no coordinate is held\n";
  StopsAtQ stops;
  stops.mask.assign(static_cast<size_t>(m.nq()), false);
  if (o.respect_ranges) stops = stops_at(s.ranges, q_report, static_res);
  const StabilityResult st = o.respect_ranges
                                 ? analyse_stability_on_stops(H, stops.mask, s.q_names(), opt)
                                 : analyse_stability(H, opt);

  // how each cable enters H, and what it would take to make H definite
  const Eigen::VectorXd tension = m.cable_tensions(q, s.p);
  const Eigen::MatrixXd J = m.cable_length_jacobian(q, s.p);
  nlohmann::json cables = nlohmann::json::object();
  for (int c = 0; c < m.ncables(); ++c) {
    const std::string& name = info.cable_names[c];
    const std::string& force = m.kernels().p_names()[m.cable_param(c)];  // F_<cable>
    nlohmann::json jc = {{"tension", tension[c]}};
    if (!info.inextensible[c]) {
      jc["kind"] = "elastic";
      jc["treated_as"] = "elastic (in the potential)";
      if (info.tension_only[c] && tension[c] < 0)
        notes << "sinew: warning: elastic cable '" << name << "' pushes at q ("
              << format_number(tension[c]) << " N) but is in the potential; --set active_" << name
              << "=0 removes it\n";
    } else if (stiffness.count(c)) {
      jc["kind"] = "inextensible";
      jc["treated_as"] = "stiffness";
      jc["stiffness"] = stiffness.at(c);
    } else {
      jc["kind"] = "inextensible";
      jc["treated_as"] = "constant force";
      const MinStiffnessResult k = min_stiffness_for_definiteness(
          free_block(H, stops.mask), free_block(J.row(c).transpose() * J.row(c), stops.mask));
      jc["min_stiffness"] = k.exists ? nlohmann::json(k.k) : nlohmann::json();
      notes << "sinew: cable '" << name
            << "' is treated as a constant force F = " << format_number(tension[c])
            << " N (no stiffness), so the verdict holds for a "
            << "cable of negligible stiffness; --stiffness " << name << "=K adds K J^T J. "
            << (k.exists ? "H is positive definite for K > " + format_number(k.k) + " N/m"
                         : "no stiffness of this cable alone makes H positive definite")
            << '\n';
    }
    if (info.inextensible[c] && !s.set.count(force))
      notes << "sinew: warning: " << force << " not given: using " << format_number(tension[c])
            << " N; give --set " << force << "=F with the tension at this equilibrium "
            << "(sinew equilibrium prints it)\n";
    cables[name] = jc;
  }
  // the verdict is about an equilibrium: say so when q does not balance
  // (over the free coordinates: the stops carry the rest)
  double residual = 0;
  for (int i = 0; i < m.nq(); ++i)
    if (!stops.mask[i]) residual += static_res[i] * static_res[i];
  residual = std::sqrt(residual);
  if (residual > kResidualNote)
    notes << "sinew: warning: q is not a static equilibrium at these parameters (|static "
             "residual| = "
          << format_number(residual) << "); the verdict is about H at q only\n";

  // the joint ranges and the lift-off switches: the verdict is about q as given
  std::vector<std::string> warnings;
  {
    const std::vector<double> qv(q.data(), q.data() + q.size()),
        pv(s.p.data(), s.p.data() + s.p.size());
    warnings = switch_warnings(s.session, qv, pv);
  }
  for (const std::string& w : stops.pulling) warnings.push_back(w);
  const std::vector<std::string> outside = outside_ranges(s.ranges, q_report);
  for (const std::string& w : warnings) notes << "sinew: warning: " << w << '\n';
  for (const std::string& o : outside) notes << "sinew: not a valid configuration: " << o << '\n';

  std::vector<std::string> order_names;
  for (int i : st.order) order_names.push_back(s.q_names()[i]);
  nlohmann::json j = to_json(st);
  j["coordinates"] = s.q_names();
  j["q"] = std::vector<double>(q_report.data(), q_report.data() + q_report.size());
  if (q_report != q) j["q_given"] = std::vector<double>(q.data(), q.data() + q.size());
  j["valid"] = outside.empty();
  if (!outside.empty()) j["outside_range"] = outside;
  j["warnings"] = warnings;
  if (o.respect_ranges) {
    nlohmann::json held = nlohmann::json::array();
    for (const ActiveBound& b : stops.held)
      held.push_back({{"coordinate", b.coordinate},
                      {"side", b.side},
                      {"value", b.value},
                      {"reaction", b.reaction}});
    j["active_bounds"] = held;
  }
  j["order_names"] = order_names;
  j["min_eigenvalue"] = st.min_eigenvalue;
  j["hessian"] = matrix_rows(H);
  j["cables"] = cables;
  j["static_residual"] = residual;
  return j;
}

Command add_stability(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub =
      app.add_subcommand("stability", "minors, eigenvalues and verdict of the stiffness at q");
  sub->add_option("spec", o->spec, "spec file (YAML)")->required();
  sub->add_option("--q", o->args.q, "configuration, comma-separated (rad, m)");
  sub->add_option("--set", o->set,
                  "name=value for a parameter (repeatable); F_<cable> = tension of an "
                  "inextensible cable at this equilibrium");
  sub->add_option("--order", o->args.order,
                  "coordinate order of the minors: 1-based indices or names, comma-separated");
  sub->add_option("--stiffness", o->args.stiffness,
                  "CABLE=K: inextensible cable of stiffness K N/m, adds K J^T J (repeatable)");
  sub->add_flag("--respect-ranges", o->args.respect_ranges,
                "hold the coordinates on a bound whose stop pushes: the verdict is on the free "
                "coordinates");
  sub->add_flag("--json", o->json, "print one JSON document (docs/cli.md)");
  return {sub, [o] { return run(*o); }};
}

}  // namespace sinew::cli
