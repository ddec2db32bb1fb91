#include "runtime/gait/toe_rotation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/dynamics/kkt.h"

namespace sinew {

namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMat eval(const KernelModel& km, const std::string& name, const Eigen::VectorXd& q,
            const Eigen::VectorXd* qd, const Eigen::VectorXd& p) {
  const int k = km.require(name);
  const KernelShape sh = km.shape(k);
  RowMat out(sh.rows, sh.cols);
  km.eval(k, q.data(), qd ? qd->data() : nullptr, p.data(), out.data());
  return out;
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// P x (2 x n rows): the z component row by row
Eigen::RowVectorXd cross_rows(const Eigen::Vector2d& a, const RowMat& b) {
  return a.x() * b.row(1) - a.y() * b.row(0);
}

}  // namespace

PivotMomentum pivot_momentum(const DynamicModel& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd, const Eigen::VectorXd& p,
                             const Eigen::Vector2d& pivot) {
  if (model.contact_dim() != 2)
    throw std::invalid_argument("pivot_momentum: planar models only (contact_dim 2)");
  const KernelModel& km = model.kernels();
  const bool vel = qd.size() > 0;
  PivotMomentum r;
  r.mass = eval(km, "total_mass", q, nullptr, p)(0, 0);
  const RowMat c = eval(km, "com", q, nullptr, p);
  r.com = Eigen::Vector2d(c(0, 0), c(1, 0));
  const RowMat Jc = eval(km, "com_jacobian", q, nullptr, p);
  const RowMat JL = eval(km, "angular_momentum_jacobian", q, nullptr, p);
  // L_P = L_O - P x (m cdot), P fixed
  r.jacobian = JL.row(0) - r.mass * cross_rows(pivot, Jc);
  if (vel) {
    r.sigma = r.jacobian.dot(qd);
    const RowMat lb = eval(km, "angular_momentum_bias", q, &qd, p);
    const RowMat cb = eval(km, "com_bias", q, &qd, p);
    r.bias = lb(0, 0) - r.mass * cross2(pivot, Eigen::Vector2d(cb(0, 0), cb(1, 0)));
  }
  // gravity(q) = dU/dq = -Jc^T (m g_vec): m g_vec by least squares on the com Jacobian
  const RowMat G = eval(km, "gravity", q, nullptr, p);
  const Eigen::MatrixXd JcJcT = Jc * Jc.transpose();
  const Eigen::Vector2d mg = -JcJcT.ldlt().solve(Jc * Eigen::VectorXd(G.col(0)));
  r.gravity_moment = cross2(r.com - pivot, mg);
  return r;
}

ToeRotation::ToeRotation(const DynamicModel& model, const Eigen::VectorXd& p,
                         std::vector<int> independent, int pivot_contact,
                         const Eigen::Vector2d& pivot)
    : model_(model), p_(p), independent_(std::move(independent)),
      pivot_contact_(pivot_contact), pivot_(pivot) {
  if (model.contact_dim() != 2)
    throw std::invalid_argument("ToeRotation: planar models only (contact_dim 2)");
  model.check(ContactSet{{pivot_contact}});
  const int n = model.nq();
  std::vector<int> sorted = independent_;
  std::sort(sorted.begin(), sorted.end());
  for (size_t i = 0; i < sorted.size(); ++i) {
    if (sorted[i] < 0 || sorted[i] >= n)
      throw std::invalid_argument("ToeRotation: independent coordinate " +
                                  std::to_string(sorted[i]) + " out of range (nq = " +
                                  std::to_string(n) + ")");
    if (i > 0 && sorted[i] == sorted[i - 1])
      throw std::invalid_argument("ToeRotation: independent coordinate '" +
                                  model.kernels().q_names()[sorted[i]] + "' listed twice");
  }
  for (int i = 0; i < n; ++i)
    if (!std::binary_search(sorted.begin(), sorted.end(), i)) dependent_.push_back(i);
  const int rows = model.nloop_rows() + 2;
  if (static_cast<int>(dependent_.size()) != rows)
    throw std::invalid_argument(
        "ToeRotation: " + std::to_string(independent_.size()) +
        " independent coordinates leave " + std::to_string(dependent_.size()) +
        " dependent ones for " + std::to_string(rows) + " closure rows (" +
        std::to_string(model.nloop_rows()) + " loop rows and the pinned '" +
        model.contact_name(pivot_contact) + "'); give " + std::to_string(n - rows) +
        " independent coordinates");
}

ToePoint ToeRotation::at(double s, const PathFunction& path, const Eigen::VectorXd& q_guess,
                         const AssemblyOptions& assembly) const {
  const int n = model_.nq(), ni = static_cast<int>(independent_.size()),
            nd = static_cast<int>(dependent_.size()), m = model_.nloop_rows();
  if (q_guess.size() != n)
    throw std::invalid_argument("ToeRotation::at: q_guess has " +
                                std::to_string(q_guess.size()) + " entries, nq = " +
                                std::to_string(n));
  PathPoint pp;
  path(s, pp);
  if (pp.q.size() != ni || pp.dq.size() != ni || pp.ddq.size() != ni)
    throw std::invalid_argument("ToeRotation: the path gives " + std::to_string(pp.q.size()) +
                                " / " + std::to_string(pp.dq.size()) + " / " +
                                std::to_string(pp.ddq.size()) +
                                " values (q, dq/ds, d2q/ds2) for " + std::to_string(ni) +
                                " independent coordinates");
  ToePoint r;
  r.s = s;
  Eigen::VectorXd q0 = q_guess;
  for (int i = 0; i < ni; ++i) q0[independent_[i]] = pp.q[i];
  r.assembly = assemble(model_, q0, p_, independent_, {}, {PinnedContact{pivot_contact_, pivot_}},
                        assembly);
  r.q = r.assembly.q;
  if (!r.assembly.converged || r.assembly.singular) return r;

  const int c = pivot_contact_;
  Eigen::MatrixXd J(m + 2, n);
  J.topRows(m) = model_.constraint_jacobian(r.q, p_);
  J.bottomRows(2) = model_.contact_jacobian(r.q, p_).middleRows(2 * c, 2);
  Eigen::MatrixXd Jd(m + 2, nd), Ji(m + 2, ni);
  for (int j = 0; j < nd; ++j) Jd.col(j) = J.col(dependent_[j]);
  for (int j = 0; j < ni; ++j) Ji.col(j) = J.col(independent_[j]);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Jd);

  r.dq_ds = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd dqd = lu.solve(-Ji * pp.dq);
  for (int j = 0; j < ni; ++j) r.dq_ds[independent_[j]] = pp.dq[j];
  for (int j = 0; j < nd; ++j) r.dq_ds[dependent_[j]] = dqd[j];

  Eigen::VectorXd b(m + 2);
  b.head(m) = model_.constraint_bias(r.q, r.dq_ds, p_);
  b.tail(2) = model_.contact_bias(r.q, r.dq_ds, p_).segment(2 * c, 2);
  r.d2q_ds2 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd ddqd = lu.solve(-(Ji * pp.ddq + b));
  for (int j = 0; j < ni; ++j) r.d2q_ds2[independent_[j]] = pp.ddq[j];
  for (int j = 0; j < nd; ++j) r.d2q_ds2[dependent_[j]] = ddqd[j];

  const PivotMomentum pm = pivot_momentum(model_, r.q, r.dq_ds, p_, pivot_);
  r.I = pm.sigma;
  r.dI_ds = pm.jacobian.dot(r.d2q_ds2) + pm.bias;
  r.gravity_moment = pm.gravity_moment;
  r.com_x = pm.com.x() - pivot_.x();
  return r;
}

ToePhase ToeRotation::integrate(const PathFunction& path, double sdot0,
                                const Eigen::VectorXd& q_guess,
                                const ToePhaseOptions& options) const {
  ToePhase ph;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  ph.duration = nan;
  auto fail = [&](const std::string& why) {
    ph.ok = false;
    ph.message = "toe phase: " + why;
    return ph;
  };
  if (!(sdot0 > 0)) return fail("sdot0 = " + format_number(sdot0) + " must be > 0");
  if (options.steps < 1) return fail("steps = " + std::to_string(options.steps) + " must be >= 1");
  const int N = options.steps;
  const double h = 1.0 / N;
  Eigen::VectorXd guess = q_guess;
  auto point = [&](double s, ToePoint& out) -> std::string {
    out = at(s, path, guess, options.assembly);
    if (!out.assembly.converged || out.assembly.singular)
      return "assembly failed at s = " + format_number(s) + ": " + out.assembly.message;
    guess = out.q;
    return "";
  };
  ToePoint p0;
  if (std::string e = point(0, p0); !e.empty()) return fail(e);
  if (p0.I == 0) return fail("I(0) = 0: the path does not move the walker about the pivot");
  const double sign = p0.I > 0 ? 1 : -1;
  const double sigma0_sq = p0.I * p0.I * sdot0 * sdot0;
  ph.sigma0 = p0.I * sdot0;
  // sdot from eq 28 (with |I|: s increases whatever the sign of I), NaN where sigma^2 <= min
  auto sdot_of = [&](const ToePoint& pt, double V) {
    const double s2 = sigma0_sq - 2 * V;
    return s2 > options.min_sdot_squared ? std::sqrt(s2) / std::abs(pt.I) : nan;
  };
  auto dV = [](const ToePoint& pt) { return -pt.I * pt.gravity_moment; };  // eq 27
  auto finish = [&](ToePoint& pt, double V, double t) {
    pt.V = V;
    pt.t = t;
    pt.sdot = sdot_of(pt, V);
    pt.sddot = (pt.gravity_moment - pt.dI_ds * pt.sdot * pt.sdot) / pt.I;  // eq 29
    pt.qd = pt.dq_ds * pt.sdot;
    pt.qdd = pt.d2q_ds2 * pt.sdot * pt.sdot + pt.dq_ds * pt.sddot;
  };
  auto check = [&](const ToePoint& pt, double V) -> std::string {
    if (pt.I * sign <= 0)
      return "I(s) changes sign at s = " + format_number(pt.s) + " (I(0) = " +
             format_number(p0.I) + ", I = " + format_number(pt.I) +
             " kg m^2): the path stops turning the walker about the pivot";
    if (!(sigma0_sq - 2 * V > options.min_sdot_squared))
      return "sdot^2 <= 0 at s = " + format_number(pt.s) +
             ": the walker does not reach s = 1 (sigma0^2 = " + format_number(sigma0_sq) +
             " < 2 V = " + format_number(2 * V) + "; raise sdot0)";
    return "";
  };
  finish(p0, 0, 0);
  ph.samples.push_back(p0);
  double V = 0, t = 0;
  for (int k = 0; k < N; ++k) {
    const double s = k * h;
    const ToePoint& a = ph.samples.back();
    ToePoint mid, b;
    if (std::string e = point(s + h / 2, mid); !e.empty()) return fail(e);
    if (std::string e = point(s + h, b); !e.empty()) return fail(e);
    // RK4 on (V, t): dV/ds = -I sigmadot, dt/ds = 1 / sdot(s, V)
    const double k1v = dV(a), k2v = dV(mid), k4v = dV(b);
    const double V2 = V + h / 2 * k1v, V3 = V + h / 2 * k2v, V4 = V + h * k2v;
    for (const auto& [pt, v] : {std::pair<const ToePoint*, double>{&mid, V2}, {&mid, V3},
                                {&b, V4}})
      if (std::string e = check(*pt, v); !e.empty()) return fail(e);
    const double k1t = 1 / sdot_of(a, V), k2t = 1 / sdot_of(mid, V2), k3t = 1 / sdot_of(mid, V3),
                 k4t = 1 / sdot_of(b, V4);
    const double V1 = V + h / 6 * (k1v + 4 * k2v + k4v);
    t += h / 6 * (k1t + 2 * k2t + 2 * k3t + k4t);
    V = V1;
    if (std::string e = check(b, V); !e.empty()) return fail(e);
    b.s = (k + 1 == N) ? 1.0 : s + h;
    finish(b, V, t);
    ph.samples.push_back(b);
  }
  ph.duration = t;
  ph.sigma1 = ph.samples.back().I * ph.samples.back().sdot;
  ph.ok = true;
  ph.message = "toe phase: " + format_number(t) + " s, sdot " + format_number(p0.sdot) +
               " -> " + format_number(ph.samples.back().sdot) + " 1/s, " +
               std::to_string(ph.samples.size()) + " samples";
  return ph;
}

double ToeRotation::sdot0_for_duration(const PathFunction& path, double duration,
                                       const Eigen::VectorXd& q_guess,
                                       const ToePhaseOptions& options) const {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (!(duration > 0)) return nan;
  // f(x) = duration(sdot0 = 1/x) - target rises with x and diverges where the walker stalls
  // short of s = 1; beyond that (no phase) it counts as +inf
  auto f = [&](double x) {
    const ToePhase ph = integrate(path, 1 / x, q_guess, options);
    return ph.ok ? ph.duration - duration : std::numeric_limits<double>::infinity();
  };
  double lo = duration / 16, flo = f(lo);  // sdot0 = 16 / duration: fast
  for (int i = 0; i < 30 && flo > 0; ++i) flo = f(lo /= 4);
  if (!(flo <= 0)) return nan;
  if (flo == 0) return 1 / lo;
  double hi = lo, fhi = flo;
  for (int i = 0; i < 60 && fhi < 0; ++i) {
    lo = hi;
    flo = fhi;
    fhi = f(hi *= 2);
  }
  if (!(fhi >= 0)) return nan;
  // Illinois regula falsi, geometric bisection while f(hi) is infinite
  int side = 0;
  for (int i = 0; i < 200; ++i) {
    const double x = std::isfinite(fhi) ? (lo * fhi - hi * flo) / (fhi - flo) : std::sqrt(lo * hi);
    const double fx = f(x);
    if (std::abs(fx) <= 1e-12 * duration || hi - lo <= 1e-15 * hi) return 1 / x;
    if (fx < 0) {
      lo = x;
      flo = fx;
      if (side == -1) fhi /= 2;
      side = -1;
    } else {
      hi = x;
      fhi = fx;
      if (side == 1) flo /= 2;
      side = 1;
    }
  }
  return nan;
}

}  // namespace sinew
