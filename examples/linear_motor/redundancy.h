// Actuation redundancy, the extension the linear-motor paper proposes in its conclusion
// (Chevallereau, Wenger, Aoustin et al. 2021, section 7): four motors out of {Ma, Mak, Mk,
// Mkh, Mh} on the three joints. Gamma = A F with A = J^T (3 x 4, A_ji = dL_i/dq_j) no longer
// fixes F: F = F_LS + t n, n spanning the null space of A. Two distributions:
//   least squares  F = A^T (A A^T)^-1 Gamma  (minimum sum F^2 at each instant, hence C2), and
//   minimax        t minimising max_i |F_LS_i + t n_i|, a convex piecewise-linear problem in
//                  one variable, solved exactly (its minimum is at a crossing of two of the
//                  eight lines +-(F_LS_i + t n_i)).
// The attachment points are optimised as for three motors (design.h: mu C1 + C2 in epigraph
// form, SLSQP, the same regions and singularity margin) with exact gradients for both: the
// least-squares forces are a closed form; the minimax forces solve A F = Gamma together with
// s_i F_i = s_j F_j for their two active motors, which is differentiable while that active
// set holds.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

#include "examples/linear_motor/design.h"

namespace sinew::linear_motor {

using LeverArms = Eigen::Matrix<double, 3, 4>;  // A = J^T of the four motors

// A vector spanning the null space of A (the generalised cross product of its rows: zero
// only where A has rank < 3).
Eigen::Vector4d null_vector(const LeverArms& A);
Eigen::Vector4d least_squares_forces(const LeverArms& A, const Eigen::Vector3d& tau);

// The exact minimiser of g(t) = max_i |f0_i + t n_i| (n != 0) over the motors the null
// space moves (n_i != 0; the others' forces do not depend on t, so t is optimal for all four
// and `value` is the max over all four). Lines are numbered 2i (+f_i) and 2i + 1 (-f_i);
// `rising` and `falling` are the active lines of largest and smallest slope at t, which pin
// the optimum.
struct MinimaxStep {
  double t = 0, value = 0;
  int rising = -1, falling = -1;
};
MinimaxStep minimax_step(const Eigen::Vector4d& f0, const Eigen::Vector4d& n);

// Minimax forces at one instant; `row`, when given, receives the constraint e F = 0
// (s_r e_r - s_f e_f, the two active lines equal) that holds with A F = Gamma while the
// active set does: the exact derivative of the forces follows from [A; e] dF = -dA F.
Eigen::Vector4d minimax_forces(const LeverArms& A, const Eigen::Vector3d& tau,
                               Eigen::RowVector4d* row = nullptr);

enum class Distribution { kLeastSquares, kMinimax };
const char* distribution_name(Distribution d);  // "least squares", "minimax"

struct RedundantArchitecture {
  int number = 0;                // R1..R5 in the order of redundant_architectures()
  std::array<int, 4> motors{};   // Motor types
  std::string label() const;     // "Ma, Mak, Mkh, Mh"
};
// The four-motor sets that can produce any torque: those holding one of the eight
// three-motor architectures (otherwise A is structurally of rank < 3). All five qualify.
std::vector<RedundantArchitecture> redundant_architectures();

struct RedundantResult {
  RedundantArchitecture arch;
  Distribution distribution = Distribution::kLeastSquares;
  std::vector<MotorDesign> motors;  // in arch.motors order
  double c1 = 0, c2 = 0, lower_bound = 0;
  double start_c1 = 0, start_c2 = 0;  // the best start (from the three-motor designs)
  std::string start_from;             // the three-motor architecture that start extends
                                      // ("2"), or "extra" (optimise's `extra` starts)
  double min_rank_margin = 0;         // smallest sigma_3(A) over the samples, m (A of rank 3)
  bool converged = false;
  int starts = 0, evaluations = 0;
  std::string message;
  double above_bound() const { return 100 * (c1 / lower_bound - 1); }  // %
};

class RedundantDesigner {
 public:
  // Uses base's kernels, samples D, options and attachment regions.
  explicit RedundantDesigner(const LegDesigner& base);

  // Forces of the four motors at every sample (N x 4), kernel parameters p.
  Eigen::MatrixXd forces(const RedundantArchitecture& arch, const Eigen::VectorXd& p,
                         Distribution dist) const;
  RedundantResult evaluate(const RedundantArchitecture& arch, const Eigen::VectorXd& p,
                           Distribution dist) const;
  // The paper's bound (section 6) with four motors: per joint, peak torque over 0.1 m times
  // the motors on it (|Gamma_j| <= sum_i |A_ji| |F_i| <= k_j 0.1 C1 holds for any split).
  double lower_bound(const RedundantArchitecture& arch) const;
  // Starts: every three-motor design in `three` whose motors are in arch, the fourth motor
  // taken from the best (mu C1 + C2) design that has it; plus `extra` (kernel parameters).
  RedundantResult optimise(const RedundantArchitecture& arch, Distribution dist,
                           const std::vector<DesignResult>& three,
                           const std::vector<Eigen::VectorXd>& extra = {}) const;
  Eigen::VectorXd params(const RedundantResult& r) const;
  // Largest relative difference between the exact gradients (C2 and every force) and
  // central differences at p, as LegDesigner::gradient_error.
  double gradient_error(const RedundantArchitecture& arch, const Eigen::VectorXd& p,
                        Distribution dist) const;

 private:
  struct Problem;
  LeverArms lever_arms(const RedundantArchitecture& arch, const Eigen::VectorXd& p,
                       size_t sample) const;

  const LegDesigner& base_;
  int k_jac_, k_jac_dp_;
};

}  // namespace sinew::linear_motor
