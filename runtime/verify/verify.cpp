#include "runtime/verify/verify.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <map>
#include <random>
#include <sstream>

namespace sinew {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A kernel's value as a rows x cols matrix (empty when the model has no such kernel).
struct Evaluator {
  const KernelModel& m;
  VectorXd p;
  MatrixXd operator()(const std::string& kernel, const VectorXd& q, const VectorXd& qd) const {
    return at(m, kernel, q, qd, p);
  }
  static MatrixXd at(const KernelModel& m, const std::string& kernel, const VectorXd& q,
                     const VectorXd& qd, const VectorXd& p) {
    const int k = m.find(kernel);
    if (k < 0) return MatrixXd();
    const KernelShape s = m.shape(k);
    std::vector<double> out(static_cast<size_t>(s.rows * s.cols));
    m.eval(k, q.data(), qd.data(), p.data(), out.data());
    MatrixXd r(s.rows, s.cols);
    for (int i = 0; i < s.rows; ++i)
      for (int j = 0; j < s.cols; ++j) r(i, j) = out[static_cast<size_t>(i * s.cols + j)];
    return r;
  }
};

bool finite(const MatrixXd& a) { return a.size() == 0 || a.allFinite(); }

// |a - b| / (1 + max |b|), entries compared in row-major order; NaN when either is not
// finite (the state is skipped), +inf when the sizes differ (a failure).
double scaled_error(const MatrixXd& a, const MatrixXd& b) {
  if (!finite(a) || !finite(b)) return std::nan("");
  if (a.size() != b.size()) return INFINITY;
  if (a.size() == 0) return 0;
  // compared as flat row-major lists (a gradient n x 1 against differences 1 x n)
  MatrixXd at = a.transpose(), bt = b.transpose();
  const Eigen::Map<const VectorXd> fa(at.data(), at.size()), fb(bt.data(), bt.size());
  return (fa - fb).cwiseAbs().maxCoeff() / (1.0 + fb.cwiseAbs().maxCoeff());
}

// Row-major flat copy of a matrix as a column vector.
VectorXd flat(const MatrixXd& a) {
  MatrixXd t = a.transpose();
  return Eigen::Map<const VectorXd>(t.data(), t.size());
}

enum class Var { Q, Qd, P };

}  // namespace

bool VerifyReport::ok() const {
  return std::all_of(rows.begin(), rows.end(), [](const VerifyRow& r) { return r.pass(); });
}

std::string VerifyReport::table() const {
  size_t wk = 6, wc = 5;
  for (const VerifyRow& r : rows)
    wk = std::max(wk, r.kernel.size()), wc = std::max(wc, r.check.size());
  std::ostringstream s;
  s << std::left << std::setw(static_cast<int>(wk)) << "kernel"
    << "  " << std::setw(static_cast<int>(wc)) << "check"
    << "  " << std::right << std::setw(10) << "max error"
    << "  " << std::setw(8) << "tol"
    << "  states  result\n";
  for (const VerifyRow& r : rows) {
    std::ostringstream e, t;
    e << std::scientific << std::setprecision(2) << r.max_error;
    t << std::scientific << std::setprecision(0) << r.tol;
    s << std::left << std::setw(static_cast<int>(wk)) << r.kernel << "  "
      << std::setw(static_cast<int>(wc)) << r.check << "  " << std::right << std::setw(10)
      << e.str() << "  " << std::setw(8) << t.str() << "  " << std::setw(6) << r.states << "  "
      << (r.pass() ? "ok" : "FAIL") << "\n";
  }
  return s.str();
}

nlohmann::json VerifyReport::json() const {
  nlohmann::json rs = nlohmann::json::array();
  for (const VerifyRow& r : rows)
    rs.push_back({{"kernel", r.kernel},
                  {"check", r.check},
                  {"max_error", std::isfinite(r.max_error) ? nlohmann::json(r.max_error)
                                                           : nlohmann::json("inf")},
                  {"tol", r.tol},
                  {"states", r.states},
                  {"pass", r.pass()}});
  return {{"model", model}, {"states", states}, {"seed", seed}, {"ok", ok()}, {"rows", rs}};
}

VerifyReport verify_model(const KernelModel& model, const VerifyOptions& o) {
  const int n = model.nq();
  VectorXd p = o.p.empty() ? Eigen::Map<const VectorXd>(model.p_defaults().data(), model.np())
                           : Eigen::Map<const VectorXd>(o.p.data(), static_cast<int>(o.p.size()));
  const Evaluator ev{model, p};
  VerifyReport report;
  report.model = model.name();
  report.states = o.states;
  report.seed = o.seed;
  std::map<std::pair<std::string, std::string>, size_t> index;
  auto record = [&](const std::string& kernel, const std::string& check, double tol, double err) {
    auto key = std::make_pair(kernel, check);
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, report.rows.size()).first;
      report.rows.push_back({kernel, check, 0.0, tol, 0});
    }
    VerifyRow& row = report.rows[it->second];
    if (std::isnan(err)) return;  // no value at this state: skipped
    row.max_error = std::max(row.max_error, err);
    ++row.states;
  };
  auto has = [&](const std::string& k) { return model.find(k) >= 0; };

  // central differences of `prim` in q, qd or p: rows = prim's entries (row-major), cols = the
  // variable's entries
  auto differences = [&](const std::string& prim, Var var, const VectorXd& q, const VectorXd& qd) {
    const VectorXd& x0 = var == Var::Q ? q : var == Var::Qd ? qd : p;
    const int m = static_cast<int>(x0.size());
    MatrixXd d;
    for (int j = 0; j < m; ++j) {
      const double h = o.step * (1.0 + std::abs(x0[j]));
      VectorXd xp = x0, xm = x0;
      xp[j] += h;
      xm[j] -= h;
      auto value = [&](const VectorXd& x) {
        if (var == Var::Q) return flat(ev(prim, x, qd));
        if (var == Var::Qd) return flat(ev(prim, q, x));
        return flat(Evaluator::at(model, prim, q, qd, x));
      };
      const VectorXd col = (value(xp) - value(xm)) / (2 * h);
      if (d.size() == 0) d.resize(col.size(), m);
      d.col(j) = col;
    }
    return d;
  };

  // derivative kernel, its primitive, the variable
  const std::vector<std::tuple<const char*, const char*, Var>> derivatives = {
      {"potential_gradient", "potential", Var::Q},
      {"potential_hessian", "potential_gradient", Var::Q},
      {"cable_length_jacobian", "cable_lengths", Var::Q},
      {"cable_length_hessian", "cable_length_jacobian", Var::Q},
      {"com_jacobian", "com", Var::Q},
      {"static_residual_jacobian", "static_residual", Var::Q},
      {"static_residual_dp", "static_residual", Var::P},
      {"constraint_jacobian", "constraints", Var::Q},
      {"contact_jacobian", "contact_positions", Var::Q},
      {"motor_length_jacobian", "motor_lengths", Var::Q},
      {"motor_length_dp", "motor_lengths", Var::P},
      {"bias_dq", "bias", Var::Q},
      {"bias_dqd", "bias", Var::Qd},
      {"mass_matrix_dq", "mass_matrix", Var::Q},
      {"angular_momentum_jacobian", "angular_momentum", Var::Qd},
      {"centroidal_angular_momentum_jacobian", "centroidal_angular_momentum", Var::Qd},
  };
  // d(J)/dt qd kernels and their Jacobians
  const std::vector<std::pair<const char*, const char*>> biases = {
      {"constraint_bias", "constraint_jacobian"},
      {"contact_bias", "contact_jacobian"},
      {"com_bias", "com_jacobian"}};
  // velocity kernels = Jacobian qd
  const std::vector<std::pair<const char*, const char*>> linear = {
      {"com_velocity", "com_jacobian"},
      {"angular_momentum", "angular_momentum_jacobian"},
      {"centroidal_angular_momentum", "centroidal_angular_momentum_jacobian"}};

  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int s = 0; s < o.states; ++s) {
    VectorXd q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      const double ref = o.reference_q.empty() ? 0.0 : o.reference_q[static_cast<size_t>(i)];
      double lo = ref - o.q_span, hi = ref + o.q_span;
      if (!o.q_lo.empty() && std::isfinite(o.q_lo[static_cast<size_t>(i)]) &&
          std::isfinite(o.q_hi[static_cast<size_t>(i)]))
        lo = o.q_lo[static_cast<size_t>(i)], hi = o.q_hi[static_cast<size_t>(i)];
      q[i] = lo + (hi - lo) * unit(rng);
      qd[i] = o.qd_span * (2 * unit(rng) - 1);
    }
    if (o.reference)
      for (int k = 0; k < model.nkernels(); ++k) {
        const std::string& name = model.kernel_name(k);
        if (o.reference->find(name) < 0) continue;
        record(name, "reference", o.reference_tol,
               scaled_error(ev(name, q, qd), Evaluator::at(*o.reference, name, q, qd, p)));
      }
    for (const auto& [deriv, prim, var] : derivatives) {
      if (!has(deriv) || !has(prim)) continue;
      const char* check = var == Var::Q ? "d/dq" : var == Var::Qd ? "d/dqd" : "d/dp";
      record(deriv, std::string(check) + " " + prim, o.derivative_tol,
             scaled_error(ev(deriv, q, qd), differences(prim, var, q, qd)));
    }
    for (const auto& [bias, jac] : biases) {
      if (!has(bias) || !has(jac)) continue;
      // d/dt J = sum_k dJ/dq_k qd_k: the difference of J along qd
      const double h = o.step;
      const MatrixXd jdot = (ev(jac, q + h * qd, qd) - ev(jac, q - h * qd, qd)) / (2 * h);
      const MatrixXd b = ev(bias, q, qd);
      record(bias, std::string("= d(") + jac + ")/dt qd", o.derivative_tol,
             finite(jdot) ? scaled_error(b, jdot * qd) : std::nan(""));
    }
    for (const auto& [vel, jac] : linear) {
      if (!has(vel) || !has(jac)) continue;
      const MatrixXd j = ev(jac, q, qd);
      record(vel, std::string("= ") + jac + " qd", o.identity_tol,
             finite(j) ? scaled_error(ev(vel, q, qd), j * qd) : std::nan(""));
    }
    for (const char* sym : {"potential_hessian", "mass_matrix", "static_residual_jacobian"}) {
      if (!has(sym)) continue;
      const MatrixXd a = ev(sym, q, qd);
      record(sym, "symmetric", o.identity_tol,
             a.rows() == a.cols() ? scaled_error(a, a.transpose()) : INFINITY);
    }
    if (has("cable_length_hessian")) {
      const MatrixXd a = ev("cable_length_hessian", q, qd);
      double err = 0;
      for (int c = 0; c + n <= a.rows(); c += n) {
        const MatrixXd b = a.block(c, 0, n, n);
        const double e = scaled_error(b, b.transpose());
        err = std::isnan(e) ? e : std::max(err, e);
        if (std::isnan(e)) break;
      }
      record("cable_length_hessian", "symmetric per cable", o.identity_tol, err);
    }
    if (has("mass_matrix")) {
      const MatrixXd mm = ev("mass_matrix", q, qd);
      if (finite(mm)) {
        const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(0.5 * (mm + mm.transpose()));
        // How far the smallest eigenvalue is below zero, relative to M's size. Semi-definite,
        // not definite: a coordinate that moves no mass (the quail leg's massless segments)
        // makes M singular by the spec, not by a kernel error; a wrong kernel gives a
        // negative eigenvalue.
        const double lmin = eig.eigenvalues().minCoeff();
        record("mass_matrix", "positive semi-definite", o.identity_tol,
               lmin >= 0 ? 0.0 : -lmin / (1.0 + mm.cwiseAbs().maxCoeff()));
      }
      if (has("kinetic_energy")) {
        MatrixXd t(1, 1);
        t(0, 0) = 0.5 * qd.dot(mm * qd);
        record("kinetic_energy", "= 1/2 qd'M qd", o.identity_tol,
               finite(mm) ? scaled_error(ev("kinetic_energy", q, qd), t) : std::nan(""));
      }
    }
    if (has("bias")) {
      const VectorXd zero = VectorXd::Zero(n);
      const MatrixXd h0 = ev("bias", q, zero);
      const char* statics = has("potential_gradient") ? "potential_gradient" : "gravity";
      if (has(statics))
        record("bias", std::string("h(q, 0) = ") + statics, o.identity_tol,
               scaled_error(h0, ev(statics, q, zero)));
      if (has("coriolis_matrix")) {
        const MatrixXd c = ev("coriolis_matrix", q, qd);
        const MatrixXd h = ev("bias", q, qd);
        record("coriolis_matrix", "C qd = h(q, qd) - h(q, 0)", o.identity_tol,
               finite(c) && finite(h) && finite(h0) ? scaled_error(c * qd, h - h0) : std::nan(""));
        if (has("mass_matrix")) {
          const double step = o.step;
          const MatrixXd mdot =
              (ev("mass_matrix", q + step * qd, qd) - ev("mass_matrix", q - step * qd, qd)) /
              (2 * step);
          // C_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k, dM by differences
          const MatrixXd dm = differences("mass_matrix", Var::Q, q, qd);  // row i*n + j, col k
          MatrixXd christoffel = MatrixXd::Zero(n, n);
          if (dm.rows() == n * n)
            for (int i = 0; i < n; ++i)
              for (int j = 0; j < n; ++j)
                for (int k = 0; k < n; ++k)
                  christoffel(i, j) +=
                      0.5 * (dm(i * n + j, k) + dm(i * n + k, j) - dm(j * n + k, i)) * qd[k];
          record("coriolis_matrix", "Christoffel symbols of M", o.derivative_tol,
                 finite(c) ? scaled_error(c, christoffel) : std::nan(""));
          const MatrixXd skew = mdot - 2 * c;
          record("coriolis_matrix", "Mdot - 2C skew", o.derivative_tol,
                 finite(skew) ? scaled_error(skew, -skew.transpose()) : std::nan(""));
        }
      }
    }
  }
  return report;
}

}  // namespace sinew
