// The saddle-point system shared by constrained forward dynamics and the impact map:
//
//   [[M, J^T], [J, 0]] [x; -mu] = [r; c],   i.e.   M x = r + J^T mu,   J x = c,
//
// with M (n x n) symmetric positive definite and J (k x n) of any rank. Solved by the
// null-space method: a complete orthogonal decomposition of J gives the minimum-norm
// x_p with J x_p = c and the projector P = I - J^+ J onto null(J); the null-space part
// solves (P M P + I - P) y = P (r - M x_p) by Cholesky. A rank-deficient J (a flat foot's
// four rows of rank three, redundant loop rows) is handled without forming J M^-1 J^T
// (which squares the conditioning): x is unique, mu is the minimum-norm multiplier, and
// when redundant rows of c disagree, x solves J x = c in least squares.
#pragma once

#include <Eigen/Dense>

#include <string>

namespace sinew {

struct KktSolution {
  Eigen::VectorXd x;                 // n
  Eigen::VectorXd mu;                // k, minimum norm among those with J^T mu = M x - r
  int rank = 0;                      // numerical rank of J
  int redundant = 0;                 // k - rank: rows that repeat others
  double constraint_residual = 0;    // ||J x - c||_2: > 0 only for inconsistent redundant rows
  double multiplier_residual = 0;    // ||J^T mu - (M x - r)||_2, round-off level
};

// rank_tol: a pivot of the decomposition of J^T counts when above rank_tol times the largest.
// Throws std::runtime_error when M is not positive definite on the null space of J.
KktSolution solve_kkt(const Eigen::MatrixXd& M, const Eigen::MatrixXd& J, const Eigen::VectorXd& r,
                      const Eigen::VectorXd& c, double rank_tol = 1e-10);

// Minimum-norm least-squares solution of A x = b (any shape and rank) with its rank.
struct LeastSquares {
  Eigen::VectorXd x;
  int rank = 0;
  double residual = 0;  // ||A x - b||_2
};
LeastSquares solve_least_squares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b,
                                 double rank_tol = 1e-10);

}  // namespace sinew
