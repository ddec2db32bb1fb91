// Joint ranges as stops in the simulator, as event hooks (SimulationOptions::hooks): one
// guard per bounded side of each coordinate (q - lo crossing 0 downward, hi - q crossing 0
// downward). What happens at the stop:
//  - StopAction::End (default): the run ends there; Trajectory::message names the joint,
//    the side and the bound ("stopped by event 'q2 reached its lower stop -0.5'"). A run
//    that leaves a joint's range never continues silently.
//  - StopAction::Restitution: an impact at the stop with coefficient e in [0, 1]: the
//    post-impact velocity solves the impact KKT system
//        M (qd+ - qd-) = e_i lambda + J_Phi^T mu,  J_Phi qd+ = 0,  qd+_i = -e qd-_i
//    (the loop closures hold through it; active ground contacts are not part of it, so use
//    it where no contact is active at the stop). When the speed after it is below
//    rest_speed (always for e = 0, a plastic stop) the joint has come to rest on its stop,
//    which this event cannot hold: the run ends there and says so. The run restarts 1e-10
//    (relative) inside the range after each impact, so that a rebound falling back through
//    the stop within one step is still a sign change of its guard.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/dynamics/simulate.h"

namespace sinew {

enum class StopAction { End, Restitution };

struct JointStops {
  Eigen::VectorXd lower, upper;     // nq each, rad or m; -inf / +inf: no stop on that side
  std::vector<std::string> names;   // coordinate names (for the messages)
  StopAction action = StopAction::End;
  double restitution = 0;           // e, StopAction::Restitution
  // rad/s (m/s): slower after an impact = at rest. It must exceed the rebound speed the
  // restart just inside the stop feeds (about sqrt(2 |Q_i| 1e-10 / M_ii), Q_i the force
  // onto the stop), or the bounces settle on that instead of ending.
  double rest_speed = 1e-3;
};

// The hooks for `stops` (append them to SimulationOptions::hooks). The model and p must
// outlive the simulation (the restitution impact reads the mass matrix and the loop rows).
// Throws std::invalid_argument for bad sizes, lower >= upper or e outside [0, 1].
std::vector<EventHook> joint_stop_hooks(const DynamicModel& model, const Eigen::VectorXd& p,
                                        const JointStops& stops);

}  // namespace sinew
