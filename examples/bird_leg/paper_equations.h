// The bird-leg paper's own closed forms, for comparison only: Sinew never uses them to
// compute its results. They let the reproduction show that the paper's numbers follow from
// its printed equations, so a difference between the paper and Sinew can be traced to a
// specific equation (docs/paper-errata.md).
//
// What is typed in as printed: the parameters of sec 2.1, eq 2 (y_CoM), eq 5 (l_a), eq 6 / 15
// (a_4), eq 7 and 9 (l - l0), eq 14, 16 and 17 (dl_4/dq_4). What is not: the gradients of
// eq 18 are central differences of eq 2 and eq 7 (eq 13's matrix is garbled in our copy), unless
// Derivative::printed_eq14_17 asks for eq 14-17 in the last row; and eq 18's cable length is
// the paper's printed l - l0 = 0.0523 (or the Fig. 6 labels), passed in by the caller.
#pragma once

#include <Eigen/Dense>

namespace sinew::bird_leg::paper {

// printed parameters, sec 2.1
constexpr double l_p = 0.0329, l_j = 0.0511, l_c = 0.04, r_d = 0.002, r_c = 0.0047,
                 r_g = 0.0074, L_CoM = 0.0505, l_CoM = 0.0168, L_at = 0.0027, l_at = 0.0215;

// eq 9 with eq 5-6, m; printed_eq6 = false uses atan(V/U) instead of atan(U/V) (the erratum).
double l4(double q4, bool printed_eq6 = true);
// dl_4/dq_4 of eq 14 with eq 16-17 as printed, m/rad. Eq 17's first term (V'U - U'V)/(U^2+V^2)
// is the derivative of atan(V/U): it equals d l4(q4, false)/dq4, not d l4(q4, true)/dq4.
double dl4_eq14(double q4);
// l(q) - l0 of eq 7
double variable_length(const Eigen::Vector4d& q, bool printed_eq6 = true);

struct Equilibrium {
  Eigen::Vector4d q;
  double F = 0;  // F / mg
  bool converged = false;
};

// eq 18 (mg dy/dq + F dl/dq = 0, l(q) - l0 = length) with eq 2, 7, 9 as printed; a Newton
// solve with a central-difference Jacobian, from q0.
// How the q4 entry of dl/dq is formed in eq 18.
enum class Derivative {
  differences,      // central differences of eq 9 (with eq 6 printed or corrected)
  printed_eq14_17,  // eq 14 with eq 16-17 as printed (the length still from eq 9)
};
Equilibrium solve_eq18(double length, const Eigen::Vector4d& q0, double F0 = 0.5,
                       double finger_radius = r_d, bool printed_eq6 = true,
                       Derivative derivative = Derivative::differences);

}  // namespace sinew::bird_leg::paper
