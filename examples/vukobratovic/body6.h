// The complete dynamic system of Vukobratovic & Frank, Appendix II
// (specs/vukobratovic_6dof_biped.yaml): a rigid body in six degrees of freedom on two massless
// telescopic legs, the control laws 1-6, alternating support as simulation events
// (runtime/dynamics/simulate.h hooks), disturbances, and the measures of the paper's three
// notions of stability (body, body path, stationary gait).
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

#include "examples/common/loaded_model.h"
#include "runtime/dynamics/dynamic_model.h"

namespace sinew::vukobratovic {

// specs/vukobratovic_6dof_biped.yaml in the source tree
std::string body6_spec_path();

// Geometry, limits and gains, read from the spec's parameters (named as there).
struct Body6Params {
  double m = 0, g = 0, h_hip = 0, w_hip = 0, l0 = 0, z_d = 0, l_min = 0, l_max = 0, v_d = 0;
  double c_alpha = 0, c_alpha_dot = 0, c_beta = 0, c_beta_dot = 0, c_gamma = 0,
         c_gamma_dot = 0, c_l = 0, c_l_dot = 0;
  double d_x = 0, d_y = 0, k_x = 0, k_y = 0, d_switch = 0;
  // limits of the disturbance capability (ours): friction of rubber on concrete (the
  // paper's Appendix I), the body's tilt, and the altitude below which it has fallen
  double mu = 0.9, tilt_max = 0.5, z_min = 0.5;
};

// The leg in support: which one, and where its foot stands.
struct Support {
  int leg = 0;                                 // 0: leg 1 (left, hip_1), 1: leg 2 (right)
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();  // world, m (z: the ground under it)
};

// What the support leg applies, from the control laws at one state.
struct LegWrench {
  double T_alpha = 0, T_beta = 0, T_gamma = 0, F_l = 0;  // the paper's t: N m, N m, N m, N
  double alpha = 0, alpha_c = 0, beta = 0, beta_0 = 0;   // leg angles in the body, rad
  double length = 0;                                     // hip to foot, m
  Eigen::Vector3d hip = Eigen::Vector3d::Zero();         // world, m
  Eigen::Vector3d force = Eigen::Vector3d::Zero();       // ground on foot = leg on hip, N
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();      // leg on body at the hip, N m
  Eigen::VectorXd Q;                                     // generalized force, 6
};

// One disturbance: at step `step` (0-based support phase), either a longitudinal impulse
// changing the forward speed by dv (m/s, at mid-step) or the ground under that step's foot
// at `height` (m: > 0 a step up, < 0 a hole; the ground is level again for the next step).
struct Disturbance {
  enum class Kind { None, Impulse, Ground };
  Kind kind = Kind::None;
  int step = 8;
  double dv = 0, height = 0;
};

// One support phase: touchdown to the switch.
struct StepRecord {
  int leg = 0;
  double t_start = 0, t_end = 0;  // s
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_start = Eigen::Vector3d::Zero(), p_end = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_end = Eigen::Vector3d::Zero();  // velocity at the switch, m/s
};

struct Walk {
  bool completed = false;  // every requested step walked within the limits
  std::string message;     // the simulator's message, or the limit that was hit
  std::string limit;       // empty, or which limit ended it ("friction", "leg_length", ...)
  std::vector<double> t;                 // samples, s
  std::vector<Eigen::VectorXd> q, qd;    // 6 each: x, y, z, yaw, pitch, roll
  std::vector<StepRecord> steps;         // completed support phases
  double max_friction = 0, min_normal = 1e300, min_leg = 1e300, max_leg = 0, max_tilt = 0;
  long cvode_steps = 0;
};

class Body6 {
 public:
  explicit Body6(const std::string& spec_path);

  // The leg wrench of the control laws 1-4 for the support `s` at (q, qd); t is unused by
  // the laws but kept for the Controller signature.
  LegWrench control(const Support& s, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const;
  // The generalized force of a force f (world, N) at the body point r_body (m, body frame)
  // and a torque tau (world, N m) on the body, for the free joint's coordinates.
  static Eigen::VectorXd generalized_force(const Eigen::VectorXd& q, const Eigen::Vector3d& r_body,
                                           const Eigen::Vector3d& f, const Eigen::Vector3d& tau);
  static Eigen::Matrix3d rotation(const Eigen::VectorXd& q);  // Rz(yaw) Ry(pitch) Rx(roll)

  // Walks `steps` support phases from the stationary gait's start (leg 1 in support,
  // forward speed v_d); samples every dt. Stops early at the first limit exceeded.
  Walk walk(int steps, const Disturbance& d = {}, double dt = 0.01) const;

  const Body6Params& params() const { return P_; }
  void set_params(const Body6Params& p) { P_ = p; }  // other gains than the spec's
  const DynamicModel& dynamics() const { return *dyn_; }
  const LoadedModel& model() const { return model_; }
  Eigen::Vector3d hip_body(int leg) const;  // hip joint in the body frame, m

 private:
  LoadedModel model_;
  std::unique_ptr<DynamicModel> dyn_;
  Body6Params P_;
  Eigen::VectorXd p_;  // kernel parameters (defaults)
};

// The paper's gait factors of one step and one cycle (two steps, from a touchdown of leg 1).
struct GaitFactors {
  double step_time = 0, step_length = 0;  // s, m (foot to previous foot, along x)
  double vx = 0, vy = 0;                  // mean velocity over the step, m/s
  // the cycle ending with this step (NaN for a leg-1 step): cycle time, stride (foot of
  // the same leg to its previous one), duty factor (leg 1's support time over the cycle)
  // and phasing (leg 2's touchdown after leg 1's, over the cycle time). With instantaneous
  // transfer of the support both legs' duty factors add to 1 and phasing = duty factor.
  double cycle_time = NAN, stride = NAN, duty_factor = NAN, phasing = NAN;
  double cycle_vx = NAN, cycle_vy = NAN;
  // body stability: extreme values of the earth angles and the altitude over the step
  double max_abs_pitch = 0, max_abs_roll = 0, max_abs_yaw = 0, z_lo = 0, z_hi = 0;
};
std::vector<GaitFactors> gait_factors(const Walk& w);

// The three notions against an undisturbed walk, after a disturbance at step d_step.
struct Recovery {
  // steps after the disturbed one until the measure is back within tolerance and stays
  // (-1: not back by the end of the walk)
  int body = -1;       // earth angles and altitude inside the undisturbed region R
  int path = -1;       // mean velocity vector of each step within tol of the undisturbed
  int gait = -1;       // step time, step length (and per cycle: stride, duty, cycle time)
  double region_margin = 0;  // R is the undisturbed envelope widened by this (rad, m)
};
Recovery recovery(const Walk& disturbed, const Walk& reference, int d_step);

}  // namespace sinew::vukobratovic

#include <nlohmann/json.hpp>

namespace sinew::vukobratovic {

// `sinew reproduce vukobratovic`, Appendix II (examples/vukobratovic/appendix2.cpp): the
// undisturbed walk, the three disturbances with their per-step gait factors, steps to
// recover and disturbance capability (bisection), as JSON; appends its figures and rows of
// the table against the paper. quick: fewer bisection steps (a test of the JSON contract).
nlohmann::json reproduce_appendix2(bool quick, nlohmann::json& figures, nlohmann::json& table);

}  // namespace sinew::vukobratovic
