// Closed-loop walking with the hybrid simulator (runtime/dynamics/simulate.h): a tracking
// feedback on the actuated joints around a reference (an optimised gait's joint paths and
// torques), one step of the walker up to the impact that ends it, and the linearisation of a
// step-to-step (Poincare) map by central differences with its eigenvalues.
// docs/dynamics_runtime.md, "Gait phases".
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/simulate.h"

namespace sinew {

// The reference of the actuated joints at time t: positions, velocities (of the coordinates
// in TrackingController's `measured`, in actuator order) and the feedforward actuator
// efforts (the optimised torques), each of size nactuators().
struct JointReference {
  Eigen::VectorXd q, qd, u;
};
using ReferenceFunction = std::function<void(double t, JointReference& out)>;

// tau = B(q) (u_ff + Kp (q_ref - q_m) + Kd (qd_ref - qd_m)), B the actuation_matrix, q_m the
// coordinates `measured` (one per actuator, in the order of B's columns; for joint motors the
// coordinate each drives). kp, kd: per actuator (N m/rad, N m s/rad). Throws
// std::invalid_argument on sizes that disagree with nactuators() or a model without an
// actuation_matrix. The model must outlive the controller; p is copied.
Controller tracking_controller(const DynamicModel& model, const Eigen::VectorXd& p,
                               std::vector<int> measured, ReferenceFunction reference,
                               Eigen::VectorXd kp, Eigen::VectorXd kd);

struct StepOptions {
  std::vector<int> end_contacts;  // the step ends right after the impact of one of these
  double max_duration = 5;        // s: no such impact by then is a failure
  double output_step = 1e-2;      // s: spacing of the trajectory's samples
  SimulationOptions simulation;   // its stop_after_impact_of is set from end_contacts
};

struct StepResult {
  bool ok = false;                // the step ended with an impact of an end contact
  double duration = 0;            // s, from the start to that impact
  Eigen::VectorXd q, qd;          // just after the impact (n)
  ContactSet contacts;            // held just after the impact
  Trajectory trajectory;          // samples up to and including the post-impact state
  std::string message;            // "step of 0.61 s ended by the impact of 'heel_2'" or why not
};

// One step from (q0, qd0) with initial_contacts held, the controller's time starting at 0.
// The caller relabels the end state for the next step (legs swapping roles).
StepResult simulate_step(const DynamicModel& model, const Eigen::VectorXd& q0,
                         const Eigen::VectorXd& qd0, const Eigen::VectorXd& p,
                         const ContactSet& initial_contacts, const StepOptions& options,
                         const Controller& controller = {});

// A step-to-step map on a reduced state x (the caller's choice of independent coordinates and
// velocities at the step start): false when the step fails.
using StepMap = std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& next)>;

struct MapLinearisation {
  bool ok = false;
  Eigen::VectorXd image;          // map(x)
  Eigen::MatrixXd jacobian;       // d map / dx by central differences
  Eigen::VectorXcd eigenvalues;   // of jacobian, largest modulus first
  double spectral_radius = 0;     // < 1: the orbit through a fixed point x is stable
  std::string message;            // "spectral radius 0.42" or the perturbation that failed
};

// step: the difference step per coordinate (relative to max(1, |x_i|)).
MapLinearisation linearise_map(const StepMap& map, const Eigen::VectorXd& x,
                               double step = 1e-6);

}  // namespace sinew
