#include "compiler/cli/static_session.h"

#include <iostream>
#include <limits>

#include "compiler/cli/cli_util.h"
#include "compiler/open_model.h"
#include "runtime/analysis/result_json.h"

namespace sinew::cli {

namespace {

std::string cable_list(const StaticModel& m) {
  std::string names;
  for (const std::string& n : m.info().cable_names) names += (names.empty() ? "" : ", ") + n;
  return names.empty() ? "(none)" : names;
}

}  // namespace

std::string StaticSession::q_list() const {
  std::string names;
  for (const std::string& n : q_names()) names += (names.empty() ? "" : ", ") + n;
  return names;
}

StaticSession open_static_session(const std::string& path, const std::vector<std::string>& set) {
  const std::map<std::string, double> assignments = parse_assignments(set, "--set");
  return static_session(open_session(path, assignments, Backend::Jit, false), assignments, path);
}

StaticSession static_session(Session session, const std::map<std::string, double>& set,
                             const std::string& path) {
  StaticSession s;
  s.set = set;
  s.session = std::move(session);
  StaticModelInfo info = add_joint_ranges(static_model_info(s.kernels()), s.mech());
  try {
    s.statics = std::make_unique<StaticModel>(s.kernels(), info);
    s.checked_kernels = std::make_shared<const CheckedKernelModel>(
        s.session.model, labels_of(*s.session.model));
    s.checked = std::make_unique<StaticModel>(*s.checked_kernels, info);
  } catch (const std::runtime_error& e) {
    throw UserError({path, 0, 0}, "model '" + s.kernels().name() + "'",
                    std::string("cannot run static analyses: ") + e.what(),
                    "static analyses need a planar spec with the static kernels");
  }
  s.p = Eigen::Map<const Eigen::VectorXd>(s.session.p.data(),
                                          static_cast<Eigen::Index>(s.session.p.size()));
  const std::vector<double>& ref = s.mech().reference_q;
  s.reference_q = Eigen::VectorXd::Zero(s.statics->nq());
  for (int i = 0; i < s.statics->nq() && i < static_cast<int>(ref.size()); ++i)
    s.reference_q[i] = ref[i];
  const int nq = s.statics->nq();
  const double inf = std::numeric_limits<double>::infinity();
  s.ranges.lo = Eigen::VectorXd::Constant(nq, -inf);
  s.ranges.hi = Eigen::VectorXd::Constant(nq, inf);
  s.ranges.angle.assign(static_cast<size_t>(nq), false);
  s.ranges.names = s.q_names();
  for (int i = 0; i < nq && i < static_cast<int>(s.mech().coords.size()); ++i)
    s.ranges.angle[i] = s.mech().coords[i].unit == "rad";
  if (info.q_lower.size() == nq) {  // the spec's ranges, as the runtime's NLPs see them
    s.ranges.lo = info.q_lower;
    s.ranges.hi = info.q_upper;
  }
  return s;
}

void review_equilibrium(const StaticSession& s, const Eigen::VectorXd& start,
                        EquilibriumResult& r) {
  if (r.q.size() != s.statics->nq()) return;
  for (const std::string& w : full_turn_warnings(s.ranges, start, r.q)) r.warnings.push_back(w);
  const std::vector<double> q(r.q.data(), r.q.data() + r.q.size()),
      p(r.p.data(), r.p.data() + r.p.size());
  if (r.p.size() == s.statics->np())
    for (const std::string& w : switch_warnings(s.session, q, p)) r.warnings.push_back(w);
  const Eigen::VectorXd wrapped = wrap_for_report(s.ranges, r.q, s.reference_q);
  if (wrapped != r.q) {
    r.q_solver = r.q;
    r.q = wrapped;
  }
  if (!r.converged) return;
  r.outside_range = outside_ranges(s.ranges, r.q);
  if (!r.outside_range.empty()) {
    r.valid = false;
    std::string list;
    for (const std::string& o : r.outside_range) list += (list.empty() ? "" : "; ") + o;
    r.message += "; outside the joint ranges: " + list +
                 " (--respect-ranges solves with the ranges as bounds)";
  }
}

Eigen::VectorXd parse_configuration(const StaticSession& s, const std::string& text,
                                    const std::string& flag) {
  const std::vector<double> v = parse_vector(text, flag);
  const int nq = s.statics->nq();
  if (static_cast<int>(v.size()) != nq)
    throw UserError({}, flag,
                    "model '" + s.kernels().name() + "' has " + std::to_string(nq) +
                        " coordinates (" + s.q_list() + "), got " + std::to_string(v.size()) +
                        " values",
                    "give " + flag + " as " + std::to_string(nq) + " comma-separated numbers");
  return Eigen::Map<const Eigen::VectorXd>(v.data(), nq);
}

int find_cable(const StaticSession& s, const std::string& name, const std::string& option) {
  const auto& names = s.statics->info().cable_names;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  throw UserError({}, option + " " + name,
                  "model '" + s.kernels().name() + "' has no cable '" + name + "'",
                  "known cables: " + cable_list(*s.statics));
}

Eigen::VectorXd held_lengths(const StaticSession& s, const std::vector<std::string>& lengths,
                             std::ostream& notes, int skip) {
  const StaticModel& m = *s.statics;
  std::map<int, double> given;
  for (const auto& [name, length] : parse_assignments(lengths, "--cable")) {
    const int c = find_cable(s, name, "--cable");
    if (!m.info().inextensible[c])
      throw UserError({}, "--cable " + name,
                      "cable '" + name + "' is elastic: its length follows from the equilibrium",
                      "change its rest length or stiffness with --set");
    if (c == skip)
      throw UserError({}, "--cable " + name,
                      "the length of cable '" + name + "' is already set by --vary",
                      "give it in one option only");
    if (!(length > 0))
      throw UserError({}, "--cable " + name, "a cable length must be positive (m)");
    given[c] = length;
  }
  const auto& inext = m.inextensible_cables();
  const Eigen::VectorXd at_ref = s.checked->cable_lengths(s.reference_q, s.p);
  Eigen::VectorXd out(static_cast<Eigen::Index>(inext.size()));
  for (size_t i = 0; i < inext.size(); ++i) {
    const int c = inext[i];
    out[static_cast<Eigen::Index>(i)] = given.count(c) ? given[c] : at_ref[c];
    if (!given.count(c) && c != skip)
      notes << "sinew: cable '" << m.info().cable_names[c] << "' held at "
            << format_number(at_ref[c]) << " m, its length at the spec's reference_q (give --cable "
            << m.info().cable_names[c] << "=LENGTH to choose)\n";
  }
  return out;
}

std::map<int, double> parse_stiffnesses(const StaticSession& s,
                                        const std::vector<std::string>& items) {
  std::map<int, double> out;
  for (const auto& [name, k] : parse_assignments(items, "--stiffness")) {
    const int c = find_cable(s, name, "--stiffness");
    if (!s.statics->info().inextensible[c])
      throw UserError({}, "--stiffness " + name,
                      "cable '" + name + "' is elastic: its stiffness is part of the potential",
                      "change it with --set on its stiffness parameter");
    if (!(k >= 0)) throw UserError({}, "--stiffness " + name, "a stiffness must be >= 0 (N/m)");
    out[c] = k;
  }
  return out;
}

Eigen::MatrixXd cable_stiffness(const StaticSession& s, const std::map<int, double>& stiffness,
                                const Eigen::VectorXd& q, const Eigen::VectorXd& p) {
  const Eigen::MatrixXd J = s.checked->cable_length_jacobian(q, p);
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(q.size(), q.size());
  for (const auto& [c, k] : stiffness) K += k * J.row(c).transpose() * J.row(c);
  return K;
}

Eigen::VectorXd tension_guess(const StaticSession& s, const Eigen::VectorXd& q0,
                              const Eigen::VectorXd& p) {
  const StaticModel& m = *s.checked;  // a guess where a cable has no geometry is an error
  const auto& inext = m.inextensible_cables();
  if (inext.empty()) return {};
  Eigen::VectorXd pz = p;
  for (int c : inext) pz[m.cable_param(c)] = 0;  // the gradient without the cable forces
  const Eigen::MatrixXd J = m.cable_length_jacobian(q0, pz);
  Eigen::MatrixXd Ji(static_cast<Eigen::Index>(inext.size()), m.nq());
  for (size_t i = 0; i < inext.size(); ++i) Ji.row(static_cast<Eigen::Index>(i)) = J.row(inext[i]);
  const Eigen::VectorXd g = m.potential_gradient(q0, pz);
  return Ji.transpose().completeOrthogonalDecomposition().solve(-g);
}

nlohmann::json equilibrium_json(const StaticSession& s, const EquilibriumResult& r) {
  nlohmann::json j = to_json(r);
  j["coordinates"] = s.q_names();
  if (!r.converged) {
    j["last_iterate"] = j["q"];
    j["q"] = nullptr;
  }
  return j;
}

}  // namespace sinew::cli
