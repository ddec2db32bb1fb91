// Hybrid simulation of a constrained mechanism with unilateral ground contacts.
//
// Continuous phases: the index-1 ODE y = (q, qd), ydot = (qd, qdd) with qdd from the KKT
// solve (forward_dynamics) for the loops and the active contacts, integrated by SUNDIALS
// CVODE (BDF or Adams, Newton iteration with a dense difference-quotient Jacobian). An
// active contact is a no-slip point pinned at its anchor: (x at touchdown, 0).
// Drift: by default CVODE's projection (BDF only) after every accepted step, q onto
// {Phi(q) = 0, contact points at their anchors} by Gauss-Newton with minimum-norm steps,
// then qd onto the null space of the stacked J; Baumgarte stabilisation
// (Jdot qd + 2 alpha J qd + beta^2 Phi in the constraint row) for Adams; or none.
// Events (CVODE rootfinding, one function per contact): an inactive contact's height
// crossing 0 downward is an impact (plastic_impact; the first consistent outcome from the
// all-lift-off end, or from the all-stay end with ImpactPreference::Stay);
// an active contact's normal force crossing 0 downward is a lift-off. After every event
// the integrator restarts, and contacts that would pull are released one at a time.
// Joint stops (SimulationOptions::stops, runtime/dynamics/joint_stops.h): one root function
// per bounded side of a coordinate, sign * (q_i - bound) while free (an impact, or the end
// of the run) and sign * reaction while held on the stop (a release when it would pull).
// The caller's own events (SimulationOptions::hooks: a support switch of massless legs, a
// push, a fall) are root functions of (t, q, qd) found by the same rootfinding; their
// action may change the state and whatever discrete state the controller reads.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/forward_dynamics.h"
#include "runtime/dynamics/joint_stops.h"

namespace sinew {

enum class Integrator { Bdf, Adams };
enum class Stabilisation { Projection, Baumgarte, None };
enum class ImpactPreference { LiftOff, Stay };

// Generalized forces tau (n) applied at time t (s) and state (q, qd); empty: passive.
using Controller =
    std::function<Eigen::VectorXd(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd)>;

// A discrete event of the caller's: CVODE locates guard(t, q, qd) crossing 0 in
// `direction` (-1 downward, +1 upward, 0 either), then action(t, q, qd) runs at the root;
// it may change q and qd (an impulse) and the caller's discrete state (which foot
// supports, where: read by the Controller), and returning false ends the run there
// (Trajectory::completed stays false). The integrator restarts after it.
struct EventHook {
  std::string name;  // in the event message: "event 'switch' at t = 0.52"
  std::function<double(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd)> guard;
  int direction = -1;
  std::function<bool(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd)> action;
};

struct SimulationOptions {
  Integrator integrator = Integrator::Bdf;
  Stabilisation stabilisation = Stabilisation::Projection;  // needs Integrator::Bdf
  double rtol = 1e-10, atol = 1e-10;   // CVODE tolerances on y = (q, qd)
  double projection_tol = 1e-12;       // target max |Phi| (m) of the projection
  double baumgarte_alpha = 20, baumgarte_beta = 20;  // 1/s
  long max_steps = 5000000;            // CVODE steps over the whole run
  int max_events = 1000;
  ImpactPreference impact_preference = ImpactPreference::LiftOff;  // when both are consistent
  // Stop right after an impact of one of these contacts (the step of a walker): the last
  // sample is the post-impact state, Trajectory::stopped_at_event that impact.
  std::vector<int> stop_after_impact_of;
  DynamicsOptions dynamics;
  // Called at every output sample with (t, q, qd); returning false stops the run.
  std::function<bool(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd)> progress;
  JointStops stops;                    // joint ranges as stops; empty: none
  std::vector<EventHook> hooks;        // the caller's events, after the stops' roots
};

struct TrajectorySample {
  double t = 0;                       // s
  Eigen::VectorXd q, qd;              // n
  double kinetic = 0, energy = 0;     // J; energy = T + U (NaN without a potential kernel)
  double constraint_residual = 0;     // max |Phi| over loops and active contacts (m)
  double velocity_residual = 0;       // max |J qd| of the stacked rows
  std::vector<int> contacts;          // active contact indices
  std::vector<int> held;              // coordinates held on a joint stop
  std::vector<double> stop_reactions; // per held coordinate: N m or N, pushing into the range
};

struct SimulationEvent {
  // StopImpact: a coordinate reached a stop (rebound, or held after it: `held`); StopRelease:
  // a held coordinate leaves its stop (the reaction would pull); StopEnd: a stop with
  // StopAction::End ended the run.
  enum class Kind { Impact, LiftOff, Hook, StopImpact, StopRelease, StopEnd };
  Kind kind = Kind::Impact;
  double t = 0;                       // s
  int contact = -1;                   // the contact touching down / lifting off
  int hook = -1;                      // Kind::Hook: index into SimulationOptions::hooks
  // the stop events: the coordinate, its side (-1 lower, +1 upper) and bound, its velocity
  // before / after, the impulse (into the range > 0, N s or N m s), held after it
  int coordinate = -1, side = 0;
  double bound = 0, velocity_before = 0, velocity_after = 0, impulse = 0;
  bool held = false;
  std::vector<int> before, after;     // active contacts
  double kinetic_before = 0, kinetic_after = 0;  // J
  std::string message;  // "impact of 'foot' at t = 0.452: contacts now 'foot' (outcome 1 of 1)"
};

struct Trajectory {
  std::vector<TrajectorySample> samples;  // at the requested output times reached
  std::vector<SimulationEvent> events;
  bool completed = false;                 // every output time reached
  int stopped_at_event = -1;              // index in events of the stop_after_impact_of impact
  long steps = 0, rhs_evals = 0;          // CVODE counters, summed over phases
  // "completed: 1001 samples, 2 events, 13021 steps" or why it stopped
  std::string message;
};

// output_times: ascending, the first >= 0 is the start time t0 = output_times[0].
// (q0, qd0): initial state; with stabilisation on it is first projected onto the manifold.
// Throws std::invalid_argument for bad sizes, unsorted times or Projection with Adams.
Trajectory simulate(const DynamicModel& model, const Eigen::VectorXd& q0,
                    const Eigen::VectorXd& qd0, const Eigen::VectorXd& p,
                    const ContactSet& initial_contacts, const std::vector<double>& output_times,
                    const SimulationOptions& options = {}, const Controller& controller = {});

}  // namespace sinew
