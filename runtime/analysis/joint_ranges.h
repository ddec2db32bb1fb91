// Joint ranges in the analyses: per coordinate [lo, hi] (rad or m; +-inf where the spec gives
// none), the angles as a person reads them (wrapped to the range, or to (-pi, pi] around
// the reference configuration), and the equilibrium with the ranges as bounds.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/analysis/equilibrium.h"

namespace sinew {

struct JointRanges {
  Eigen::VectorXd lo, hi;    // nq each, m or rad; -inf / +inf: no range
  std::vector<bool> angle;   // nq: a rotation (rad), reported modulo 2 pi
  std::vector<std::string> names;  // coordinate names, for messages

  bool any() const;  // some coordinate has a range
};

// q with every angle moved by a multiple of 2 pi: into its range when some multiple fits
// (the one nearest the range's middle when several do), else as close to it as possible;
// an angle without a range goes to (reference - pi, reference + pi].
Eigen::VectorXd wrap_for_report(const JointRanges& r, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& reference);

// Coordinates of q (already wrapped) outside their ranges by more than tol (rad or m), as
// "q1 = 2.1 is outside its range [-0.5, 1.6]".
std::vector<std::string> outside_ranges(const JointRanges& r, const Eigen::VectorXd& q,
                                        double tol = 1e-9);

// Angles that moved more than a full turn between start and q, as warnings.
std::vector<std::string> full_turn_warnings(const JointRanges& r, const Eigen::VectorXd& start,
                                            const Eigen::VectorXd& q);

// The static equilibrium with the ranges as bounds: a local minimum of U(q) over
// lo <= q <= hi with the inextensible cables held at their lengths (SLSQP, runtime/solvers/
// nlp.h), from input.q0 moved into the bounds. Tension-only elastic cables that would push
// are released and the problem solved again, as solve_equilibrium does. The tensions of the
// inextensible cables are the multipliers of the length constraints, from the equations of
// the coordinates off their bounds; each coordinate on a bound is listed in active_bounds
// with the torque (force) the stop carries. residual: |static residual| over the free
// coordinates and the length constraints. Unlike solve_equilibrium it finds minima only.
EquilibriumResult solve_bounded_equilibrium(const StaticModel& model, const EquilibriumInput& input,
                                            const JointRanges& ranges,
                                            const EquilibriumOptions& options = {});

}  // namespace sinew
