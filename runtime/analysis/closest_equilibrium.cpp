#include "runtime/analysis/closest_equilibrium.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "runtime/solvers/nonlinear.h"

namespace sinew {

ClosestEquilibriumResult closest_equilibrium(const StaticModel& model,
                                             const ClosestEquilibriumProblem& pr,
                                             const ClosestEquilibriumOptions& opt) {
  const int n = model.nq(), ng = static_cast<int>(pr.generators.size());
  const StaticModelInfo& info = model.info();
  std::vector<int> gen;
  for (const auto& name : pr.generators) gen.push_back(model.cable(name));
  for (int c : model.inextensible_cables())
    if (std::find(gen.begin(), gen.end(), c) == gen.end())
      throw std::invalid_argument("closest equilibrium: inextensible cable '" +
                                  info.cable_names[c] +
                                  "' must be listed as a force generator (its length "
                                  "constraint is not part of this problem)");
  if (pr.p.size() != model.np() || pr.q_ref.size() != n || pr.F_min.size() != ng ||
      (pr.W.size() != 0 && pr.W.cols() != n) || (pr.q0.size() != 0 && pr.q0.size() != n) ||
      (pr.F0.size() != 0 && pr.F0.size() != ng))
    throw std::invalid_argument(
        "closest equilibrium: sizes must be p: np, q_ref/q0: nq, W: r x nq, F_min/F0: one per "
        "generator");

  // generators act through F only: elastic ones leave U, inextensible ones leave nothing
  Eigen::VectorXd p = pr.p;
  for (int c : gen) p[model.cable_param(c)] = 0;
  const Eigen::MatrixXd W = pr.W.size() ? pr.W : Eigen::MatrixXd::Identity(n, n);
  const Eigen::MatrixXd WtW = W.transpose() * W;

  NlpProblem nlp;
  nlp.n = n + ng;
  nlp.objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd* grad) {
    const Eigen::VectorXd d = x.head(n) - pr.q_ref;
    if (grad) {
      grad->head(n) = 2 * WtW * d;
      grad->tail(ng).setZero();
    }
    return (W * d).squaredNorm();
  };
  nlp.n_eq = n;
  nlp.equality = [&](const Eigen::VectorXd& x, Eigen::VectorXd& c, Eigen::MatrixXd* jac) {
    const Eigen::VectorXd q = x.head(n), F = x.tail(ng);
    const Eigen::MatrixXd Jl = model.cable_length_jacobian(q, p);
    c = model.potential_gradient(q, p);
    for (int i = 0; i < ng; ++i) c += F[i] * Jl.row(gen[i]).transpose();
    if (!jac) return;
    const Eigen::MatrixXd Hl = model.cable_length_hessian(q, p);
    jac->leftCols(n) = model.potential_hessian(q, p);
    for (int i = 0; i < ng; ++i) {
      jac->leftCols(n) += F[i] * Hl.block(gen[i] * n, 0, n, n);
      jac->col(n + i) = Jl.row(gen[i]).transpose();
    }
  };
  nlp.lower = Eigen::VectorXd::Constant(n + ng, -HUGE_VAL);
  nlp.upper = Eigen::VectorXd::Constant(n + ng, HUGE_VAL);
  if (pr.q_lower.size() == n) nlp.lower.head(n) = pr.q_lower;
  if (pr.q_upper.size() == n) nlp.upper.head(n) = pr.q_upper;
  nlp.lower.tail(ng) = pr.F_min;
  const bool ranged = pr.joint_ranges && info.q_lower.size() == n && info.q_upper.size() == n;
  if (ranged) {
    nlp.lower.head(n) = nlp.lower.head(n).cwiseMax(info.q_lower);
    nlp.upper.head(n) = nlp.upper.head(n).cwiseMin(info.q_upper);
  }

  Eigen::VectorXd x0(n + ng);
  x0.head(n) = pr.q0.size() ? pr.q0 : pr.q_ref;
  for (int i = 0; i < ng; ++i)
    x0[n + i] = pr.F0.size() ? pr.F0[i] : (std::isfinite(pr.F_min[i]) ? pr.F_min[i] : 0.0);

  std::mt19937 rng(opt.seed);
  std::uniform_real_distribution<double> spread(-opt.start_spread, opt.start_spread);
  ClosestEquilibriumResult r;
  r.generators = pr.generators;
  NlpResult best;
  bool have = false;
  for (int s = 0; s <= opt.random_starts; ++s) {
    Eigen::VectorXd xs = x0;
    if (s > 0)
      for (int j = 0; j < n; ++j) xs[j] += spread(rng);
    NlpResult res = solve_nlp(nlp, xs, opt.nlp);
    ++r.starts;
    r.evaluations += res.evaluations;
    const bool better =
        !have || (res.success && !best.success) ||
        (res.success == best.success &&
         (res.success ? res.objective < best.objective
                      : res.constraint_violation < best.constraint_violation));
    if (better) best = res, have = true;
  }
  r.q = best.x.head(n);
  r.forces = best.x.tail(ng);
  r.objective = best.objective;
  Eigen::VectorXd c(n);
  nlp.equality(best.x, c, nullptr);
  r.residual = c.norm();
  r.success = best.success;
  r.message = "closest equilibrium: " + best.message +
              (r.starts > 1 ? " (best of " + std::to_string(r.starts) + " starts)" : "");
  for (int i = 0; ranged && i < n; ++i) {
    const double tol = 1e-9 * (1 + std::fabs(r.q[i]));
    const bool lo = std::fabs(r.q[i] - info.q_lower[i]) <= tol,
               hi = std::fabs(r.q[i] - info.q_upper[i]) <= tol;
    if (lo || hi)
      r.on_range_bounds.push_back(model.kernels().q_names()[i] + " at the " +
                                  (lo ? "lower" : "upper") + " end of its range (" +
                                  format_number(lo ? info.q_lower[i] : info.q_upper[i]) + ")");
  }
  for (const std::string& b : r.on_range_bounds) r.message += "; " + b;
  return r;
}

}  // namespace sinew
