// The parametrisation of one step (the paper's section 4.3; the toe-rotation sub-phase: see
// ToeLayout below): cubic polynomials in time of the independent coordinates in each phase, given by
// their positions and velocities at both ends (continuity of position and velocity across
// the phases and, through the impact and the swap of the legs, across steps: eq 33).
//
// The step: double support (front foot 1 rotating on its heel, rear foot 2 on its toe), ended
// by the toe impact of foot 1 (foot 1 flat, foot 2 takes off); single support on the flat
// foot 1, ended by the heel impact of foot 2 at x = d (foot 2 held on its heel, foot 1 on its
// toe). The state after that impact, with the legs swapped and x shifted by -d, is the start
// of the next step; so the variables describe the end of each phase only.
//
// P (24 variables, the equivalent of eq 34 for these coordinates):
//   d, T_ds,
//   q, qd of the 5 double-support independents at T_ds-: hip_1, knee_1, ankle_1, hip_2, knee_2
//   q, qd of the 6 single-support independents at T-: hip_1, knee_1, ankle_1, hip_2, knee_2,
//   ankle_2
// (knee = the knee motor's coordinate: alpha_i for the four-bar, knee_i for the revolute).
// The step time is T = d / v (speed fixed), the single support lasts T - T_ds.
#pragma once

#include <Eigen/Dense>

namespace sinew::biped {

struct Layout {
  static constexpr int d = 0, T_ds = 1, q_ds = 2, qd_ds = 7, q_ss = 12, qd_ss = 18, size = 24;
  static constexpr int n_ds = 5, n_ss = 6;
};

// With the toe-rotation sub-phase (GaitConfig::toe_phase), 46 variables: Layout's 24, where
// q_ss and qd_ss now hold the positions and the s-derivatives dq/ds (not the rates) of the six
// actuated coordinates at s = 1 (the heel impact; its rates are dq/ds sdot(1), sdot(1) from
// eq 28), then
//   pitch_end, dpitch_end: the trunk pitch and its dq/ds at s = 1,
//   q_ff, qd_ff: q, qd of the six actuated coordinates at the end of the flat foot,
//   sdot0: sdot at s = 0,
//   mid: the seven prescribed coordinates at s = 1/2 (hip_1 ... ankle_2, trunk pitch).
// The toe phase's quartics p(s) take p(0) and p'(0) = qd / sdot0 from the flat foot's end
// (continuity of position and velocity), p(1/2), p(1), p'(1) from P. The flat foot lasts
// d / v - T_ds - T_toe, T_toe = int_0^1 ds / sdot.
struct ToeLayout {
  static constexpr int pitch_end = 24, dpitch_end = 25, q_ff = 26, qd_ff = 32, sdot0 = 38,
                       mid = 39, size = 46;
};

// Cubic Hermite segment on t in [0, h]: q(0) = q0, q'(0) = v0, q(h) = q1, q'(h) = v1, at
// tau = t / h. Values and partial derivatives with respect to (q0, v0, q1, v1, h).
struct Hermite {
  double q, qd, qdd;
  // rows: q, qd, qdd; columns: q0, v0, q1, v1, h
  Eigen::Matrix<double, 3, 5> d;
};
Hermite hermite(double tau, double q0, double v0, double q1, double v1, double h);

// Gauss-Legendre nodes and weights on [0, 1].
void gauss_legendre(int n, Eigen::VectorXd& nodes, Eigen::VectorXd& weights);

}  // namespace sinew::biped
