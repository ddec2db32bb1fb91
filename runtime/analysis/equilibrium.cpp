#include "runtime/analysis/equilibrium.h"

#include <stdexcept>

namespace sinew {

EquilibriumEquations::EquilibriumEquations(const StaticModel& m, Eigen::VectorXd p_,
                                           Eigen::VectorXd lengths, bool constrained)
    : model(m), p(std::move(p_)), target_lengths(std::move(lengths)), constrained_(constrained) {
  const int ni = static_cast<int>(model.inextensible_cables().size());
  if (p.size() != model.np())
    throw std::invalid_argument("equilibrium: p has " + std::to_string(p.size()) +
                                " entries, the model has np = " + std::to_string(model.np()));
  if (constrained_ && target_lengths.size() != ni)
    throw std::invalid_argument("equilibrium: " + std::to_string(target_lengths.size()) +
                                " target lengths given for " + std::to_string(ni) +
                                " inextensible cables");
  pf_.resize(model.np());
  lengths_.resize(model.ncables());
  Jq_.resize(model.nq(), model.nq());
  Jl_.resize(model.ncables(), model.nq());
}

int EquilibriumEquations::size() const {
  return model.nq() + (constrained_ ? static_cast<int>(model.inextensible_cables().size()) : 0);
}

Eigen::VectorXd EquilibriumEquations::p_at(const Eigen::VectorXd& x) const {
  Eigen::VectorXd pf = p;
  if (!constrained_) return pf;
  const auto& inext = model.inextensible_cables();
  for (size_t i = 0; i < inext.size(); ++i)
    pf[model.cable_param(inext[i])] = x[model.nq() + static_cast<int>(i)];
  return pf;
}

void EquilibriumEquations::fill_p(const Eigen::VectorXd& x) const {
  if (x.size() != size())
    throw std::invalid_argument("equilibrium: x has " + std::to_string(x.size()) +
                                " entries, the system has " + std::to_string(size()));
  pf_ = p;
  if (!constrained_) return;
  const auto& inext = model.inextensible_cables();
  for (size_t i = 0; i < inext.size(); ++i)
    pf_[model.cable_param(inext[i])] = x[model.nq() + static_cast<int>(i)];
}

// x holds q in its first nq entries, so x.data() is q for the kernels.
void EquilibriumEquations::residual(const Eigen::VectorXd& x, Eigen::VectorXd& F) const {
  const int n = model.nq();
  fill_p(x);
  F.resize(size());
  if (!constrained_) {
    model.potential_gradient(x.data(), p.data(), F.data());
    return;
  }
  model.static_residual(x.data(), pf_.data(), F.data());
  model.cable_lengths(x.data(), pf_.data(), lengths_.data());
  const auto& inext = model.inextensible_cables();
  for (size_t i = 0; i < inext.size(); ++i)
    F[n + static_cast<int>(i)] = lengths_[inext[i]] - target_lengths[static_cast<int>(i)];
}

void EquilibriumEquations::jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const {
  const int n = model.nq();
  fill_p(x);
  J.resize(size(), size());
  if (!constrained_) {
    model.potential_hessian(x.data(), p.data(), Jq_.data());
    J = Jq_;
    return;
  }
  J.setZero();
  model.static_residual_jacobian(x.data(), pf_.data(), Jq_.data());
  J.topLeftCorner(n, n) = Jq_;
  model.cable_length_jacobian(x.data(), pf_.data(), Jl_.data());
  const auto& inext = model.inextensible_cables();
  for (size_t i = 0; i < inext.size(); ++i) {
    const int c = n + static_cast<int>(i);
    J.block(0, c, n, 1) = Jl_.row(inext[i]).transpose();  // d residual / d F_i = grad l_i
    J.block(c, 0, 1, n) = Jl_.row(inext[i]);
  }
}

NonlinearSystem EquilibriumEquations::system() const {
  NonlinearSystem s;
  s.n = size();
  s.residual = [this](const Eigen::VectorXd& x, Eigen::VectorXd& F) { residual(x, F); };
  s.jacobian = [this](const Eigen::VectorXd& x, Eigen::MatrixXd& J) { jacobian(x, J); };
  return s;
}

EquilibriumResult describe_equilibrium(const EquilibriumEquations& eq,
                                       const NonlinearResult& solve) {
  const StaticModel& model = eq.model;
  const StaticModelInfo& info = model.info();
  const Eigen::VectorXd& x = solve.x;
  EquilibriumResult r;
  r.q = x.head(model.nq());
  r.p = eq.p_at(x);
  r.converged = solve.converged;
  r.iterations = solve.iterations;
  r.message = solve.message;
  Eigen::VectorXd F;
  eq.residual(x, F);
  r.residual = F.norm();

  const Eigen::VectorXd T = model.cable_tensions(r.q, r.p);
  std::string compression;
  for (int i = 0; i < model.ncables(); ++i) {
    r.tensions.push_back({info.cable_names[i], T[i], false});
    if (eq.constrained() && info.inextensible[i] && info.tension_only[i] && T[i] < 0)
      compression += (compression.empty() ? "" : "; ") + ("cable '" + info.cable_names[i] +
                     "' in compression (F = " + format_number(T[i]) +
                     " N): no equilibrium with this cable taut");
  }
  r.valid = r.converged && compression.empty();
  if (r.converged && !compression.empty()) r.message += "; " + compression;

  r.com = model.com(r.q, r.p);
  if (const auto support = model.support(r.p)) {
    const auto& s = *support;
    r.com_over_support = r.com.x() >= s[0] && r.com.x() <= s[1];
    if (!*r.com_over_support)
      r.warnings.push_back("centre of mass x = " + format_number(r.com.x()) +
                           " m is outside the support [" + format_number(s[0]) + ", " +
                           format_number(s[1]) + "] m");
  }
  return r;
}

namespace {

// Solves, then removes pushing tension-only elastic cables one at a time (the most negative
// first) and puts back removed cables that would be stretched, until the set settles.
EquilibriumResult solve_with_slack(EquilibriumEquations& eq, Eigen::VectorXd x,
                                   const EquilibriumOptions& opt, const std::string& label) {
  const StaticModel& model = eq.model;
  const StaticModelInfo& info = model.info();
  const int nc = model.ncables();
  std::vector<bool> removed(nc, false);
  std::vector<double> pushing(nc, 0);  // the tension a removed cable would carry, N
  int iterations = 0;
  const int max_rounds = 2 * nc + 2;
  for (int round = 0;; ++round) {
    NonlinearResult s = solve_nonlinear(eq.system(), x, opt.solver);
    iterations += s.iterations;
    s.iterations = iterations;
    x = s.x;
    int change = -1;
    if (s.converged && opt.release_slack) {
      // tensions with every removed cable taut again: what each one would carry here
      Eigen::VectorXd p_all = eq.p_at(x);
      for (int i = 0; i < nc; ++i)
        if (removed[i]) p_all[model.cable_param(i)] = 1;
      const Eigen::VectorXd T = model.cable_tensions(x.head(model.nq()), p_all);
      double worst = -opt.slack_tol;
      for (int i = 0; i < nc; ++i)
        if (!info.inextensible[i] && info.tension_only[i] && !removed[i] &&
            eq.p[model.cable_param(i)] != 0 && T[i] < worst)
          worst = T[i], change = i;
      if (change < 0) {
        double best = opt.slack_tol;
        for (int i = 0; i < nc; ++i)
          if (removed[i] && T[i] > best) best = T[i], change = i;
      }
      if (change >= 0) {
        if (!removed[change]) pushing[change] = T[change];
        removed[change] = !removed[change];
        eq.p[model.cable_param(change)] = removed[change] ? 0 : 1;
      }
    }
    if (change < 0 || round + 1 >= max_rounds) {
      EquilibriumResult r = describe_equilibrium(eq, s);
      r.message = label + ": " + r.message;
      for (int i = 0; i < nc; ++i) {
        if (!removed[i]) continue;
        r.tensions[i].slack = true;
        r.slack_cables.push_back(info.cable_names[i]);
        r.warnings.push_back("cable '" + info.cable_names[i] + "' went slack (it would carry " +
                             format_number(pushing[i]) + " N); removed and re-solved");
      }
      if (change >= 0) {
        r.valid = false;
        r.message += "; the set of slack cables did not settle after " +
                     std::to_string(max_rounds) + " solves";
      }
      return r;
    }
  }
}

}  // namespace

EquilibriumResult solve_equilibrium(const StaticModel& model, const EquilibriumInput& in,
                                    const EquilibriumOptions& opt) {
  EquilibriumEquations eq(model, in.p, in.target_lengths, true);
  const int n = model.nq(), ni = static_cast<int>(model.inextensible_cables().size());
  if (in.q0.size() != n)
    throw std::invalid_argument("equilibrium: q0 has " + std::to_string(in.q0.size()) +
                                " entries, the model has nq = " + std::to_string(n));
  if (in.F0.size() != 0 && in.F0.size() != ni)
    throw std::invalid_argument("equilibrium: F0 has " + std::to_string(in.F0.size()) +
                                " entries for " + std::to_string(ni) + " inextensible cables");
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n + ni);
  x.head(n) = in.q0;
  if (in.F0.size() == ni) x.tail(ni) = in.F0;
  return solve_with_slack(eq, x, opt, "static equilibrium");
}

EquilibriumResult solve_critical_point(const StaticModel& model, const Eigen::VectorXd& p,
                                       const Eigen::VectorXd& q0, const EquilibriumOptions& opt) {
  EquilibriumEquations eq(model, p, Eigen::VectorXd(0), false);
  if (q0.size() != model.nq())
    throw std::invalid_argument("critical point: q0 has " + std::to_string(q0.size()) +
                                " entries, the model has nq = " + std::to_string(model.nq()));
  std::string ignored;
  for (int c : model.inextensible_cables()) {
    eq.p[model.cable_param(c)] = 0;
    ignored += (ignored.empty() ? "'" : ", '") + model.info().cable_names[c] + "'";
  }
  EquilibriumResult r = solve_with_slack(eq, q0, opt, "critical point");
  if (!ignored.empty())
    r.warnings.insert(r.warnings.begin(), "inextensible cables " + ignored +
                                              " ignored (not part of the potential)");
  return r;
}

}  // namespace sinew
