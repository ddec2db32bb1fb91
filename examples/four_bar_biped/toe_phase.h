// The pieces of the underactuated toe-rotation sub-phase (the paper's eqs 18-29) that the gait
// optimisation needs with their exact Jacobians in P (GaitConfig::toe_phase;
// docs/four_bar_biped.md, "The toe-rotation sub-phase"):
//  - the quartic in s of each of the 7 prescribed coordinates (6 actuated and the trunk
//    pitch), fixed by p(0), p'(0), p(1/2), p(1), p'(1) (eq 18, eq 34's mid positions);
//  - the Gauss-Legendre integration matrix, V(s_k) = -int_0^s_k I sigmadot ds at every node
//    from the integrand at the nodes (exact for polynomials of degree < nodes);
//  - I(s) = r^T M dq/ds about the pinned toe (r: the rigid rotation of the whole walker about
//    the pivot) and sigmadot = (G - P) x (m g), from the mass matrix, its q-derivative and the
//    com kernels;
//  - the square inverse dynamics of the phase with sddot as an unknown:
//    B u + J^T lambda - M q' sddot = M q'' sdot^2 + h(q, q' sdot)   (J: loops and the pin),
//    which gives eq 29's sddot (a check: tests/unit/test_biped_toe_phase.cpp) with the torques.
// A State here carries q, qd = dq/ds, qdd = d2q/ds2 (path derivatives, not rates).
#pragma once

#include <vector>

#include "examples/four_bar_biped/phases.h"

namespace sinew::biped {

// rows: p, dp/ds, d2p/ds2 at s; columns: the conditions p(0), p'(0), p(1/2), p(1), p'(1)
Eigen::Matrix<double, 3, 5> quartic_basis(double s);

// A(k, j) = int_0^at_k L_j(xi) dxi, L_j the Lagrange polynomials on `nodes`.
Mat integration_matrix(const Vec& nodes, const Vec& at);

struct PivotInertia {
  double I = 0;       // sigma / sdot, kg m^2
  Vec dI;             // d I / dP
  double moment = 0;  // sigmadot = (G - P) x (m g_vec), N m
  Vec dmoment;
};
// X: q and dq/ds with their Jacobians; the pivot fixed in the world.
PivotInertia pivot_inertia(const BipedKernels& b, const State& X, const Eigen::Vector2d& pivot);

struct ToeEfforts {
  Vec u;        // 6 torques
  Mat Ju;
  Vec lambda;   // loop rows, then the held rows (the pin), N
  Mat Jlambda;
  double sddot = 0;
  Vec dsddot;
};
// X: q, dq/ds, d2q/ds2 with their Jacobians; sdot with its gradient dsdot.
// Throws std::runtime_error where the square system is singular.
ToeEfforts toe_inverse_dynamics(const BipedKernels& b, const std::vector<ContactRow>& held,
                                const State& X, double sdot, const Vec& dsdot);

}  // namespace sinew::biped
