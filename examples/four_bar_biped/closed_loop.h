// An independent check of an optimised step: the gait of gait_problem.h simulated forward
// with the hybrid simulator (runtime/dynamics/simulate.h: CVODE, the KKT dynamics of the loops
// and the held contacts, contact events), the impacts applied by gait_impact (the plastic map
// with the loop constraints, every outcome checked), for several steps with the legs swapped
// after each heel impact (eq 33), under the optimised torques plus a PD tracking of the six
// actuated joints on the optimised polynomials (tracking_controller of runtime/gait/walking.h).
//
// A step: double support (heel 1 and toe 2 pinned) until toe 1 touches the ground; the toe
// impact (planned: heel 1 stays, toe 2 takes off); flat foot 1 (heel 1 and toe 1 pinned) until
// heel 2 touches; the heel impact (planned: toe 1 stays, heel 1 takes off); then the legs swap
// and x is shifted so that the new front heel is at x = 0. Each phase's reference clock starts
// at the impact that begins it (the reference follows the contacts, not a global clock).
//
// The Poincare map is the step-to-step map on the reduced state x = (q, qd) of the five
// double-support independents (hip_1, knee_1, ankle_1, hip_2, knee_2) at the step start: the
// rear foot is flat there (it was the flat stance foot at the heel impact), which fixes the
// step length, and the loops and the two pinned points fix the other coordinates and rates.
// docs/four_bar_biped.md, "Closed-loop simulation of the optimised step".
#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "examples/four_bar_biped/gait_problem.h"
#include "runtime/dynamics/simulate.h"

namespace sinew::biped {

struct ClosedLoopOptions {
  int steps = 10;
  // PD gains, tau = B (u_ff + kp (q_ref - q) + kd (qd_ref - qd)), per leg. Leg 1 (hip_1,
  // knee_1, ankle_1: the front leg of the double support, the stance leg of the flat foot)
  // carries the walker: its ankle sees about 30 kg m^2 in the flat foot, where (25600, 1280)
  // gives 29 rad/s at a damping ratio of 0.73. Leg 2 (the swing leg, 0.3-2 kg m^2) has
  // (6400, 640), 55-150 rad/s. Why the stance leg must be that fast: the heel strikes
  // nearly tangentially (5 mm/s, and the planned path dips only ~4 um below the ground
  // before rising again), so the strike time moves by 1/(5 mm/s) per metre of heel-height
  // error left at the planned end, and the clock-indexed reference turns that time into a
  // state error of the next step; the step-to-step map is about rank one, with its
  // eigenvalue proportional to what is left at the planned end of the slowest (stance leg)
  // tracking mode, exp(-zeta omega T_ff). With the stance leg at (6400, 640), 15 rad/s, the
  // four-bar's eigenvalue is -2.6 (docs/four_bar_biped.md, "Why the stance leg's gains").
  double kp_stance = 25600, kd_stance = 1280;  // N m / rad, N m s / rad
  double kp_swing = 6400, kd_swing = 640;
  double output_step = 0.005;  // s: samples where the reactions and the CoP are checked
  SimulationOptions simulation;  // BDF with projection, rtol = atol = 1e-10
  // the state at every step start within these of the optimised one (inf-norm over the
  // reduced state's positions, rad, and rates, rad/s): the gait "stays cyclic"
  double tolerance_q = 1e-3, tolerance_qd = 1e-2;
  // an impact's planned outcome is applied when it is physical or misses by at most these:
  // normal impulses >= -impulse_tolerance, |i_t| - mu i_n <= impulse_tolerance (N s; 0.7 % of
  // the toe impact's normal impulse), take-off velocities >= -takeoff_tolerance (m/s)
  double impulse_tolerance = 0.05, takeoff_tolerance = 1e-3;
  // > 0: the flat-foot phase also ends at its planned duration, and heel 2 counts as
  // touching down there when it is at most this far above the ground (m; the projection then
  // puts it on the ground). For a plan whose swing heel lands tangentially (a touchdown
  // velocity near 0 makes the physical touchdown time ill-posed). 0: the physical touchdown only.
  double touchdown_gap = 0;
  bool poincare = true;           // linearise the step-to-step map
  // central differences, relative to max(1, |x_i|); where a perturbed step fails (a contact
  // event on a sign boundary of the plan) the map is linearised again with steps 10 and 100
  // times smaller (ClosedLoopResult::fd_step_used). 1e-5: the simulated map's floor is
  // 1e-7-1e-6 (the strike time's sensitivity to the integration error), so smaller steps
  // give derivatives of the noise; the differences are converged between 1e-5 and 1e-4.
  double fd_step = 1e-5;
  bool newton_step = true;        // one Newton step towards the fixed point before that
  bool trajectories = true;       // keep the samples for the figures
};

// One simulated step against the plan (errors: simulated minus planned).
struct ClosedLoopStep {
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  bool ok = false;             // both impacts happened, with the planned outcomes
  std::string message;         // what happened, or where and why it went wrong
  double start_error_q = 0;    // inf-norm of the reduced positions at the step start, rad
  double start_error_qd = 0;   // ... and rates, rad/s
  // NaN where the step failed before
  double toe_impact_time_error = kUnset;   // s (planned T_ds)
  double heel_impact_time_error = kUnset;  // s (planned T = d / v)
  double toe_position_error = kUnset;      // x of toe 1 at its impact, m
  double step_length_error = kUnset;       // x of heel 2 at its impact minus heel 1's anchor, vs d
  double zmp_violation = 0;           // m: CoP of the flat foot outside [heel, toe]
  double friction_violation = 0;      // max(|f_x| - mu f_y, 0) / (m g), per foot
  double normal_violation = 0;        // max(-f_y, 0) / (m g), per held point
  double impulse_margin_toe = kUnset, impulse_margin_heel = kUnset;  // gait_impact's margin, N s
  // the planned outcome is physical (impulse and take-off signs, impulses in the cone)
  bool toe_outcome_planned = false, heel_outcome_planned = false;
  int toe_consistent_outcomes = 0, heel_consistent_outcomes = 0;  // > 1: ambiguous impact
  // applied only thanks to ClosedLoopOptions' impact tolerances
  bool toe_outcome_marginal = false, heel_outcome_marginal = false;
  std::string toe_outcome, heel_outcome;  // gait_impact's message
  double max_feedback_torque = 0;     // max |kp e + kd e'| over the step, N m
  int unplanned_events = 0;           // lift-offs or touchdowns the plan does not have
  double heel_touchdown_gap = kUnset;  // m, when imposed
};

struct ClosedLoopResult {
  std::string knee;
  std::vector<ClosedLoopStep> steps;
  int steps_completed = 0;
  bool cyclic = false;         // every step ok and within the tolerances
  std::string message;
  double reference_check = 0;  // max |u_ref - u_plan| at the plan's samples, N m
  // the plan's free foot points between its nodes: the lowest height inside each phase
  // (tau in [0.02, 0.98], 500 intervals), m; < 0 the plan goes through the ground there
  struct Clearance {
    std::string point, phase;
    double height = 0, t = 0;  // t: from the phase's start, s
  };
  std::vector<Clearance> plan_clearance;
  // the Poincare map at the closed-loop fixed point
  bool poincare_ok = false;
  std::string poincare_message;
  std::vector<std::string> reduced_coordinates;  // names of x
  Eigen::VectorXd fixed_point;                   // x*
  double fixed_point_residual = 0;               // |F(x*) - x*|_inf
  double fd_step_used = 0;                       // the difference step that succeeded
  Eigen::VectorXcd eigenvalues;                  // largest modulus first
  double spectral_radius = 0;
  // for the figures: time over all steps, leg-1 (front-leg) hip, knee, ankle, simulated
  // and reference
  std::vector<double> t;
  std::vector<Eigen::Vector3d> q_sim, q_ref;
  ClosedLoopOptions options;
};

// The closed loop of the step P of prob (its config's speed and friction). knee: a label.
// Throws std::runtime_error when the plan itself cannot be evaluated at P.
ClosedLoopResult simulate_closed_loop(const BipedKernels& b, const GaitProblem& prob,
                                      const Eigen::VectorXd& P, const ClosedLoopOptions& options,
                                      const std::string& knee = "");

// The closed loop's step-to-step map on the reduced state x (the header's comment), from a
// step start to the next one (false: the step failed or did not go as planned), and x_ref,
// the optimised step's start. The map keeps its own plan and simulator; b must outlive it.
struct StepToStepMap {
  std::function<bool(const Eigen::VectorXd& x, Eigen::VectorXd& next)> map;
  Eigen::VectorXd x_ref;
  std::vector<std::string> coordinates;
};
StepToStepMap step_to_step_map(const BipedKernels& b, const GaitProblem& prob,
                               const Eigen::VectorXd& P, const ClosedLoopOptions& options);

// The JSON object `closed_loop` of `sinew reproduce four-bar-biped`.
nlohmann::json closed_loop_json(const ClosedLoopResult& r);
// Figures: the front leg's joint angles over the steps against the reference (one per knee)
// and the eigenvalues of both Poincare maps with the unit circle.
nlohmann::json closed_loop_figures(const std::vector<ClosedLoopResult>& results);

}  // namespace sinew::biped
