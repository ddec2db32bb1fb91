#include "examples/linear_motor/redundancy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/solvers/nlp.h"

namespace sinew::linear_motor {
namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

bool contains(const std::array<int, 4>& set, int motor) {
  return std::find(set.begin(), set.end(), motor) != set.end();
}

double line(const Eigen::Vector4d& f0, const Eigen::Vector4d& n, int k, double t) {
  const double s = k % 2 ? -1 : 1;
  return s * (f0[k / 2] + t * n[k / 2]);
}

double slope(const Eigen::Vector4d& n, int k) { return (k % 2 ? -1 : 1) * n[k / 2]; }

double peak(const Eigen::Vector4d& f0, const Eigen::Vector4d& n, double t) {
  return (f0 + t * n).cwiseAbs().maxCoeff();
}

}  // namespace

Eigen::Vector4d null_vector(const LeverArms& A) {
  // n_k = (-1)^k det(A without column k): A n = 0 by Laplace expansion of [a_j; A] for each
  // row a_j (a matrix with a repeated row), exact and smooth in A
  Eigen::Vector4d n;
  for (int k = 0; k < 4; ++k) {
    Eigen::Matrix3d m;
    for (int c = 0, col = 0; c < 4; ++c)
      if (c != k) m.col(col++) = A.col(c);
    n[k] = (k % 2 ? -1 : 1) * m.determinant();
  }
  return n;
}

Eigen::Vector4d least_squares_forces(const LeverArms& A, const Eigen::Vector3d& tau) {
  return A.transpose() * (A * A.transpose()).ldlt().solve(tau);
}

MinimaxStep minimax_step(const Eigen::Vector4d& f0, const Eigen::Vector4d& n) {
  // Only the motors the null space moves take part: a motor alone on a joint (n_i = 0 in
  // four of the five sets) keeps its force whatever t, and with it in the max the optimum
  // would be a whole interval; minimising over the others picks one point of that interval,
  // is optimal for all four, and stays differentiable.
  const double big = n.cwiseAbs().maxCoeff();
  if (!(big > 0)) throw std::invalid_argument("minimax_step: n = 0");
  auto moved = [&](int k) { return std::abs(n[k / 2]) > 1e-12 * big; };
  auto moved_peak = [&](double t) {
    double g = -std::numeric_limits<double>::infinity();
    for (int k = 0; k < 8; ++k)
      if (moved(k)) g = std::max(g, line(f0, n, k, t));
    return g;
  };
  // that max is convex, piecewise linear and grows both ways: its minimum is at a crossing
  // of two of its lines; try them all (at most 28 pairs)
  MinimaxStep best;
  double best_moved = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 8; ++k)
    for (int l = k + 1; l < 8; ++l) {
      const double db = slope(n, k) - slope(n, l);
      if (!moved(k) || !moved(l) || db == 0) continue;
      const double t = (line(f0, n, l, 0) - line(f0, n, k, 0)) / db;
      const double g = moved_peak(t);
      if (g < best_moved) best_moved = g, best.t = t;
    }
  best.value = peak(f0, n, best.t);
  const double tol = 1e-12 * (1 + std::abs(best_moved));
  for (int k = 0; k < 8; ++k) {
    if (!moved(k) || line(f0, n, k, best.t) < best_moved - tol) continue;
    if (best.rising < 0 || slope(n, k) > slope(n, best.rising)) best.rising = k;
    if (best.falling < 0 || slope(n, k) < slope(n, best.falling)) best.falling = k;
  }
  return best;
}

Eigen::Vector4d minimax_forces(const LeverArms& A, const Eigen::Vector3d& tau,
                               Eigen::RowVector4d* row) {
  const Eigen::Vector4d f0 = least_squares_forces(A, tau), n = null_vector(A);
  const MinimaxStep s = minimax_step(f0, n);
  if (row) {
    // the two active lines stay equal, s_r F_r - s_f F_f = 0: with A F = Gamma a regular
    // system, since e n = slope_r - slope_f > 0
    row->setZero();
    (*row)[s.rising / 2] += s.rising % 2 ? -1 : 1;
    (*row)[s.falling / 2] -= s.falling % 2 ? -1 : 1;
  }
  return f0 + s.t * n;
}

const char* distribution_name(Distribution d) {
  return d == Distribution::kMinimax ? "minimax" : "least squares";
}

std::string RedundantArchitecture::label() const {
  std::string s;
  for (int m : motors) s += (s.empty() ? "" : ", ") + std::string(motor_name(m));
  return s;
}

std::vector<RedundantArchitecture> redundant_architectures() {
  std::vector<RedundantArchitecture> out;
  // drop one motor of the five, in reverse order so the first set drops Mh
  for (int drop = kMotorTypes - 1; drop >= 0; --drop) {
    RedundantArchitecture r;
    for (int m = 0, i = 0; m < kMotorTypes; ++m)
      if (m != drop) r.motors[static_cast<size_t>(i++)] = m;
    bool spans = false;
    for (const Architecture& a : architectures())
      spans = spans || std::all_of(a.motors.begin(), a.motors.end(),
                                   [&](int m) { return contains(r.motors, m); });
    if (!spans) continue;
    r.number = static_cast<int>(out.size()) + 1;
    out.push_back(r);
  }
  return out;
}

RedundantDesigner::RedundantDesigner(const LegDesigner& base)
    : base_(base),
      k_jac_(base.kernels().require("motor_length_jacobian")),
      k_jac_dp_(base.kernels().require("motor_length_jacobian_dp")) {}

LeverArms RedundantDesigner::lever_arms(const RedundantArchitecture& arch,
                                        const Eigen::VectorXd& p, size_t sample) const {
  RowMat J(kMotorTypes, 3);
  const double qd0[3] = {0, 0, 0};
  base_.kernels().eval(k_jac_, base_.samples()[sample].q.data(), qd0, p.data(), J.data());
  LeverArms A;
  for (int i = 0; i < 4; ++i) A.col(i) = J.row(arch.motors[static_cast<size_t>(i)]).transpose();
  return A;
}

Eigen::MatrixXd RedundantDesigner::forces(const RedundantArchitecture& arch,
                                          const Eigen::VectorXd& p, Distribution dist) const {
  const std::vector<DesignSample>& D = base_.samples();
  Eigen::MatrixXd F(static_cast<Eigen::Index>(D.size()), 4);
  for (size_t t = 0; t < D.size(); ++t) {
    const LeverArms A = lever_arms(arch, p, t);
    F.row(static_cast<Eigen::Index>(t)) =
        (dist == Distribution::kMinimax ? minimax_forces(A, D[t].tau)
                                        : least_squares_forces(A, D[t].tau))
            .transpose();
  }
  return F;
}

double RedundantDesigner::lower_bound(const RedundantArchitecture& arch) const {
  Eigen::Vector3d tau_max = Eigen::Vector3d::Zero();
  for (const DesignSample& s : base_.samples()) tau_max = tau_max.cwiseMax(s.tau.cwiseAbs());
  double lb = 0;
  for (int j = 0; j < 3; ++j) {
    int k = 0;
    for (int m : arch.motors)
      for (int s : spanned_joints(m)) k += s == j;
    if (k > 0) lb = std::max(lb, tau_max[j] / (base_.options().r_distal * k));
  }
  return lb;
}

RedundantResult RedundantDesigner::evaluate(const RedundantArchitecture& arch,
                                            const Eigen::VectorXd& p, Distribution dist) const {
  RedundantResult r;
  r.arch = arch;
  r.distribution = dist;
  r.lower_bound = lower_bound(arch);
  const Eigen::MatrixXd F = forces(arch, p, dist);
  const std::vector<DesignSample>& D = base_.samples();
  r.motors.resize(4);
  for (int i = 0; i < 4; ++i) {
    MotorDesign& m = r.motors[static_cast<size_t>(i)];
    m.motor = arch.motors[static_cast<size_t>(i)];
    m.names = base_.motor_params(m.motor);
    for (const std::string& n : m.names) m.values.push_back(p[base_.param(n)]);
    m.c1 = F.col(i).cwiseAbs().maxCoeff();
  }
  r.min_rank_margin = std::numeric_limits<double>::infinity();
  for (size_t t = 0; t < D.size(); ++t) {
    const LeverArms A = lever_arms(arch, p, t);
    // sigma_3(A)^2: the smallest eigenvalue of A A^T (ascending order)
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(A * A.transpose(),
                                                             Eigen::EigenvaluesOnly);
    r.min_rank_margin = std::min(r.min_rank_margin, std::sqrt(std::max(0.0, eig.eigenvalues()[0])));
    for (int i = 0; i < 4; ++i) {
      const double f = F(static_cast<Eigen::Index>(t), i);
      MotorDesign& m = r.motors[static_cast<size_t>(i)];
      m.c2 += D[t].weight * f * f;
      m.max_speed = std::max(m.max_speed, std::abs(A.col(i).dot(D[t].qd)));
    }
  }
  for (const MotorDesign& m : r.motors) r.c1 = std::max(r.c1, m.c1), r.c2 += m.c2;
  return r;
}

Eigen::VectorXd RedundantDesigner::params(const RedundantResult& r) const {
  Eigen::VectorXd p = base_.defaults();
  for (const MotorDesign& m : r.motors)
    for (size_t i = 0; i < m.names.size(); ++i) p[base_.param(m.names[i])] = m.values[i];
  return p;
}

// The epigraph NLP, as LegDesigner's with four motors and a chosen distribution: x = (design
// parameters, s), minimise mu s + C2 subject to +-F_i(t) <= s. Forces and their gradients
// are computed once per x.
struct RedundantDesigner::Problem {
  const RedundantDesigner& d;
  const RedundantArchitecture& arch;
  Distribution dist;
  std::vector<int> var_param, var_motor;  // kernel parameter and motor (0..3) of each variable
  Eigen::VectorXd x_cached;
  Eigen::MatrixXd F;                 // N x 4
  std::vector<Eigen::MatrixXd> dF;   // per sample: 4 x nvar
  double c2 = 0;
  Eigen::VectorXd dc2;

  Problem(const RedundantDesigner& d_, const RedundantArchitecture& a, Distribution ds)
      : d(d_), arch(a), dist(ds) {
    for (int i = 0; i < 4; ++i)
      for (const std::string& n : d.base_.motor_params(arch.motors[static_cast<size_t>(i)])) {
        var_param.push_back(d.base_.param(n));
        var_motor.push_back(i);
      }
  }
  int nvar() const { return static_cast<int>(var_param.size()); }

  Eigen::VectorXd kernel_params(const Eigen::VectorXd& x) const {
    Eigen::VectorXd p = d.base_.defaults();
    for (int v = 0; v < nvar(); ++v) p[var_param[static_cast<size_t>(v)]] = x[v];
    return p;
  }

  void update(const Eigen::VectorXd& x) {
    if (x_cached.size() == x.size() && x_cached == x) return;
    x_cached = x;
    const Eigen::VectorXd p = kernel_params(x);
    const std::vector<DesignSample>& D = d.base_.samples();
    const KernelModel& k = d.base_.kernels();
    F.resize(static_cast<Eigen::Index>(D.size()), 4);
    dF.assign(D.size(), Eigen::MatrixXd::Zero(4, nvar()));
    c2 = 0;
    dc2 = Eigen::VectorXd::Zero(nvar());
    RowMat J(kMotorTypes, 3), Jdp(kMotorTypes * 3, k.np());
    const double qd0[3] = {0, 0, 0};
    for (size_t t = 0; t < D.size(); ++t) {
      k.eval(d.k_jac_, D[t].q.data(), qd0, p.data(), J.data());
      k.eval(d.k_jac_dp_, D[t].q.data(), qd0, p.data(), Jdp.data());
      LeverArms A;
      for (int i = 0; i < 4; ++i) A.col(i) = J.row(arch.motors[static_cast<size_t>(i)]).transpose();
      // a variable of motor c moves column c of A only: dA = dcol e_c^T
      auto dcol = [&](int v) {
        Eigen::Vector3d c;
        const int m = arch.motors[static_cast<size_t>(var_motor[static_cast<size_t>(v)])];
        for (int j = 0; j < 3; ++j) c[j] = Jdp(m * 3 + j, var_param[static_cast<size_t>(v)]);
        return c;
      };
      Eigen::Vector4d f;
      if (dist == Distribution::kLeastSquares) {
        // F = A^T lambda, lambda = G Gamma, G = (A A^T)^-1:
        // dF = e_c (dcol . lambda) - A^T G (dcol F_c + a_c (dcol . lambda))
        const Eigen::Matrix3d G = (A * A.transpose()).inverse();
        const Eigen::Vector3d lambda = G * D[t].tau;
        f = A.transpose() * lambda;
        for (int v = 0; v < nvar(); ++v) {
          const int c = var_motor[static_cast<size_t>(v)];
          const Eigen::Vector3d dc = dcol(v);
          const double dl = dc.dot(lambda);
          Eigen::Vector4d df = -A.transpose() * (G * (dc * f[c] + A.col(c) * dl));
          df[c] += dl;
          dF[t].col(v) = df;
        }
      } else {
        // on the active set, [A; e] F = [Gamma; 0]: [A; e] dF = [-dcol F_c; 0]
        Eigen::RowVector4d e;
        f = minimax_forces(A, D[t].tau, &e);
        Eigen::Matrix4d M;
        M.topRows<3>() = A;
        M.row(3) = e;
        const Eigen::PartialPivLU<Eigen::Matrix4d> lu(M);
        for (int v = 0; v < nvar(); ++v) {
          Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
          rhs.head<3>() = -dcol(v) * f[var_motor[static_cast<size_t>(v)]];
          dF[t].col(v) = lu.solve(rhs);
        }
      }
      F.row(static_cast<Eigen::Index>(t)) = f.transpose();
      c2 += D[t].weight * f.squaredNorm();
      dc2 += D[t].weight * 2.0 * (dF[t].transpose() * f);
    }
  }
};

double RedundantDesigner::gradient_error(const RedundantArchitecture& arch,
                                         const Eigen::VectorXd& p, Distribution dist) const {
  Problem pr(*this, arch, dist);
  Eigen::VectorXd x(pr.nvar());
  for (int v = 0; v < pr.nvar(); ++v) x[v] = p[pr.var_param[static_cast<size_t>(v)]];
  pr.update(x);
  const Eigen::VectorXd dc2 = pr.dc2;
  const std::vector<Eigen::MatrixXd> dF = pr.dF;
  double err = 0;
  for (int v = 0; v < pr.nvar(); ++v) {
    const double h = 1e-6;
    Eigen::VectorXd xp = x, xm = x;
    xp[v] += h;
    xm[v] -= h;
    pr.update(xp);
    const double c2p = pr.c2;
    const Eigen::MatrixXd Fp = pr.F;
    pr.update(xm);
    const double fd = (c2p - pr.c2) / (2 * h);
    err = std::max(err, std::abs(fd - dc2[v]) / (1 + std::abs(fd)));
    const Eigen::MatrixXd dFfd = (Fp - pr.F) / (2 * h);
    for (size_t t = 0; t < dF.size(); ++t)
      for (int i = 0; i < 4; ++i) {
        const double g = dFfd(static_cast<Eigen::Index>(t), i);
        err = std::max(err, std::abs(g - dF[t](i, v)) / (1 + std::abs(g)));
      }
  }
  return err;
}

RedundantResult RedundantDesigner::optimise(const RedundantArchitecture& arch, Distribution dist,
                                            const std::vector<DesignResult>& three,
                                            const std::vector<Eigen::VectorXd>& extra) const {
  const double mu = base_.options().mu;
  // starts: each three-motor design inside arch, plus the fourth motor's attachment from the
  // best design that uses it (so the start's minimax forces are at most that design's)
  std::vector<std::pair<Eigen::VectorXd, std::string>> starts;
  for (const DesignResult& r : three) {
    if (r.motors.empty() ||
        !std::all_of(r.arch.motors.begin(), r.arch.motors.end(),
                     [&](int m) { return contains(arch.motors, m); }))
      continue;
    Eigen::VectorXd p = base_.params(r);
    int fourth = -1;
    for (int m : arch.motors)
      if (std::find(r.arch.motors.begin(), r.arch.motors.end(), m) == r.arch.motors.end())
        fourth = m;
    const MotorDesign* donor = nullptr;
    double donor_cost = std::numeric_limits<double>::infinity();
    for (const DesignResult& o : three)
      for (const MotorDesign& m : o.motors)
        if (m.motor == fourth && mu * o.c1 + o.c2 < donor_cost)
          donor = &m, donor_cost = mu * o.c1 + o.c2;
    if (donor)
      for (size_t i = 0; i < donor->names.size(); ++i)
        p[base_.param(donor->names[i])] = donor->values[i];
    starts.push_back({p, std::to_string(r.arch.number)});
  }
  for (const Eigen::VectorXd& p : extra) starts.push_back({p, "extra"});

  RedundantResult best;
  best.arch = arch;
  best.distribution = dist;
  best.lower_bound = lower_bound(arch);
  double best_cost = std::numeric_limits<double>::infinity(), best_start = best_cost;
  for (const auto& [p_start, from] : starts) {
    Problem pr(*this, arch, dist);
    const int nv = pr.nvar();
    // the mono-articular motors keep the singularity-free side their start is on
    std::vector<double> lo, hi;
    for (int m : arch.motors) {
      int branch = 1;
      if (is_mono(m)) {
        std::vector<double> l, h;
        base_.region(m, 1, l, h);
        const double qab = p_start[base_.param(base_.motor_params(m)[1])];
        branch = qab >= l[1] && qab <= h[1] ? 1 : -1;
      }
      base_.region(m, branch, lo, hi);
    }
    bool feasible = true;
    for (size_t v = 0; v < lo.size(); ++v) feasible = feasible && lo[v] <= hi[v];
    if (!feasible) continue;
    NlpProblem nlp;
    nlp.n = nv + 1;
    nlp.lower = Eigen::VectorXd(nlp.n);
    nlp.upper = Eigen::VectorXd(nlp.n);
    Eigen::VectorXd x0(nlp.n);
    for (int v = 0; v < nv; ++v) {
      nlp.lower[v] = lo[static_cast<size_t>(v)];
      nlp.upper[v] = hi[static_cast<size_t>(v)];
      x0[v] = std::clamp(p_start[pr.var_param[static_cast<size_t>(v)]], nlp.lower[v],
                         nlp.upper[v]);
    }
    nlp.lower[nv] = 0;
    nlp.upper[nv] = 1e6;
    const RedundantResult r0 = evaluate(arch, pr.kernel_params(x0.head(nv)), dist);
    if (!std::isfinite(r0.c1)) continue;
    if (mu * r0.c1 + r0.c2 < best_start) {
      best_start = mu * r0.c1 + r0.c2;
      best.start_c1 = r0.c1;
      best.start_c2 = r0.c2;
    }
    // scaled by the start's cost and force, as in LegDesigner::optimise
    x0[nv] = r0.c1 * 1.001;
    const double scale_f = x0[nv], scale_c = mu * x0[nv] + r0.c2;
    nlp.objective = [&pr, nv, mu, scale_c](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
      pr.update(x.head(nv));
      if (g) {
        g->head(nv) = pr.dc2 / scale_c;
        (*g)[nv] = mu / scale_c;
      }
      return (mu * x[nv] + pr.c2) / scale_c;
    };
    const int stride = base_.options().constraint_stride;
    std::vector<Eigen::Index> rows;
    for (size_t t = 0; t < base_.samples().size(); t += static_cast<size_t>(stride))
      rows.push_back(static_cast<Eigen::Index>(t));
    nlp.n_ineq = static_cast<int>(rows.size()) * 8;
    nlp.inequality = [&pr, &rows, nv, scale_f](const Eigen::VectorXd& x, Eigen::VectorXd& c,
                                              Eigen::MatrixXd* jac) {
      pr.update(x.head(nv));
      for (size_t r = 0; r < rows.size(); ++r)
        for (int i = 0; i < 4; ++i)
          for (int s = 0; s < 2; ++s) {
            const double sign = s ? -1 : 1;
            const Eigen::Index a = static_cast<Eigen::Index>(8 * r + 2 * i + s);
            c[a] = (sign * pr.F(rows[r], i) - x[nv]) / scale_f;
            if (jac) {
              jac->row(a).head(nv) = sign * pr.dF[static_cast<size_t>(rows[r])].row(i) / scale_f;
              (*jac)(a, nv) = -1 / scale_f;
            }
          }
    };
    NlpOptions no;
    no.constraint_tol = 1e-9;
    no.max_evaluations = base_.options().max_evaluations;
    no.ftol_rel = 1e-10;
    no.xtol_rel = 1e-8;
    const NlpResult sol = solve_nlp(nlp, x0, no);
    ++best.starts;
    best.evaluations += sol.evaluations;
    // judged on all samples; the start itself stays a candidate (SLSQP may stall where the
    // minimax active set changes, and must not make a design worse)
    for (const Eigen::VectorXd* x : {&sol.x, static_cast<const Eigen::VectorXd*>(&x0)}) {
      RedundantResult r = x == &x0 ? r0 : evaluate(arch, pr.kernel_params(x->head(nv)), dist);
      const double cost = mu * r.c1 + r.c2;
      if (!std::isfinite(cost) || cost >= best_cost) continue;
      best_cost = cost;
      best.motors = r.motors;
      best.c1 = r.c1;
      best.c2 = r.c2;
      best.min_rank_margin = r.min_rank_margin;
      best.start_from = from;
      best.converged = x == &sol.x && sol.success;
      best.message = x == &sol.x ? sol.message : "the start (no improvement): " + sol.message;
    }
  }
  if (best.motors.empty()) best.message = "no start for this architecture";
  return best;
}

}  // namespace sinew::linear_motor
