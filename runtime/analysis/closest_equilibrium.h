// The equilibrium closest to a reference posture when chosen cables act as force generators
// (muscles, motors) with forces bounded below:
//   minimise   || W (q - q_ref) ||^2
//   subject to g(q) + sum_i F_i dl_i/dq = 0,   F_i >= F_min_i
// over (q, F), where g = potential_gradient with the generators' own elastic contribution
// removed (active_<cable> = 0). The equality Jacobian [H_g + sum_i F_i d2l_i/dq2, J^T] is
// exact, from potential_hessian and cable_length_hessian. The joints' ranges of the model
// (StaticModelInfo::q_lower/q_upper, the spec's `range:`) bound q together with the
// problem's own q_lower/q_upper (the tighter of the two); a stop carries no reaction here:
// the generators alone hold the posture, which only the ranges confine.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/analysis/static_model.h"
#include "runtime/solvers/nlp.h"

namespace sinew {

struct ClosestEquilibriumProblem {
  Eigen::VectorXd p;                     // np; the generators' F_/active_ slots are overwritten
  std::vector<std::string> generators;   // cable names; every inextensible cable must be one
  Eigen::VectorXd q_ref;                 // nq, reference posture
  Eigen::MatrixXd W;                     // r x nq weight (e.g. lower-triangular ones: absolute
                                         // angles from relative ones); empty = identity
  Eigen::VectorXd F_min;                 // one per generator, N
  Eigen::VectorXd q_lower, q_upper;      // nq each; empty = unbounded (beyond the ranges)
  bool joint_ranges = true;              // also bound q by the model's joint ranges
  Eigen::VectorXd q0;                    // nq start; empty = q_ref
  Eigen::VectorXd F0;                    // one per generator start; empty = F_min (or 0 if -inf)
};

struct ClosestEquilibriumOptions {
  NlpOptions nlp;
  int random_starts = 0;   // extra starts: q0 + uniform(-start_spread, start_spread) per joint
  double start_spread = 0.5;  // rad (or m)
  unsigned seed = 1;       // of the extra starts, for reproducible runs
};

struct ClosestEquilibriumResult {
  Eigen::VectorXd q;                     // nq
  std::vector<std::string> generators;
  Eigen::VectorXd forces;                // one per generator, N
  double objective = 0;                  // ||W (q - q_ref)||^2
  double residual = 0;                   // ||g + J^T F||_2 at the answer
  bool success = false;
  std::string message;
  int starts = 0;                        // solves run (1 + random_starts)
  int evaluations = 0;                   // objective evaluations, all starts together
  // coordinates on a bound of their joint's range at the answer, as "q2 at the upper end
  // of its range (0.2)"; also in the message
  std::vector<std::string> on_range_bounds;
};

// Throws std::invalid_argument on unknown cables, an inextensible cable missing from the
// generators (its length constraint is not part of this problem) or inconsistent sizes.
// The best successful start wins; without one, the least infeasible start is returned with
// success = false.
ClosestEquilibriumResult closest_equilibrium(const StaticModel& model,
                                             const ClosestEquilibriumProblem& problem,
                                             const ClosestEquilibriumOptions& options = {});

}  // namespace sinew
