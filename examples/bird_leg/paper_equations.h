// The bird-leg paper's own closed forms, typed in exactly as printed, for comparison only:
// Sinew never uses them to compute its results. They let the reproduction show that the
// paper's numbers follow from its printed equations, so a difference between the paper and
// Sinew can be traced to a specific equation (docs/paper-errata.md).
#pragma once

#include <Eigen/Dense>

namespace sinew::bird_leg::paper {

// printed parameters, sec 2.1
constexpr double l_p = 0.0329, l_j = 0.0511, l_c = 0.04, r_d = 0.002, r_c = 0.0047,
                 r_g = 0.0074, L_CoM = 0.0505, l_CoM = 0.0168, L_at = 0.0027, l_at = 0.0215;

// eq 9 with eq 5-6; printed_eq6 = false uses atan(V/U) instead of atan(U/V) (the erratum).
double l4(double q4, bool printed_eq6 = true);
// l(q) - l0 of eq 7
double variable_length(const Eigen::Vector4d& q, bool printed_eq6 = true);

struct Equilibrium {
  Eigen::Vector4d q;
  double F = 0;  // F / mg
  bool converged = false;
};

// eq 18 (mg dy/dq + F dl/dq = 0, l(q) - l0 = length) with eq 2, 7, 9 as printed; a Newton
// solve with a central-difference Jacobian, from q0.
Equilibrium solve_eq18(double length, const Eigen::Vector4d& q0, double F0 = 0.5,
                       double finger_radius = r_d, bool printed_eq6 = true);

}  // namespace sinew::bird_leg::paper
