// The choices the paper leaves open, in one place (stated in docs/four_bar_biped.md):
// friction coefficient, joint stops, the torque-velocity template of the motors, the
// quadrature of the criterion. The biped specs carry no joint ranges, so the stops are here.
#pragma once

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
};

}  // namespace sinew::biped
