// Joint ranges as unilateral stops in the simulator (SimulationOptions::stops). Each
// bounded side of a coordinate is a stop, with one of three actions:
//  - StopAction::End (the default): the run ends at the stop; Trajectory::message names the
//    coordinate, the side and the bound ("'q2' reached its lower stop -0.5 at t = ..."). A
//    run that leaves a joint's range never continues silently.
//  - StopAction::Plastic: an impact with e = 0, after which the coordinate is held on its
//    bound: a constraint row qdd_i = 0 joins the dynamics (q_i = bound in the projection)
//    while the stop's reaction pushes into the range; the reaction crossing 0 (it would
//    pull) is a root of the integrator and releases the coordinate.
//  - StopAction::Restitution with e in [0, 1]: an impact with qd+_i = -e qd-_i. When the
//    speed after it is below rest_speed (the chattering guard: the bounces of e < 1 would
//    otherwise shrink without end) the impact is taken as plastic and the coordinate held.
// The impact is the KKT system with every constraint that holds through it:
//    M (qd+ - qd-) = J^T mu,   J qd+ = (0, ..., 0, -e qd-_i)
// J the loop closures, the active ground contacts (no slip: both rows), the other held stops
// and the impacting row last. An active contact whose normal impulse would pull, or a held
// stop whose impulse would pull, is released and the impact solved again (most negative
// first), so the outcome never pulls on the ground or on a stop.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/forward_dynamics.h"

namespace sinew {

enum class StopAction { End, Plastic, Restitution };

struct JointStops {
  Eigen::VectorXd lower, upper;     // nq each, rad or m; -inf / +inf: no stop on that side
  std::vector<std::string> names;   // coordinate names (for the messages)
  std::vector<StopAction> action;   // per coordinate; empty: StopAction::End for all
  std::vector<double> restitution;  // per coordinate, e in [0, 1] (Restitution); empty: 0
  // rad/s (m/s): slower after a restitution impact = at rest, held as after a plastic one.
  double rest_speed = 1e-3;

  bool empty() const { return lower.size() == 0; }
  StopAction action_of(int i) const { return action.empty() ? StopAction::End : action[i]; }
  double restitution_of(int i) const {
    return action_of(i) == StopAction::Restitution && !restitution.empty() ? restitution[i] : 0;
  }
};

// Throws std::invalid_argument for sizes other than nq (action / restitution may be empty),
// lower >= upper, e outside [0, 1] or rest_speed < 0.
void check_joint_stops(const JointStops& stops, int nq);

// One bounded side of a coordinate: its root function is sign * (q_i - bound) (> 0 inside)
// while free and sign * reaction while held (>= 0 while the stop holds).
struct StopSide {
  int coordinate = -1;
  double bound = 0;
  double sign = 1;  // +1 lower stop, -1 upper
  const char* side() const { return sign > 0 ? "lower" : "upper"; }
  bool operator==(const StopSide& o) const { return coordinate == o.coordinate && sign == o.sign; }
};
std::vector<StopSide> stop_sides(const JointStops& stops);

struct StopImpactResult {
  Eigen::VectorXd qd_plus;                 // n
  double impulse = 0;                      // on the stop, into the range > 0 (N s or N m s)
  ContactSet contacts;                     // the contacts held through the impact
  std::vector<StopSide> held;              // the other stops held through it
  std::vector<std::string> released;       // what it released (would have pulled), messages
};

// The impact of coordinate `side.coordinate` on its stop with coefficient e at (q, qd-):
// see the header comment. contacts / held: what is held before it.
StopImpactResult stop_impact(const DynamicModel& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd_minus, const Eigen::VectorXd& p,
                             const ContactSet& contacts, const std::vector<StopSide>& held,
                             const StopSide& side, double e, const DynamicsOptions& options = {});

}  // namespace sinew
