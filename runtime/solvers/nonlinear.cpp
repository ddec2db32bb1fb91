#include "runtime/solvers/nonlinear.h"

#include <unsupported/Eigen/NonLinearOptimization>

#include <cmath>
#include <cstdio>

namespace sinew {

std::string format_number(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", value);
  return buf;
}

namespace {

// One method's outcome before the two are combined.
struct Attempt {
  Eigen::VectorXd x;
  double norm = INFINITY;
  int iterations = 0;
  bool converged = false;
  std::string why;  // reason for stopping when not converged
};

// Adapts NonlinearSystem to the functor Eigen's solver expects; a negative return asks
// the solver to stop, which is how a non-finite F or J ends the iteration.
struct PowellFunctor {
  const NonlinearSystem& sys;
  bool non_finite = false;
  int operator()(const Eigen::VectorXd& x, Eigen::VectorXd& F) {
    F.resize(sys.n);
    sys.residual(x, F);
    if (!F.allFinite()) non_finite = true;
    return non_finite ? -1 : 0;
  }
  int df(const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
    J.resize(sys.n, sys.n);
    sys.jacobian(x, J);
    if (!J.allFinite()) non_finite = true;
    return non_finite ? -1 : 0;
  }
};

std::string powell_reason(Eigen::HybridNonLinearSolverSpace::Status s) {
  using namespace Eigen::HybridNonLinearSolverSpace;
  switch (s) {
    case ImproperInputParameters: return "improper input parameters";
    case RelativeErrorTooSmall: return "step became too small before |F| reached tol";
    case TooManyFunctionEvaluation: return "function evaluation limit reached";
    case TolTooSmall: return "no further improvement possible at machine precision";
    case NotMakingProgressJacobian: return "not making progress (Jacobian evaluations)";
    case NotMakingProgressIterations: return "not making progress (iterations)";
    case UserAsked: return "F or J not finite";
    case Running: break;
  }
  return "stopped";
}

Attempt run_powell(const NonlinearSystem& sys, const Eigen::VectorXd& x0,
                   const NonlinearOptions& opt) {
  PowellFunctor f{sys};
  Eigen::HybridNonLinearSolver<PowellFunctor> solver(f);
  solver.parameters.maxfev = opt.max_iterations;
  // the step-size test must not stop the iteration before |F| <= tol does
  solver.parameters.xtol = 1e-15;
  Attempt a;
  a.x = x0;
  auto status = solver.solveInit(a.x);
  while (status == Eigen::HybridNonLinearSolverSpace::Running && solver.fnorm > opt.tol)
    status = solver.solveOneStep(a.x);
  a.iterations = static_cast<int>(solver.nfev);
  a.norm = f.non_finite ? INFINITY : solver.fnorm;
  a.converged = a.norm <= opt.tol;
  if (!a.converged) a.why = powell_reason(status);
  return a;
}

// Jacobians up to this size are factorised in storage of a fixed capacity: Eigen's
// Householder updates evaluate tau * v into a temporary of the matrix's largest size, which
// then lives on the stack instead of the heap. Larger systems use MatrixXd and allocate
// those temporaries in every factorisation.
constexpr int kFixedCapacity = 24;
using CapacityMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kFixedCapacity, kFixedCapacity>;

// The Newton step from an LU with partial pivoting, written out: at the sizes of these systems
// (a few to a few tens of unknowns) Eigen's LU and its triangular solves, tuned for large
// blocked matrices, cost several times the arithmetic. Returns false, leaving dx undefined,
// when the smallest pivot is below kPivotRatio times the largest: J is then (nearly) singular
// and the caller takes the step from the rank-revealing QR instead.
constexpr double kPivotRatio = 1e-12;

template <class Matrix>
bool small_lu_step(const Eigen::MatrixXd& J, const Eigen::VectorXd& F, Matrix& lu,
                   Eigen::VectorXi& perm, Eigen::VectorXd& dx) {
  const Eigen::Index n = J.rows();
  lu = J;
  double largest = 0, smallest = INFINITY;
  for (Eigen::Index k = 0; k < n; ++k) {
    Eigen::Index p = k;
    for (Eigen::Index i = k + 1; i < n; ++i)
      if (std::abs(lu(i, k)) > std::abs(lu(p, k))) p = i;
    perm[k] = static_cast<int>(p);
    if (p != k) lu.row(k).swap(lu.row(p));
    const double pivot = lu(k, k);
    largest = std::max(largest, std::abs(pivot));
    smallest = std::min(smallest, std::abs(pivot));
    if (pivot == 0) return false;
    for (Eigen::Index i = k + 1; i < n; ++i) {
      const double l = lu(i, k) /= pivot;
      for (Eigen::Index j = k + 1; j < n; ++j) lu(i, j) -= l * lu(k, j);
    }
  }
  if (!(smallest > kPivotRatio * largest)) return false;
  dx = -F;
  for (Eigen::Index k = 0; k < n; ++k) std::swap(dx[k], dx[perm[k]]);
  for (Eigen::Index i = 1; i < n; ++i)
    for (Eigen::Index j = 0; j < i; ++j) dx[i] -= lu(i, j) * dx[j];
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    for (Eigen::Index j = i + 1; j < n; ++j) dx[i] -= lu(i, j) * dx[j];
    dx[i] /= lu(i, i);
  }
  return true;
}

// dx = the least-squares solution of J dx = -F that qr.solve(-F) gives, computed in the
// caller's workspace c (n): Eigen's solve allocates its right-hand side on every call.
// The same operations in the same order as ColPivHouseholderQR::_solve_impl, so the same
// numbers.
template <class QR>
void solve_in_place(const QR& qr, const Eigen::VectorXd& F, Eigen::VectorXd& c,
                    Eigen::VectorXd& dx) {
  const Eigen::Index nz = qr.nonzeroPivots();
  if (nz == 0) {
    dx.setZero();
    return;
  }
  c = -F;
  c.applyOnTheLeft(qr.householderQ().setLength(nz).adjoint());
  qr.matrixQR().topLeftCorner(nz, nz).template triangularView<Eigen::Upper>().solveInPlace(
      c.head(nz));
  const auto& perm = qr.colsPermutation().indices();
  for (Eigen::Index i = 0; i < nz; ++i) dx[perm[i]] = c[i];
  for (Eigen::Index i = nz; i < dx.size(); ++i) dx[perm[i]] = 0;
}

// Every vector and matrix of the iteration, the QR factorisation included, is allocated here
// once: an iteration of a system of up to kFixedCapacity unknowns allocates nothing when the
// system's callbacks do not (tests/unit/test_runtime_workspace.cpp counts).
template <class QRMatrix>
Attempt run_newton_with(const NonlinearSystem& sys, const Eigen::VectorXd& x0,
                        const NonlinearOptions& opt) {
  const int n = sys.n;
  Attempt a;
  a.x = x0;
  Eigen::VectorXd F(n), Ft(n), dx(n), xt(n), c(n);
  Eigen::MatrixXd J(n, n);
  QRMatrix lu(n, n);
  Eigen::VectorXi perm(n);
  Eigen::ColPivHouseholderQR<QRMatrix> qr(n, n);
  sys.residual(a.x, F);
  if (!F.allFinite()) {
    a.why = "F not finite at the initial guess";
    return a;
  }
  a.norm = F.norm();
  while (a.norm > opt.tol) {
    if (a.iterations >= opt.max_iterations) {
      a.why = "iteration limit reached";
      return a;
    }
    sys.jacobian(a.x, J);
    if (!J.allFinite()) {
      a.why = "J not finite";
      return a;
    }
    // A well-conditioned J gets the step from a partial-pivoting LU (a fifth of the QR's
    // cost at these sizes, and the same step to rounding); a (nearly) singular one from the
    // column-pivoting QR, whose least-squares step is still usable there.
    const bool use_qr = !small_lu_step(J, F, lu, perm, dx);
    if (use_qr) {
      qr.compute(J);
      solve_in_place(qr, F, c, dx);
    }
    if (!dx.allFinite()) {
      a.why = "Newton step not finite (singular Jacobian)";
      return a;
    }
    ++a.iterations;
    // Armijo backtracking on phi = |F|^2 / 2: accept t when phi(x + t dx) <= (1 - 2c t) phi
    const double phi = 0.5 * a.norm * a.norm, c = 1e-4;
    double t = 1.0, phit = INFINITY;
    for (int k = 0; k < 40; ++k, t *= 0.5) {
      xt = a.x + t * dx;
      sys.residual(xt, Ft);
      phit = Ft.allFinite() ? 0.5 * Ft.squaredNorm() : INFINITY;
      if (phit <= (1 - 2 * c * t) * phi) break;
    }
    if (!(phit < phi)) {
      if (!use_qr) qr.compute(J);  // for the rank in the message
      a.why = qr.rank() < n ? "line search failed (singular Jacobian, rank " +
                                  std::to_string(qr.rank()) + " of " + std::to_string(n) + ")"
                            : "line search failed (no descent along the Newton step)";
      return a;
    }
    a.x = xt;
    F = Ft;
    a.norm = F.norm();
  }
  a.converged = true;
  return a;
}

Attempt run_newton(const NonlinearSystem& sys, const Eigen::VectorXd& x0,
                   const NonlinearOptions& opt) {
  return sys.n <= kFixedCapacity ? run_newton_with<CapacityMatrix>(sys, x0, opt)
                                 : run_newton_with<Eigen::MatrixXd>(sys, x0, opt);
}

std::string summary(const Attempt& a, const char* method) {
  if (a.converged)
    return "converged in " + std::to_string(a.iterations) + " iterations, |F| = " +
           format_number(a.norm) + " (" + method + ")";
  return std::string(method) + ": " + a.why;
}

}  // namespace

NonlinearResult solve_nonlinear(const NonlinearSystem& sys, const Eigen::VectorXd& x0,
                                const NonlinearOptions& opt) {
  NonlinearResult r;
  if (x0.size() != sys.n || !sys.residual || !sys.jacobian) {
    r.x = x0;
    r.residual_norm = INFINITY;
    r.message = "invalid system: initial guess has size " + std::to_string(x0.size()) +
                ", system has " + std::to_string(sys.n) + " unknowns";
    return r;
  }
  if (sys.n == 0) {
    r.x = x0;
    r.converged = true;
    r.method = "none (no unknowns)";
    r.message = "converged: no unknowns";
    return r;
  }

  std::string reasons;
  Attempt best;
  auto take = [&](Attempt a, const char* method) {
    r.iterations += a.iterations;
    reasons += (reasons.empty() ? "" : "; ") + summary(a, method);
    if (a.converged || a.norm < best.norm || best.x.size() == 0) {
      best = std::move(a);
      r.method = method;
    }
  };
  // Auto: Powell's trust region first, Newton only when it fails. Newton first would be about
  // half the cost where both converge (bench_quail), but from a poor start its full steps
  // reach roots far from it: quail_leg_3cables' default rest lengths gave a critical point
  // with joints turned by 2-5 rad where Powell reports that there is none nearby.
  const bool newton = opt.method != NonlinearMethod::PowellHybrid;
  const bool powell = opt.method != NonlinearMethod::DampedNewton;
  if (powell) take(run_powell(sys, x0, opt), "Powell hybrid");
  if (newton && !best.converged) {
    // Newton restarts from Powell's point only when that point is better than x0
    Eigen::VectorXd start = x0;
    if (best.x.size() == sys.n) {
      Eigen::VectorXd F0(sys.n);
      sys.residual(x0, F0);
      if (!(F0.allFinite() && F0.norm() <= best.norm)) start = best.x;
    }
    take(run_newton(sys, start, opt), "damped Newton");
  }

  r.x = best.x;
  r.converged = best.converged;
  r.residual_norm = best.norm;
  r.message = r.converged ? summary(best, r.method.c_str())
                          : "did not converge after " + std::to_string(r.iterations) +
                                " iterations, |F| = " + format_number(r.residual_norm) + " (" +
                                reasons + ")";
  return r;
}

}  // namespace sinew
