// Joint ranges in the analyses: per coordinate [lo, hi] (rad or m; +-inf where the spec gives
// none), the angles as a person reads them (wrapped to the range, or to (-pi, pi] around
// the reference configuration), and the equilibrium with the ranges as bounds.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"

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

// The coordinates a stop holds at q: those within tol (rad or m) of a bound whose stop carries
// the static residual there (Q_stop = static_residual, from -dU/dq - J^T F + Q_stop = 0)
// pushing into the range: > 0 at the lower bound, < 0 at the upper. A coordinate on a bound
// whose stop would have to pull (or carries nothing) is not held; one that pulls is named in
// `pulling`.
struct StopsAtQ {
  std::vector<ActiveBound> held;
  std::vector<bool> mask;            // nq: held by its stop
  std::vector<std::string> pulling;  // "q1 is on its upper bound 1.6 but the stop would pull"
};
StopsAtQ stops_at(const JointRanges& ranges, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& residual, double tol = 1e-8);

// The held mask (nq) of a bounded solve's active bounds: a bound counts when its reaction
// pushes into the range (a bound touched with no reaction leaves the coordinate free).
std::vector<bool> held_coordinates(const JointRanges& ranges,
                                   const std::vector<ActiveBound>& active);

// The verdict of an equilibrium some of whose coordinates rest on stops that carry a
// reaction: those coordinates cannot move at first order (the stop's reaction is a strictly
// active inequality), so stability is positive definiteness of H on the free coordinates
// (H with the held rows and columns removed; options.order, over all coordinates, is
// restricted to the free ones). All coordinates held: stable, no eigenvalues
// (min_eigenvalue = +inf). The message names the held coordinates.
StabilityResult analyse_stability_on_stops(const Eigen::MatrixXd& H, const std::vector<bool>& held,
                                           const std::vector<std::string>& names,
                                           const StabilityOptions& options = {});

// H with the rows and columns of the held coordinates removed.
Eigen::MatrixXd free_block(const Eigen::MatrixXd& H, const std::vector<bool>& held);

}  // namespace sinew
