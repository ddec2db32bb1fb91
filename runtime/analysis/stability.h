// Stability of a static equilibrium from a symmetric stiffness matrix (the Hessian of the
// potential): leading principal minors in a chosen coordinate order, eigenvalues, symmetry,
// and a positive-definite verdict; plus the smallest k >= 0 making A + k B positive definite
// ("smallest identical joint stiffness" with B = I, or a cable stiffness with B = J^T J).
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/analysis/static_model.h"

namespace sinew {

struct StabilityOptions {
  std::vector<int> order;   // permutation of 0..n-1 for the minors; empty = natural order
  double rel_tol = 1e-9;    // positive definite when lambda_min > rel_tol * max |lambda|
  double sym_tol = 1e-9;    // symmetric when max |H - H^T| <= sym_tol * max |H|
};

struct StabilityResult {
  std::vector<double> minors;   // minors[k] = det of the leading (k+1)x(k+1) block in order
  std::vector<int> order;       // the order used
  Eigen::VectorXd eigenvalues;  // of (H + H^T)/2, ascending
  double min_eigenvalue = 0;
  double asymmetry = 0;         // max |H - H^T|
  bool symmetric = false;
  bool stable = false;          // symmetric and positive definite (strict local minimum)
  std::string message;          // e.g. "not positive definite: lambda_min = -3.1 (minor 2 < 0)"
};

// H: n x n stiffness matrix in the units of U per unit q^2 (J/rad^2). Throws
// std::invalid_argument when H is not square or order is not a permutation of 0..n-1.
StabilityResult analyse_stability(const Eigen::MatrixXd& H, const StabilityOptions& options = {});

// The stiffness matrix at an equilibrium (q, p with F_ filled, e.g. EquilibriumResult::p):
// potential_hessian + sum_i F_i d2 l_i/dq2 over the inextensible cables (= the
// static_residual_jacobian kernel). With inextensible cables this treats each one as a
// constant force F_i, so the verdict holds for cables of negligible stiffness; a stiff
// cable adds K_i J_i^T J_i (see reduced_hessian and min_stiffness_for_definiteness).
Eigen::MatrixXd equilibrium_stiffness(const StaticModel& model, const Eigen::VectorXd& q,
                                      const Eigen::VectorXd& p);
// The same into H (resized to nq x nq; nothing is allocated when it has that size already),
// for loops that evaluate it at many states.
void equilibrium_stiffness(const StaticModel& model, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& p, Eigen::MatrixXd& H);

// Z^T H Z with Z an orthonormal basis of the null space of C (m x n, e.g. the Jacobian of
// the inextensible cables' lengths): the stiffness along the motions that keep those
// lengths, i.e. the limit of infinitely stiff cables. (n - rank C) square.
Eigen::MatrixXd reduced_hessian(const Eigen::MatrixXd& H, const Eigen::MatrixXd& C);

struct MinStiffnessResult {
  bool exists = false;  // false when no k >= 0 makes A + k B positive definite
  double k = 0;         // the infimum: A + k B is positive definite for every k' > k
  std::string message;
};

// Smallest k >= 0 with A + k B positive definite, for symmetric A, B (n x n) and B positive
// semidefinite. lambda_min(A + k B) is concave and nondecreasing in k, so it crosses zero at
// most once: an upper bound is found by doubling and k is bisected to rel_tol. Existence is
// decided first (Finsler): A must be positive definite on the null space of B.
MinStiffnessResult min_stiffness_for_definiteness(const Eigen::MatrixXd& A,
                                                  const Eigen::MatrixXd& B,
                                                  double rel_tol = 1e-12);

}  // namespace sinew
