#include "runtime/analysis/joint_ranges.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/solvers/nlp.h"

namespace sinew {

namespace {

constexpr double kTurn = 2 * M_PI;

bool bounded(double v) { return std::isfinite(v); }

}  // namespace

bool JointRanges::any() const {
  for (Eigen::Index i = 0; i < lo.size(); ++i)
    if (bounded(lo[i]) || bounded(hi[i])) return true;
  return false;
}

Eigen::VectorXd wrap_for_report(const JointRanges& r, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& reference) {
  Eigen::VectorXd out = q;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!r.angle[static_cast<size_t>(i)] || !std::isfinite(q[i])) continue;
    const double lo = r.lo[i], hi = r.hi[i];
    if (bounded(lo) && bounded(hi)) {
      // the turn count that puts q nearest the middle of the range, then the nearest into it
      const double mid = 0.5 * (lo + hi);
      double v = q[i] - kTurn * std::round((q[i] - mid) / kTurn);
      if (v < lo && v + kTurn <= hi) v += kTurn;
      if (v > hi && v - kTurn >= lo) v -= kTurn;
      out[i] = v;
    } else {
      // a one-sided range reads from the side of its bound, else around the reference
      const double centre = bounded(lo) ? lo + M_PI : bounded(hi) ? hi - M_PI : reference[i];
      double v = q[i] - kTurn * std::round((q[i] - centre) / kTurn);
      if (v <= centre - M_PI) v += kTurn;  // (centre - pi, centre + pi]
      out[i] = v;
    }
  }
  return out;
}

std::vector<std::string> outside_ranges(const JointRanges& r, const Eigen::VectorXd& q,
                                        double tol) {
  std::vector<std::string> out;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!(q[i] < r.lo[i] - tol || q[i] > r.hi[i] + tol)) continue;
    out.push_back(r.names[static_cast<size_t>(i)] + " = " + format_number(q[i]) +
                  (r.angle[static_cast<size_t>(i)] ? " rad" : " m") + " is outside its range [" +
                  format_number(r.lo[i]) + ", " + format_number(r.hi[i]) + "]");
  }
  return out;
}

std::vector<std::string> full_turn_warnings(const JointRanges& r, const Eigen::VectorXd& start,
                                            const Eigen::VectorXd& q) {
  std::vector<std::string> out;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!r.angle[static_cast<size_t>(i)]) continue;
    const double moved = q[i] - start[i];
    if (!(std::fabs(moved) > kTurn)) continue;
    out.push_back("the solver turned " + r.names[static_cast<size_t>(i)] + " by " +
                  format_number(moved) + " rad (" + format_number(moved / kTurn) +
                  " turns) from its start " + format_number(start[i]) +
                  " rad: the answer is more than a full turn away (a cable that wraps a "
                  "pulley with wrap: always winds up on it); the reported angle is wrapped");
  }
  return out;
}

EquilibriumResult solve_bounded_equilibrium(const StaticModel& model, const EquilibriumInput& in,
                                            const JointRanges& ranges,
                                            const EquilibriumOptions& options) {
  const int n = model.nq();
  const std::vector<int>& inext = model.inextensible_cables();
  const int ni = static_cast<int>(inext.size());
  const StaticModelInfo& info = model.info();
  if (in.q0.size() != n || ranges.lo.size() != n || ranges.hi.size() != n)
    throw std::invalid_argument("bounded equilibrium: q0 and the ranges need nq entries");
  Eigen::VectorXd p = in.p;
  for (int c : inext) p[model.cable_param(c)] = 0;  // U alone; the cables are constraints

  NlpProblem prob;
  prob.n = n;
  prob.lower = ranges.lo;
  prob.upper = ranges.hi;
  prob.objective = [&](const Eigen::VectorXd& q, Eigen::VectorXd* grad) {
    if (grad) *grad = model.potential_gradient(q, p);
    return model.potential(q, p);
  };
  prob.n_eq = ni;
  prob.equality = [&](const Eigen::VectorXd& q, Eigen::VectorXd& c, Eigen::MatrixXd* jac) {
    const Eigen::VectorXd l = model.cable_lengths(q, p);
    const Eigen::MatrixXd J = jac ? model.cable_length_jacobian(q, p) : Eigen::MatrixXd();
    for (int i = 0; i < ni; ++i) {
      c[i] = l[inext[i]] - in.target_lengths[i];
      if (jac) jac->row(i) = J.row(inext[i]);
    }
  };
  NlpOptions nopt;
  nopt.max_evaluations = 5000;

  Eigen::VectorXd q = in.q0.cwiseMax(ranges.lo).cwiseMin(ranges.hi);
  std::vector<bool> removed(static_cast<size_t>(model.ncables()), false);
  std::vector<double> pushing(removed.size(), 0);
  NlpResult s;
  int evaluations = 0;
  const int max_rounds = 2 * model.ncables() + 2;
  bool settled = false;
  for (int round = 0; round < max_rounds; ++round) {
    s = solve_nlp(prob, q, nopt);
    evaluations += s.evaluations;
    q = s.x;
    int change = -1;
    if (options.release_slack) {
      Eigen::VectorXd p_all = p;
      for (int i = 0; i < model.ncables(); ++i)
        if (removed[i]) p_all[model.cable_param(i)] = 1;
      const Eigen::VectorXd T = model.cable_tensions(q, p_all);
      for (int i = 0; i < model.ncables(); ++i) {
        const bool slackable = !info.inextensible[i] && info.tension_only[i];
        if (slackable && !removed[i] && p[model.cable_param(i)] != 0 && T[i] < -options.slack_tol)
          change = i;
        else if (slackable && removed[i] && T[i] > options.slack_tol && change < 0)
          change = i;
      }
      if (change >= 0) {
        if (!removed[change]) pushing[change] = T[change];
        removed[change] = !removed[change];
        p[model.cable_param(change)] = removed[change] ? 0 : 1;
      }
    }
    if (change < 0) {
      settled = true;
      break;
    }
  }

  // multipliers from the equations of the coordinates off their bounds
  const Eigen::VectorXd g = model.potential_gradient(q, p);
  const Eigen::MatrixXd Jl = model.cable_length_jacobian(q, p);
  std::vector<int> free_rows;
  std::vector<bool> on_bound(static_cast<size_t>(n), false);
  for (int i = 0; i < n; ++i) {
    const double tol = 1e-9 * (1 + std::fabs(q[i]));
    on_bound[i] = std::fabs(q[i] - ranges.lo[i]) <= tol || std::fabs(q[i] - ranges.hi[i]) <= tol;
    if (!on_bound[i]) free_rows.push_back(i);
  }
  Eigen::VectorXd F = Eigen::VectorXd::Zero(ni);
  if (ni > 0 && !free_rows.empty()) {
    Eigen::MatrixXd A(static_cast<Eigen::Index>(free_rows.size()), ni);
    Eigen::VectorXd b(static_cast<Eigen::Index>(free_rows.size()));
    for (size_t k = 0; k < free_rows.size(); ++k) {
      for (int i = 0; i < ni; ++i) A(static_cast<Eigen::Index>(k), i) = Jl(inext[i], free_rows[k]);
      b[static_cast<Eigen::Index>(k)] = -g[free_rows[k]];
    }
    F = A.completeOrthogonalDecomposition().solve(b);
  }
  for (int i = 0; i < ni; ++i) p[model.cable_param(inext[i])] = F[i];
  const Eigen::VectorXd residual = model.static_residual(q, p);  // stop reactions on bounds

  EquilibriumResult r;
  r.q = q;
  r.p = p;
  r.iterations = evaluations;
  r.converged = s.success;
  double res2 = 0;
  for (int i : free_rows) res2 += residual[i] * residual[i];
  const Eigen::VectorXd l = model.cable_lengths(q, p);
  for (int i = 0; i < ni; ++i) res2 += std::pow(l[inext[i]] - in.target_lengths[i], 2);
  r.residual = std::sqrt(res2);
  const Eigen::VectorXd T = model.cable_tensions(q, p);
  std::string compression;
  for (int i = 0; i < model.ncables(); ++i) {
    r.tensions.push_back({info.cable_names[i], T[i], removed[i]});
    if (removed[i]) {
      r.slack_cables.push_back(info.cable_names[i]);
      r.warnings.push_back("cable '" + info.cable_names[i] + "' went slack (it would carry " +
                           format_number(pushing[i]) + " N); removed and re-solved");
    }
    if (info.inextensible[i] && info.tension_only[i] && T[i] < 0)
      compression += (compression.empty() ? "" : "; ") +
                     ("cable '" + info.cable_names[i] + "' in compression (F = " +
                      format_number(T[i]) + " N): no equilibrium with this cable taut");
  }
  for (int i = 0; i < n; ++i) {
    if (!on_bound[i]) continue;
    const bool low = std::fabs(q[i] - ranges.lo[i]) <= std::fabs(q[i] - ranges.hi[i]);
    // -dU/dq - J^T F + Q_stop = 0: the stop carries the static residual
    r.active_bounds.push_back({ranges.names[i], low ? "lower" : "upper",
                               low ? ranges.lo[i] : ranges.hi[i], residual[i]});
  }
  r.message = "bounded equilibrium (joint ranges as bounds): " + s.message;
  r.valid = r.converged && compression.empty() && settled;
  if (!compression.empty()) r.message += "; " + compression;
  if (!settled) r.message += "; the set of slack cables did not settle";
  r.com = model.com(q, p);
  if (const auto support = model.support(p)) {
    const auto& sup = *support;
    r.com_over_support = r.com.x() >= sup[0] && r.com.x() <= sup[1];
  }
  return r;
}

StopsAtQ stops_at(const JointRanges& ranges, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& residual, double tol) {
  StopsAtQ out;
  out.mask.assign(static_cast<size_t>(q.size()), false);
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const bool at_lo = std::fabs(q[i] - ranges.lo[i]) <= tol,
               at_hi = !at_lo && std::fabs(q[i] - ranges.hi[i]) <= tol;
    if (!at_lo && !at_hi) continue;
    const std::string& name = ranges.names[static_cast<size_t>(i)];
    const double bound = at_lo ? ranges.lo[i] : ranges.hi[i];
    if (at_lo ? residual[i] > 0 : residual[i] < 0) {
      out.mask[static_cast<size_t>(i)] = true;
      out.held.push_back({name, at_lo ? "lower" : "upper", bound, residual[i]});
    } else if (residual[i] != 0) {
      out.pulling.push_back(name + " is on its " + (at_lo ? "lower" : "upper") + " bound " +
                            format_number(bound) + " but the stop would have to pull (" +
                            format_number(residual[i]) +
                            "): it does not hold the joint there, which is free in the verdict");
    }
  }
  return out;
}

std::vector<bool> held_coordinates(const JointRanges& ranges,
                                   const std::vector<ActiveBound>& active) {
  std::vector<bool> held(ranges.names.size(), false);
  for (const ActiveBound& b : active)
    for (size_t i = 0; i < ranges.names.size(); ++i)
      if (ranges.names[i] == b.coordinate)
        held[i] = b.side == "lower" ? b.reaction > 0 : b.reaction < 0;
  return held;
}

Eigen::MatrixXd free_block(const Eigen::MatrixXd& H, const std::vector<bool>& held) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index i = 0; i < H.rows(); ++i)
    if (!held[static_cast<size_t>(i)]) keep.push_back(i);
  const auto k = static_cast<Eigen::Index>(keep.size());
  Eigen::MatrixXd out(k, k);
  for (Eigen::Index a = 0; a < k; ++a)
    for (Eigen::Index b = 0; b < k; ++b) out(a, b) = H(keep[a], keep[b]);
  return out;
}

StabilityResult analyse_stability_on_stops(const Eigen::MatrixXd& H, const std::vector<bool>& held,
                                           const std::vector<std::string>& names,
                                           const StabilityOptions& options) {
  const int n = static_cast<int>(H.rows());
  if (static_cast<int>(held.size()) != n || static_cast<int>(names.size()) != n)
    throw std::invalid_argument("stability on stops: held and names need one entry per row of H");
  std::vector<int> index(static_cast<size_t>(n), -1);  // coordinate -> row of the free block
  std::string held_list;
  int k = 0;
  for (int i = 0; i < n; ++i) {
    if (held[i])
      held_list += (held_list.empty() ? "" : ", ") + names[i];
    else
      index[i] = k++;
  }
  StabilityOptions reduced = options;
  reduced.order.clear();
  for (int i : options.order)
    if (!held[i]) reduced.order.push_back(index[i]);
  if (k == 0) {
    StabilityResult r;
    r.eigenvalues = Eigen::VectorXd(0);
    r.min_eigenvalue = std::numeric_limits<double>::infinity();
    r.symmetric = r.stable = true;
    r.message = "every coordinate is held by its stop (" + held_list + ")";
    return r;
  }
  StabilityResult r = analyse_stability(free_block(H, held), reduced);
  for (int& i : r.order)  // back to coordinate indices
    for (int c = 0; c < n; ++c)
      if (index[c] == i) {
        i = c;
        break;
      }
  if (!held_list.empty()) r.message = "on the free coordinates (" + held_list +
                                      " held by the stops): " + r.message;
  return r;
}

}  // namespace sinew
