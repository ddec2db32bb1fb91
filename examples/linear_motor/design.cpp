#include "examples/linear_motor/design.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

#include "runtime/parallel_for.h"
#include "runtime/solvers/nlp.h"

namespace sinew::linear_motor {
namespace {

const char* const kNames[kMotorTypes] = {"Ma", "Mak", "Mk", "Mkh", "Mh"};
const char* const kSuffix[kMotorTypes] = {"a", "ak", "k", "kh", "h"};
constexpr double kPi = M_PI;

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

}  // namespace

const char* motor_name(int motor) { return kNames[motor]; }
bool is_mono(int motor) { return motor == kMa || motor == kMk || motor == kMh; }

std::vector<int> spanned_joints(int motor) {
  switch (motor) {
    case kMa:
      return {0};
    case kMak:
      return {0, 1};
    case kMk:
      return {1};
    case kMkh:
      return {1, 2};
    default:
      return {2};
  }
}

std::vector<DesignSample> design_samples(const std::vector<Motion>& motions) {
  std::vector<DesignSample> all;
  for (const Motion& m : motions)
    for (const MotionSample& s : m.samples) all.push_back({s.q, s.qd, s.tau, m.dt});
  return all;
}

std::vector<DesignSample> thin_samples(const std::vector<DesignSample>& all, size_t target) {
  const size_t stride = std::max<size_t>(1, all.size() / std::max<size_t>(1, target));
  std::vector<DesignSample> sub;
  for (size_t i = 0; i < all.size(); i += stride) {
    sub.push_back(all[i]);
    sub.back().weight *= static_cast<double>(stride);
  }
  return sub;
}

std::string Architecture::label() const {
  return std::string(kNames[motors[0]]) + ", " + kNames[motors[1]] + ", " + kNames[motors[2]];
}

std::vector<Architecture> architectures() {
  return {{1, {kMa, kMk, kMh}},   {2, {kMa, kMk, kMkh}},  {3, {kMa, kMak, kMh}},
          {4, {kMa, kMkh, kMh}},  {5, {kMa, kMak, kMkh}}, {6, {kMak, kMk, kMh}},
          {7, {kMak, kMk, kMkh}}, {8, {kMak, kMkh, kMh}}};
}

LegDesigner::LegDesigner(const KernelModel& kernels, std::vector<DesignSample> samples,
                         DesignOptions options)
    : k_(kernels), samples_(std::move(samples)), opt_(options) {
  if (samples_.empty()) throw std::invalid_argument("LegDesigner: no samples in D");
  if (k_.nq() != 3) throw std::invalid_argument("LegDesigner: the leg model has 3 coordinates");
  p0_ = Eigen::Map<const Eigen::VectorXd>(k_.p_defaults().data(), k_.np());
  k_jac_ = k_.require("motor_length_jacobian");
  k_jac_dp_ = k_.require("motor_length_jacobian_dp");
  q_min_.setConstant(std::numeric_limits<double>::infinity());
  q_max_ = -q_min_;
  tau_max_.setZero();
  for (const DesignSample& s : samples_)
    for (int j = 0; j < 3; ++j) {
      q_min_[j] = std::min(q_min_[j], s.q[j]);
      q_max_[j] = std::max(q_max_[j], s.q[j]);
      if (std::abs(s.tau[j]) > tau_max_[j]) {
        tau_max_[j] = std::abs(s.tau[j]);
        tau_peak_q_[j] = s.q[j];
      }
    }
}

int LegDesigner::param(const std::string& name) const {
  for (int i = 0; i < k_.np(); ++i)
    if (k_.p_names()[i] == name) return i;
  throw std::runtime_error("human_leg_motors has no parameter '" + name + "'");
}

std::vector<std::string> LegDesigner::motor_params(int motor) const {
  const std::string s = kSuffix[motor];
  if (is_mono(motor)) return {"dA_" + s, "qAB_" + s, "dB_" + s};
  return {"dA_" + s, "qA_" + s, "dB_" + s, "qB_" + s};
}

double LegDesigner::lower_bound(const Architecture& arch) const {
  // each joint: its peak torque over the largest lever arm and the number of motors on it
  double lb = 0;
  for (int j = 0; j < 3; ++j) {
    int k = 0;
    for (int m : arch.motors)
      for (int s : spanned_joints(m)) k += s == j;
    if (k > 0) lb = std::max(lb, tau_max_[j] / (opt_.r_distal * k));
  }
  return lb;
}

Eigen::Vector3d LegDesigner::sample_forces(const Architecture& arch, const Eigen::VectorXd& p,
                                           const DesignSample& s) const {
  RowMat J(kMotorTypes, 3);
  const double qd0[3] = {0, 0, 0};
  k_.eval(k_jac_, s.q.data(), qd0, p.data(), J.data());
  Eigen::Matrix3d B;
  for (int i = 0; i < 3; ++i) B.col(i) = J.row(arch.motors[i]).transpose();
  return B.fullPivLu().solve(s.tau);
}

Eigen::MatrixXd LegDesigner::forces(const Architecture& arch, const Eigen::VectorXd& p) const {
  Eigen::MatrixXd F(samples_.size(), 3);
  for (size_t t = 0; t < samples_.size(); ++t)
    F.row(static_cast<Eigen::Index>(t)) = sample_forces(arch, p, samples_[t]).transpose();
  return F;
}

DesignResult LegDesigner::evaluate(const Architecture& arch, const Eigen::VectorXd& p) const {
  DesignResult r;
  r.arch = arch;
  r.lower_bound = lower_bound(arch);
  MotorDesign md[3];
  evaluate_motors(arch, p, md);
  r.motors.assign(md, md + 3);
  r.c1 = std::max({md[0].c1, md[1].c1, md[2].c1});
  r.c2 = md[0].c2 + md[1].c2 + md[2].c2;
  return r;
}

void LegDesigner::evaluate_motors(const Architecture& arch, const Eigen::VectorXd& p,
                                  MotorDesign* out) const {
  const Eigen::MatrixXd F = forces(arch, p);
  RowMat J(kMotorTypes, 3);
  const std::vector<double> qd0(3, 0.0);
  for (int i = 0; i < 3; ++i) {
    MotorDesign& d = out[i];
    d.motor = arch.motors[i];
    d.names = motor_params(d.motor);
    d.values.clear();
    for (const std::string& n : d.names) d.values.push_back(p[param(n)]);
    d.c1 = F.col(i).cwiseAbs().maxCoeff();
    d.c2 = 0;
    d.max_speed = 0;
  }
  for (size_t t = 0; t < samples_.size(); ++t) {
    k_.eval(k_jac_, samples_[t].q.data(), qd0.data(), p.data(), J.data());
    for (int i = 0; i < 3; ++i) {
      out[i].c2 += samples_[t].weight * F(static_cast<Eigen::Index>(t), i) *
                   F(static_cast<Eigen::Index>(t), i);
      out[i].max_speed =
          std::max(out[i].max_speed, std::abs(J.row(arch.motors[i]).dot(samples_[t].qd)));
    }
  }
}

void LegDesigner::region(int motor, int branch, std::vector<double>& lo,
                         std::vector<double>& hi) const {
  if (is_mono(motor)) {
    const int j = spanned_joints(motor)[0];
    const double s = branch;
    lo.insert(lo.end(), {0.01, s > 0 ? opt_.margin - q_min_[j] : -kPi + opt_.margin - q_min_[j],
                         0.01});
    hi.insert(hi.end(), {opt_.r_distal,
                         s > 0 ? kPi - opt_.margin - q_max_[j] : -opt_.margin - q_max_[j],
                         opt_.max_proximal});
  } else {
    lo.insert(lo.end(), {0.01, -2 * kPi, 0.0, -2 * kPi});
    hi.insert(hi.end(), {opt_.r_distal, 2 * kPi, opt_.r_distal, 2 * kPi});
  }
}

Eigen::VectorXd LegDesigner::params(const DesignResult& r) const {
  Eigen::VectorXd p = p0_;
  for (const MotorDesign& m : r.motors)
    for (size_t i = 0; i < m.names.size(); ++i) p[param(m.names[i])] = m.values[i];
  return p;
}

// The epigraph NLP of one architecture: variables x = (design parameters of its motors, s),
// minimise mu s + C2 subject to +-F_i(t) - s <= 0. Forces and their gradients are computed
// once per x and shared by the objective and the constraints.
struct LegDesigner::Problem {
  const LegDesigner& d;
  const Architecture& arch;
  std::vector<int> var_param;   // kernel parameter index of each design variable
  std::vector<int> var_motor;   // which of the 3 motors owns it
  std::vector<size_t> rows;     // samples in the constraints
  Eigen::VectorXd x_cached;
  Eigen::MatrixXd F;            // N x 3
  std::vector<Eigen::MatrixXd> dF;  // per sample: 3 x nvar
  double c2 = 0;
  Eigen::VectorXd dc2;

  int nvar() const { return static_cast<int>(var_param.size()); }

  Eigen::VectorXd kernel_params(const Eigen::VectorXd& x) const {
    Eigen::VectorXd p = d.p0_;
    for (int v = 0; v < nvar(); ++v) p[var_param[v]] = x[v];
    return p;
  }

  void update(const Eigen::VectorXd& x) {
    if (x_cached.size() == x.size() && x_cached == x) return;
    x_cached = x;
    const Eigen::VectorXd p = kernel_params(x);
    const size_t N = d.samples_.size();
    F.resize(static_cast<Eigen::Index>(N), 3);
    dF.assign(N, Eigen::MatrixXd::Zero(3, nvar()));
    c2 = 0;
    dc2 = Eigen::VectorXd::Zero(nvar());
    RowMat J(kMotorTypes, 3), Jdp(kMotorTypes * 3, d.k_.np());
    const std::vector<double> qd0(3, 0.0);
    for (size_t t = 0; t < N; ++t) {
      const DesignSample& s = d.samples_[t];
      d.k_.eval(d.k_jac_, s.q.data(), qd0.data(), p.data(), J.data());
      d.k_.eval(d.k_jac_dp_, s.q.data(), qd0.data(), p.data(), Jdp.data());
      Eigen::Matrix3d B;
      for (int i = 0; i < 3; ++i) B.col(i) = J.row(arch.motors[i]).transpose();
      const Eigen::Matrix3d Binv = B.inverse();
      const Eigen::Vector3d f = Binv * s.tau;
      F.row(static_cast<Eigen::Index>(t)) = f.transpose();
      for (int v = 0; v < nvar(); ++v) {
        // dB/dx_v: only the column of the motor that owns the variable
        Eigen::Vector3d dcol;
        const int m = arch.motors[var_motor[v]];
        for (int j = 0; j < 3; ++j) dcol[j] = Jdp(m * 3 + j, var_param[v]);
        dF[t].col(v) = -Binv * (dcol * f[var_motor[v]]);
      }
      c2 += s.weight * f.squaredNorm();
      dc2 += s.weight * 2.0 * (dF[t].transpose() * f);
    }
  }
};

double LegDesigner::gradient_error(const Architecture& arch, const Eigen::VectorXd& p) const {
  Problem pr{*this, arch, {}, {}, {}, {}, {}, {}, 0, {}};
  for (int i = 0; i < 3; ++i)
    for (const std::string& n : motor_params(arch.motors[i])) {
      pr.var_param.push_back(param(n));
      pr.var_motor.push_back(i);
    }
  Eigen::VectorXd x(pr.nvar());
  for (int v = 0; v < pr.nvar(); ++v) x[v] = p[pr.var_param[v]];
  pr.update(x);
  const Eigen::VectorXd dc2 = pr.dc2;
  const std::vector<Eigen::MatrixXd> dF = pr.dF;
  const Eigen::MatrixXd F0 = pr.F;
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
      for (int i = 0; i < 3; ++i)
        err = std::max(err, std::abs(dFfd(static_cast<Eigen::Index>(t), i) - dF[t](i, v)) /
                                (1 + std::abs(dFfd(static_cast<Eigen::Index>(t), i))));
  }
  return err;
}

Eigen::VectorXd LegDesigner::heuristic(const Architecture& arch,
                                       const std::vector<int>& branch) const {
  // section 4.2: d_A at its largest; d_B from the joint's range (flat lever arm for a wide
  // range: d_B close to d_A); q_AB puts the largest lever arm (eq 19, corrected: cos =
  // min(d_A/d_B, d_B/d_A)) at the configuration of the joint's peak torque (eq 21)
  Eigen::VectorXd p = p0_;
  int mono = 0;
  for (int m : arch.motors) {
    const std::vector<std::string> n = motor_params(m);
    if (is_mono(m)) {
      const int j = spanned_joints(m)[0];
      const double dA = opt_.r_distal;
      const double dB = q_max_[j] - q_min_[j] < 60 * kPi / 180 ? 2 * dA : 1.1 * dA;
      const double s = branch[mono++];
      double qab = s * std::acos(std::min(dA / dB, dB / dA)) - tau_peak_q_[j];
      // into the branch's singularity-free interval
      const double lo = s > 0 ? opt_.margin - q_min_[j] : -kPi + opt_.margin - q_min_[j];
      const double hi = s > 0 ? kPi - opt_.margin - q_max_[j] : -opt_.margin - q_max_[j];
      qab = std::clamp(qab, lo, std::max(lo, hi));
      p[param(n[0])] = dA;
      p[param(n[1])] = qab;
      p[param(n[2])] = dB;
    } else {
      p[param(n[0])] = opt_.r_distal;
      p[param(n[2])] = opt_.r_distal;
    }
  }
  return p;
}

// One branch choice of an architecture, set up for SLSQP: the epigraph NLP (variables:
// the motors' design parameters, then s), its box, and the heuristic start.
struct LegDesigner::Branch {
  Problem pr;
  NlpProblem nlp;
  int nv = 0;
  Eigen::VectorXd x_start;
  double scale_f = 1, scale_c = 1;  // SLSQP is sensitive to scaling: set per start
};

std::unique_ptr<LegDesigner::Branch> LegDesigner::branch(const Architecture& arch,
                                                         const std::vector<int>& signs,
                                                         const std::vector<size_t>& rows) const {
  auto b = std::make_unique<Branch>(Branch{Problem{*this, arch, {}, {}, rows, {}, {}, {}, 0, {}},
                                           {}, 0, {}, 1, 1});
  Problem& pr = b->pr;
  std::vector<double> lo, hi;
  int mono = 0;
  for (int i = 0; i < 3; ++i) {
    const int m = arch.motors[i];
    for (const std::string& n : motor_params(m)) {
      pr.var_param.push_back(param(n));
      pr.var_motor.push_back(i);
    }
    region(m, is_mono(m) ? signs[static_cast<size_t>(mono++)] : 0, lo, hi);
  }
  for (size_t v = 0; v < lo.size(); ++v)
    if (lo[v] > hi[v]) return nullptr;  // the joint's range leaves no singularity-free branch
  const int nv = b->nv = pr.nvar();
  NlpProblem& nlp = b->nlp;
  nlp.n = nv + 1;
  nlp.lower = Eigen::VectorXd(nlp.n);
  nlp.upper = Eigen::VectorXd(nlp.n);
  for (int v = 0; v < nv; ++v) {
    nlp.lower[v] = lo[static_cast<size_t>(v)];
    nlp.upper[v] = hi[static_cast<size_t>(v)];
  }
  nlp.lower[nv] = 0;
  nlp.upper[nv] = 1e6;
  const double mu = opt_.mu;
  // objective (mu s + C2) / scale_c, constraints (+-F - s) / scale_f
  Branch* bp = b.get();
  nlp.objective = [bp, nv, mu](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    bp->pr.update(x.head(nv));
    if (g) {
      g->head(nv) = bp->pr.dc2 / bp->scale_c;
      (*g)[nv] = mu / bp->scale_c;
    }
    return (mu * x[nv] + bp->pr.c2) / bp->scale_c;
  };
  nlp.n_ineq = static_cast<int>(rows.size()) * 6;
  nlp.inequality = [bp, nv](const Eigen::VectorXd& x, Eigen::VectorXd& c, Eigen::MatrixXd* jac) {
    Problem& p = bp->pr;
    const double sf = bp->scale_f;
    p.update(x.head(nv));
    for (size_t r = 0; r < p.rows.size(); ++r) {
      const Eigen::Index t = static_cast<Eigen::Index>(p.rows[r]);
      for (int i = 0; i < 3; ++i) {
        const Eigen::Index a = static_cast<Eigen::Index>(6 * r + 2 * i);
        c[a] = (p.F(t, i) - x[nv]) / sf;
        c[a + 1] = (-p.F(t, i) - x[nv]) / sf;
        if (jac) {
          jac->row(a).head(nv) = p.dF[static_cast<size_t>(t)].row(i) / sf;
          jac->row(a + 1).head(nv) = -p.dF[static_cast<size_t>(t)].row(i) / sf;
          (*jac)(a, nv) = -1 / sf;
          (*jac)(a + 1, nv) = -1 / sf;
        }
      }
    }
  };
  const Eigen::VectorXd p = heuristic(arch, signs);
  b->x_start = Eigen::VectorXd::Zero(nv + 1);
  for (int v = 0; v < nv; ++v) b->x_start[v] = p[pr.var_param[v]];
  return b;
}

double LegDesigner::max_force(const Architecture& arch, const Eigen::VectorXd& p,
                              double limit) const {
  double c1 = 0;
  for (const DesignSample& s : samples_) {
    const double f = sample_forces(arch, p, s).cwiseAbs().maxCoeff();
    if (!std::isfinite(f)) return std::numeric_limits<double>::infinity();
    c1 = std::max(c1, f);
    if (c1 > limit) break;  // already worse than what the caller keeps
  }
  return c1;
}

double LegDesigner::cost(const Architecture& arch, const Eigen::VectorXd& p, double limit) const {
  double c1 = 0, c2 = 0;
  for (const DesignSample& s : samples_) {
    const Eigen::Vector3d f = sample_forces(arch, p, s);
    if (!f.allFinite()) return std::numeric_limits<double>::infinity();
    c1 = std::max(c1, f.cwiseAbs().maxCoeff());
    if (opt_.mu * c1 > limit) return opt_.mu * c1;
    c2 += s.weight * f.squaredNorm();
  }
  return opt_.mu * c1 + c2;
}

DesignResult LegDesigner::optimise(const Architecture& arch,
                                   const std::vector<Eigen::VectorXd>& extra) const {
  return run(arch, extra, false);
}

DesignResult LegDesigner::refine(const Architecture& arch,
                                 const std::vector<Eigen::VectorXd>& starts) const {
  return run(arch, starts, true);
}

DesignResult LegDesigner::run(const Architecture& arch, const std::vector<Eigen::VectorXd>& extra,
                              bool extra_only) const {
  DesignResult best;
  best.arch = arch;
  best.lower_bound = lower_bound(arch);
  double best_cost = std::numeric_limits<double>::infinity();
  int monos = 0;
  for (int m : arch.motors) monos += is_mono(m);
  std::vector<size_t> rows;
  for (size_t t = 0; t < samples_.size(); t += static_cast<size_t>(opt_.constraint_stride))
    rows.push_back(t);
  std::vector<std::unique_ptr<Branch>> branches;
  for (int combo = 0; combo < (1 << monos); ++combo) {
    std::vector<int> signs;
    for (int i = 0; i < monos; ++i) signs.push_back((combo >> i) & 1 ? -1 : 1);
    if (auto b = branch(arch, signs, rows)) branches.push_back(std::move(b));
  }
  bool heuristic_set = false;
  // one SLSQP run from x0 (design variables, s ignored); the result is judged on all samples
  // (the constraints may use a subset)
  auto local = [&](Branch& b, Eigen::VectorXd x0) {
    const int nv = b.nv;
    const Eigen::MatrixXd F0 = forces(arch, b.pr.kernel_params(x0.head(nv)));
    double c2_0 = 0;
    for (size_t t = 0; t < samples_.size(); ++t)
      c2_0 += samples_[t].weight * F0.row(static_cast<Eigen::Index>(t)).squaredNorm();
    const double c1_0 = F0.cwiseAbs().maxCoeff();
    if (!std::isfinite(c1_0)) return;
    x0[nv] = c1_0 * 1.001;
    b.scale_f = x0[nv];
    b.scale_c = opt_.mu * x0[nv] + c2_0;
    if (!heuristic_set || c1_0 < best.heuristic_c1) {
      best.heuristic_c1 = c1_0;
      best.heuristic_c2 = c2_0;
      heuristic_set = true;
    }
    NlpOptions no;
    no.constraint_tol = 1e-9;  // relative to the start's force
    no.max_evaluations = opt_.max_evaluations;
    no.ftol_rel = 1e-10;
    no.xtol_rel = 1e-8;
    const NlpResult r = solve_nlp(b.nlp, x0, no);
    ++best.starts;
    best.evaluations += r.evaluations;
    MotorDesign md[3];
    evaluate_motors(arch, b.pr.kernel_params(r.x.head(nv)), md);
    const double c1 = std::max({md[0].c1, md[1].c1, md[2].c1}),
                 c2 = md[0].c2 + md[1].c2 + md[2].c2;
    const double cost = opt_.mu * c1 + c2;
    if (std::isfinite(cost) && cost < best_cost) {
      best_cost = cost;
      best.motors.assign(md, md + 3);
      best.c1 = c1;
      best.c2 = c2;
      best.converged = r.success;
      best.message = r.message;
    }
  };

  // Phase 1, per branch: the heuristic, with the bi-articular angles from a coarse grid (the
  // best few points of it, each a start), and the caller's extra starts.
  for (auto& bp : branches) {
    Branch& b = *bp;
    const int nv = b.nv;
    std::vector<int> angle_vars;
    for (int v = 0; v < nv; ++v)
      if (!is_mono(arch.motors[b.pr.var_motor[v]]) && k_.p_names()[b.pr.var_param[v]][0] == 'q')
        angle_vars.push_back(v);
    std::vector<std::pair<double, Eigen::VectorXd>> candidates;
    if (extra_only) {
    } else if (angle_vars.empty()) {
      candidates.push_back({0.0, b.x_start});
    } else {
      // a full 8-point grid per angle for one bi-articular motor; for two, 512 points drawn
      // from it with a fixed seed (the run stays reproducible)
      Eigen::VectorXd trial = b.x_start;
      const int steps = 8, total = static_cast<int>(std::pow(steps, angle_vars.size()));
      std::mt19937 rng(12345);
      std::uniform_int_distribution<int> pick(0, total - 1);
      const int draws = std::min(total, 512);
      for (int g = 0; g < draws; ++g) {
        int code = total <= 512 ? g : pick(rng);
        for (int v : angle_vars) {
          trial[v] = -kPi + 2 * kPi * (code % steps) / steps;
          code /= steps;
        }
        const double cost = max_force(arch, b.pr.kernel_params(trial.head(nv)));
        if (std::isfinite(cost)) candidates.push_back({cost, trial});
      }
      std::sort(candidates.begin(), candidates.end(),
                [](const auto& a, const auto& c) { return a.first < c.first; });
      if (candidates.size() > static_cast<size_t>(opt_.starts))
        candidates.resize(static_cast<size_t>(opt_.starts));
    }
    for (const Eigen::VectorXd& pe : extra) {
      Eigen::VectorXd xe = Eigen::VectorXd::Zero(nv + 1);
      bool inside = true;
      for (int v = 0; v < nv; ++v) {
        xe[v] = pe[b.pr.var_param[v]];
        inside = inside && xe[v] >= b.nlp.lower[v] && xe[v] <= b.nlp.upper[v];
      }
      if (inside) candidates.push_back({0.0, xe});
    }
    for (auto& c : candidates) local(b, c.second);
  }

  // Phase 2, only where phase 1 stayed far above the lower bound: a global screen. Points
  // drawn uniformly (fixed seed) from the boxes of all branches, ranked by C1 (early exit
  // once a point is worse than the ones kept), the best few each a start.
  if (!extra_only && !best.motors.empty() && opt_.screen_points > 0 && opt_.screen_starts > 0 &&
      best.c1 > best.lower_bound * (1 + opt_.screen_gap)) {
    struct Point {
      double c1;
      size_t branch;
      Eigen::VectorXd x;
    };
    std::vector<Point> kept;  // the screen_starts best so far, sorted by c1
    const size_t keep = static_cast<size_t>(opt_.screen_starts);
    std::mt19937 rng(777);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int g = 0; g < opt_.screen_points; ++g) {
      const size_t bi = static_cast<size_t>(g) % branches.size();
      const Branch& b = *branches[bi];
      Eigen::VectorXd x = Eigen::VectorXd::Zero(b.nv + 1);
      for (int v = 0; v < b.nv; ++v)
        x[v] = b.nlp.lower[v] + (b.nlp.upper[v] - b.nlp.lower[v]) * unit(rng);
      const double limit =
          kept.size() < keep ? std::numeric_limits<double>::infinity() : kept.back().c1;
      const double c1 = max_force(arch, b.pr.kernel_params(x.head(b.nv)), limit);
      if (!(c1 < limit)) continue;
      auto at = std::upper_bound(kept.begin(), kept.end(), c1,
                                 [](double v, const Point& p) { return v < p.c1; });
      kept.insert(at, Point{c1, bi, x});
      if (kept.size() > keep) kept.pop_back();
    }
    for (Point& p : kept) local(*branches[p.branch], p.x);
  }
  if (best.motors.empty())
    best.message = extra_only ? "no start inside a singularity-free box of this architecture"
                              : "no singularity-free start for this architecture";
  return best;
}

std::vector<DesignResult> optimise_all(const LegDesigner& optimiser, const LegDesigner& judge,
                                       const std::function<void(const Architecture&)>& on_start) {
  // the architectures are independent: one per thread, each result in its own slot
  const std::vector<Architecture> list = architectures();
  std::vector<DesignResult> results(list.size());
  parallel_for(list.size(), 0, [&](size_t i) {
    const Architecture& a = list[i];
    if (on_start) on_start(a);
    const DesignResult r = optimiser.optimise(a);
    if (r.motors.empty()) {
      results[i] = r;
      return;
    }
    DesignResult e = judge.evaluate(a, optimiser.params(r));
    e.converged = r.converged;
    e.message = r.message;
    e.starts = r.starts;
    e.evaluations = r.evaluations;
    e.heuristic_c1 = r.heuristic_c1;
    e.heuristic_c2 = r.heuristic_c2;
    results[i] = e;
  });
  return results;
}

}  // namespace sinew::linear_motor
