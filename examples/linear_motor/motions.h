// The desired motions D(t) of the linear-motor leg design (Chevallereau, Wenger, Aoustin et
// al. 2021, section 3.1): one walking step at 2 km/h in single support with the stance foot
// flat, which gives one stance phase and (legs swapped) one swing phase of a leg, and one
// squat with both feet flat and the load shared equally. The paper's data are not
// published; these motions are built from the smooth parametrisation of
// docs/linear_motor_motions.md, with the paper's stated ranges and peak torques as targets,
// and the torques come from Sinew's inverse dynamics of specs/human_leg.yaml (walking) and
// specs/human_half_body.yaml (squat: one leg carrying half of the trunk).
//
// Everything is in the paper's one-leg convention (its Fig. 2): q = [q_a, q_k, q_h] relative
// angles counter-clockwise (q_a the calf from the perpendicular of the sole, q_k the thigh
// from the calf, q_h the trunk from the thigh; knee flexion is q_k > 0, hip flexion q_h < 0),
// tau = [Gamma_a, Gamma_k, Gamma_h] the torques the joints' actuators apply, N m, paired with
// q by virtual work.
#pragma once

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "examples/common/loaded_model.h"

namespace sinew::linear_motor {

// The paper's peak torques |Gamma| over D, N m: its lower bounds of C1 (section 4.4: 922.9,
// 639.9 and 467.3 N) times the largest lever arm 0.1 m; 92 N m at the ankle in walking,
// 64 N m at the knee in the squat (section 6.2 and Fig. 3).
constexpr std::array<double, 3> kPaperPeakTorque = {92.29, 63.99, 46.73};

struct MotionSample {
  double t = 0;                     // s, from the start of its motion
  Eigen::Vector3d q, qd, qdd, tau;  // rad, rad/s, rad/s^2, N m
};

struct Motion {
  std::string name;                   // "walk_stance", "walk_swing" or "squat"
  std::vector<MotionSample> samples;  // t = 0, dt, 2 dt, ..., duration (both ends)
  double dt = 0;                      // s
};

// The walking step (docs/linear_motor_motions.md, "Walking"). World frame of the stance foot:
// x forward, y up, stance ankle at (0, h_foot). With t in [0, T], u = t - T/2, tau = t/T,
// Omega = 2 pi / T, B = u^2 - T^2/4:
//   hip - stance ankle:  x_h = x0 + v u + c1 u B / T^2 + c2 u^3 B / T^4 + c3 B^2 / T^3,
//                        y_h = z_m - A (1 + cos Omega t) / 2,          v = L / T
//   trunk (absolute):    theta = beta + g1 sin Omega t + g2 (cos Omega t - 1)
//   swing ankle - stance ankle: s_x = -L + 2 L (10 tau^3 - 15 tau^4 + 6 tau^5),
//                        s_y = c_max (4 tau (1 - tau))^2,   swing foot parallel to the ground
// and the leg angles from the two-link inverse kinematics with the knee flexed.
struct WalkingParams {
  double step_length = 0.40;  // L, m
  double step_time = 0.72;    // T, s: L / T = 2.0 km/h, cadence 83 steps/min
  double hip_height = 0.845;  // z_m: hip above the stance ankle at mid-step, m
  double hip_drop = 0.04;     // A: the hip is z_m - A at the leg exchange, m
  double foot_lift = 0.09;    // c_max: swing foot height at mid-swing, m
  double trunk_lean = -0.10;  // beta, rad (< 0: leaning forward)
  double trunk_sin = 0.0085;  // g1, rad
  double trunk_cos = 0.0227;  // g2, rad
  double hip_x0 = -0.0148;    // x0, m
  std::array<double, 3> hip_x = {0.5253, -0.157, -0.3628};  // c1, c2, c3, m
};

// The squat (docs/linear_motor_motions.md, "Squat"): q(t) = q_stand + (q_deep - q_stand)
// s(t / D), s(tau) = 64 tau^3 (1 - tau)^3: standing at rest -> deepest at D/2 -> standing at
// rest, with zero velocity and acceleration at both ends.
struct SquatParams {
  double duration = 2.0;                                                // D, s
  Eigen::Vector3d q_stand = Eigen::Vector3d::Zero();                    // rad
  Eigen::Vector3d q_deep = Eigen::Vector3d(-36, 92, -84) * M_PI / 180;  // rad
};

// The state of the six coordinates of specs/human_leg.yaml [q_a, q_k, q_h, hip_2, knee_2,
// ankle_2] at time t in [0, T] of the walking step (leg 1 in stance, leg 2 swinging).
struct BodyState {
  Eigen::VectorXd q, qd, qdd;
};
BodyState walking_state(const WalkingParams& w, double t);

struct LegState {
  Eigen::Vector3d q, qd, qdd;
};
LegState squat_state(const SquatParams& s, double t);

// The swing leg of a human_leg coordinate vector (q, qd or qdd) in the one-leg convention:
// [q_a, q_k, q_h] of leg 2 = -[ankle_2, knee_2, hip_2]; for torques the same map holds
// (Gamma = -tau of hip_2, knee_2, ankle_2, by virtual work).
Eigen::Vector3d swing_leg(const Eigen::VectorXd& v6);

// x of the zero-moment point (centre of pressure) under the flat stance foot of `model`
// (human_leg or human_half_body: the foot is the ground, at rest, its mass m_foot at
// (c_foot, h_foot / 2) above the sole): from the ankle torque Gamma_a and the force the foot
// transmits at the ankle, F = m (com acceleration - gravity), of everything above it:
//   x = (Gamma_a - h_foot F_x + m_foot g c_foot) / (F_y + m_foot g).
double flat_foot_zmp(const LoadedModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     const Eigen::VectorXd& qdd, double ankle_torque);

// The three motions "walk_stance", "walk_swing" (the same step, t aligned sample by sample)
// and "squat", sampled every dt, torques from tau = M(q) qdd + h(q, qd).
std::vector<Motion> desired_motions(const WalkingParams& w, const SquatParams& s,
                                    double dt = 0.002);
std::vector<Motion> desired_motions();  // the defaults above

// The paper's Fig. 3 in the format of docs/figures.md ("curves"): ankle, knee and hip torque
// against the joint angle (deg), one series per motion, with the paper's peak torques as
// horizontal lines.
nlohmann::json torque_figure(const std::vector<Motion>& motions);

}  // namespace sinew::linear_motor
