// The choices the paper leaves open, in one place (stated in docs/four_bar_biped.md):
// friction coefficient, joint stops, the torque-velocity template of the motors, the
// quadrature of the criterion. The biped specs carry no joint ranges, so the stops are here.
#pragma once

#include <limits>

namespace sinew::biped {

struct GaitConfig {
  double speed = 2.2 / 3.6;  // m/s (the paper's 2.2 km/h)
  // Coulomb friction between sole and ground (eqs 35-36). The paper gives none; 0.7 is a
  // rubber sole on a dry floor.
  double friction = 0.7;
  // Torque-velocity template of a Hydroid-class joint (DC motor + harmonic drive):
  // |Gamma| <= Gamma_max (1 - |omega| / omega_max), a straight line from the stall torque to
  // the no-load speed. Plausible values for the 40-60 kg humanoid class.
  double torque_max = 150;  // N m, at rest
  double speed_max = 10;    // rad/s, no load
  // Joint stops, rad (relative angles of the specs; knee: tibia on femur, negative = flexion).
  double hip_min = -1.0, hip_max = 1.0;
  double knee_min = -1.6, knee_max = 0.0;
  double ankle_min = -0.8, ankle_max = 0.8;
  double trunk_min = -0.5, trunk_max = 0.5;   // trunk pitch, absolute
  // Gauss-Legendre nodes of the criterion per phase; the constraints are checked there and
  // at both ends of each phase.
  int nodes = 6;
  // Phase durations, s: lower bounds, so that the cubic segments stay well conditioned.
  double min_double_support = 0.04, min_single_support = 0.15;

  // The free foot points between the nodes. With rows at the Gauss nodes alone the optimum's
  // swing heel touched the ground at two nodes and dipped 1.3-1.9 mm into it between them,
  // and the simulated heel struck 0.2 s early. So the no-penetration rows are also evaluated
  // at extra instants, enough that no two checked instants of a phase are more than
  // clearance_spacing apart in tau = t / (phase duration) (16 per phase with 6 nodes; in the
  // single support of the stored steps every 29 ms or closer). Each costs one closure of the
  // loops, positions only. Without a margin the heel then grazes the checked instants and
  // dips 11 um between them (four-bar), still enough for an early strike.
  double clearance_spacing = 0.05;
  // So in the single support the swing foot's heel and toe also stay this high above the
  // ground (m): 50 times that dip, and far above the closed loop's tracking error (microns).
  // The margin rises linearly from 0 over clearance_ramp (in tau) from the end where the
  // point is on the ground by design (toe 2 at its take-off, heel 2 at its impact). In the
  // double support (0.04 s; the free points are the rolling feet's free ends, near the ground
  // throughout) the rows keep margin 0.
  double clearance = 5e-4;
  double clearance_ramp = 0.1;
  // The swing heel comes down at least this fast just before its impact (m/s): a transversal
  // touchdown, so that the simulated touchdown happens where the plan puts it (a height error
  // of 10 um moves it by 2 ms). Without the row the optimum arrives at 1e-4 m/s, an almost
  // impulse-free strike that the closed loop misses. The row is costly (C_W +50 % at 0.005
  // m/s, more above: docs/four_bar_biped.md): at the heel impact the stance foot, flat until
  // then, rolls onto its toe, and the toe's impulse must lie in the friction cone; through the
  // light foot and the torque-free ankle it would act along the line from the toe to the
  // ankle, 65 degrees from the vertical, outside the cone (mu = 0.7), so the optimum must
  // strike with no impulse at the stance toe at all.
  double touchdown_speed = 0.005;

  // The single support's underactuated toe-rotation sub-phase (eqs 18-29; parametrisation.h,
  // ToeLayout). Off: foot 1 is flat until the heel impact (the stored steps and results).
  bool toe_phase = false;
  // |sigma| = |I sdot| >= this along the toe phase (kg m^2/s): the walker reaches s = 1 with
  // a margin (eq 28's radicand stays positive).
  double toe_min_momentum = 1.0;
  // |I(s)| >= this (kg m^2): I keeps the sign it has at s = 0.
  double toe_min_inertia = 0.5;
  // The stance foot's angle at the heel impact <= this (rad; negative: heel up), a row only
  // where finite. Unbounded, the optimum shrinks the toe phase towards nothing
  // (docs/four_bar_biped.md); bounded, it gives the cost of the paper's rotated foot (Fig. 7:
  // -18 to -24 degrees).
  double toe_foot_angle_max = std::numeric_limits<double>::infinity();
};

}  // namespace sinew::biped
