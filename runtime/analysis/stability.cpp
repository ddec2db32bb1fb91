#include "runtime/analysis/stability.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/solvers/nonlinear.h"

namespace sinew {

namespace {

double min_eigenvalue(const Eigen::MatrixXd& M) {
  if (M.size() == 0) return INFINITY;
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(M, Eigen::EigenvaluesOnly)
      .eigenvalues()[0];
}

std::string join(const std::vector<int>& v) {
  std::string s;
  for (int i : v) s += (s.empty() ? "" : ", ") + std::to_string(i);
  return s;
}

}  // namespace

StabilityResult analyse_stability(const Eigen::MatrixXd& H, const StabilityOptions& opt) {
  const int n = static_cast<int>(H.rows());
  if (H.cols() != n)
    throw std::invalid_argument("stability: the matrix is " + std::to_string(H.rows()) + "x" +
                                std::to_string(H.cols()) + ", not square");
  StabilityResult r;
  r.order = opt.order;
  if (r.order.empty())
    for (int i = 0; i < n; ++i) r.order.push_back(i);
  std::vector<int> sorted = r.order;
  std::sort(sorted.begin(), sorted.end());
  for (int i = 0; i < n; ++i)
    if (static_cast<int>(sorted.size()) != n || sorted[i] != i)
      throw std::invalid_argument("stability: order (" + join(r.order) +
                                  ") is not a permutation of 0.." + std::to_string(n - 1));

  const double scale = n ? H.cwiseAbs().maxCoeff() : 0;
  r.asymmetry = n ? (H - H.transpose()).cwiseAbs().maxCoeff() : 0;
  r.symmetric = r.asymmetry <= opt.sym_tol * scale;
  const Eigen::MatrixXd S = 0.5 * (H + H.transpose());
  r.eigenvalues = n ? Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(S, Eigen::EigenvaluesOnly)
                          .eigenvalues()
                    : Eigen::VectorXd(0);
  r.min_eigenvalue = n ? r.eigenvalues[0] : 0;
  const double max_abs = n ? r.eigenvalues.cwiseAbs().maxCoeff() : 0;

  Eigen::MatrixXd P(n, n);  // H with rows and columns in the chosen order
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) P(i, j) = H(r.order[i], r.order[j]);
  int first_bad = -1;
  for (int k = 1; k <= n; ++k) {
    r.minors.push_back(P.topLeftCorner(k, k).determinant());
    if (first_bad < 0 && !(r.minors.back() > 0)) first_bad = k;
  }

  r.stable = n > 0 && r.symmetric && r.min_eigenvalue > opt.rel_tol * max_abs;
  if (!r.symmetric)
    r.message = "not symmetric: max |H - H^T| = " + format_number(r.asymmetry) +
                " (max |H| = " + format_number(scale) + ")";
  else if (r.stable)
    r.message = "positive definite: lambda_min = " + format_number(r.min_eigenvalue);
  else
    r.message = "not positive definite: lambda_min = " + format_number(r.min_eigenvalue) +
                (first_bad > 0 ? "; leading minor " + std::to_string(first_bad) + " in order (" +
                                     join(r.order) + ") is " + format_number(r.minors[first_bad - 1])
                               : std::string());
  return r;
}

Eigen::MatrixXd equilibrium_stiffness(const StaticModel& model, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& p) {
  return model.static_residual_jacobian(q, p);
}

void equilibrium_stiffness(const StaticModel& model, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& p, Eigen::MatrixXd& H) {
  if (q.size() != model.nq() || p.size() != model.np())
    throw std::invalid_argument("equilibrium stiffness: q has " + std::to_string(q.size()) +
                                " entries (nq = " + std::to_string(model.nq()) + "), p has " +
                                std::to_string(p.size()) + " (np = " +
                                std::to_string(model.np()) + ")");
  H.resize(model.nq(), model.nq());
  // the kernel writes row-major; transposing a square matrix in place allocates nothing
  model.static_residual_jacobian(q.data(), p.data(), H.data());
  H.transposeInPlace();
}

Eigen::MatrixXd reduced_hessian(const Eigen::MatrixXd& H, const Eigen::MatrixXd& C) {
  const int n = static_cast<int>(H.rows());
  if (C.rows() == 0) return H;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(C, Eigen::ComputeFullV);
  const int rank = static_cast<int>(svd.rank());
  const Eigen::MatrixXd Z = svd.matrixV().rightCols(n - rank);
  return Z.transpose() * H * Z;
}

MinStiffnessResult min_stiffness_for_definiteness(const Eigen::MatrixXd& A,
                                                  const Eigen::MatrixXd& B, double rel_tol) {
  const int n = static_cast<int>(A.rows());
  if (A.cols() != n || B.rows() != n || B.cols() != n)
    throw std::invalid_argument("min stiffness: A and B must be square and of the same size");
  MinStiffnessResult r;
  const double a0 = min_eigenvalue(A);
  if (a0 > 0) {
    r.exists = true;
    r.message = "A is positive definite already (lambda_min = " + format_number(a0) + ")";
    return r;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eb(0.5 * (B + B.transpose()));
  const double bmax = eb.eigenvalues().maxCoeff();
  if (eb.eigenvalues()[0] < -1e-12 * std::max(bmax, 1.0))
    throw std::invalid_argument("min stiffness: B is not positive semidefinite (lambda_min = " +
                                format_number(eb.eigenvalues()[0]) + ")");
  // Finsler: A + k B > 0 for some k iff A > 0 on the null space of B
  const double null_tol = 1e-12 * std::max(bmax, 0.0);
  int nnull = 0;
  while (nnull < n && eb.eigenvalues()[nnull] <= null_tol) ++nnull;
  if (nnull > 0) {
    const Eigen::MatrixXd Z = eb.eigenvectors().leftCols(nnull);
    const double az = min_eigenvalue(Z.transpose() * A * Z);
    const double scale = std::max(A.cwiseAbs().maxCoeff(), 1e-300);
    if (nnull == n || !(az > 1e-12 * scale)) {
      r.message = "no k: A is not positive definite on the null space of B (lambda_min there = " +
                  format_number(az) + ")";
      return r;
    }
  }
  auto f = [&](double k) { return min_eigenvalue(A + k * B); };
  // lambda_min(A + k B) <= a0 + k bmax, so k* >= -a0 / bmax: start the bracket there
  const double floor_k = std::max(-a0, 1e-9 * std::max(A.cwiseAbs().maxCoeff(), bmax)) / bmax;
  double lo = -a0 / bmax, hi = floor_k;
  for (int i = 0; i < 200 && !(f(hi) > 0); ++i) lo = hi, hi *= 2;
  if (!(f(hi) > 0)) {
    r.message = "no k found up to " + format_number(hi);
    return r;
  }
  for (int i = 0; i < 200 && hi - lo > rel_tol * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (f(mid) > 0 ? hi : lo) = mid;
  }
  r.exists = true;
  r.k = 0.5 * (lo + hi);
  r.message = "A + k B is positive definite for k > " + format_number(r.k);
  return r;
}

}  // namespace sinew
