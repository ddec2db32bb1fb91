#include "runtime/dynamics/kkt.h"

#include <stdexcept>

namespace sinew {

LeastSquares solve_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                 double rank_tol) {
  LeastSquares out;
  if (A.cols() == 0) {
    out.x.resize(0);
    out.residual = b.norm();
    return out;
  }
  if (A.rows() == 0) {
    out.x = Eigen::VectorXd::Zero(A.cols());
    return out;
  }
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(rank_tol);
  cod.compute(A);
  out.x = cod.solve(b);
  out.rank = static_cast<int>(cod.rank());
  out.residual = (A * out.x - b).norm();
  return out;
}

KktSolution solve_kkt(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                      const Eigen::VectorXd& c, double rank_tol) {
  const int n = static_cast<int>(M.rows()), k = static_cast<int>(J.rows());
  KktSolution s;
  if (k == 0) {
    Eigen::LLT<Eigen::MatrixXd> llt(M);
    if (llt.info() != Eigen::Success)
      throw std::runtime_error("mass matrix is not positive definite");
    s.x = llt.solve(r);
    s.mu.resize(0);
    return s;
  }
  // null-space method with the orthogonal projector P = I - J^+ J onto null(J), built from
  // vector solves of a complete orthogonal decomposition of J (no J M^-1 J^T)
  Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
  cod.setThreshold(rank_tol);
  cod.compute(J);
  s.rank = static_cast<int>(cod.rank());
  s.redundant = k - s.rank;
  const Eigen::VectorXd xp = cod.solve(c);  // minimum-norm (least-squares) J x = c
  Eigen::MatrixXd P = Eigen::MatrixXd::Identity(n, n);
  for (int j = 0; j < n; ++j) P.col(j) -= cod.solve(Eigen::VectorXd(J.col(j)));
  P = 0.5 * (P + P.transpose());
  // on null(J) solve P M P y = P (r - M xp); the (I - P) term keeps the matrix definite
  const Eigen::MatrixXd A = P * M * P + (Eigen::MatrixXd::Identity(n, n) - P);
  Eigen::LLT<Eigen::MatrixXd> llt(A);
  if (llt.info() != Eigen::Success)
    throw std::runtime_error(
        "mass matrix is not positive definite on the null space of the constraints");
  const Eigen::VectorXd x = xp + P * llt.solve(P * (r - M * xp));
  const Eigen::VectorXd f = M * x - r;
  s.mu = solve_least_squares(J.transpose(), f, rank_tol).x;
  s.x = x;
  s.constraint_residual = (J * x - c).norm();
  s.multiplier_residual = (J.transpose() * s.mu - f).norm();
  return s;
}

}  // namespace sinew
