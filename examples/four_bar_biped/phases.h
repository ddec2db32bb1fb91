// The fully actuated phases of the step and the impacts between them, with the Jacobians of
// every quantity with respect to the optimisation variables P carried along (forward-mode
// chain rule through the kernels of BipedKernels).
//
//  - A phase holds some contact rows as position constraints (a pinned heel or toe: x and y;
//    a flat foot: heel x, y and toe y) and prescribes some independent coordinates; the
//    others (floating base, knee-loop coordinates, ...) follow from the loops and the held
//    rows by Newton's method, their rates and their Jacobians from the implicit function
//    theorem.
//  - Inverse dynamics: B u + J^T lambda = M qdd + h with J the loop and held rows. When the
//    unknowns are redundant (double support: 6 torques + 8 constraint forces, 13 equations)
//    the efforts of least u^T u + 1e-4 lambda^T lambda are taken (the criterion's own measure,
//    and a small weight that keeps the internal force between the feet bounded), from the KKT
//    system [[W, A^T], [A, 0]] with W = diag(1 on u, 1e-4 on lambda).
//  - Impacts: plastic and without slip (the paper's eqs 12-16): M (qd+ - qd-) = J^T i,
//    J qd+ = 0 with J the loops and the rows held after the impact.
#pragma once

#include <vector>

#include "examples/four_bar_biped/biped_kernels.h"

namespace sinew::biped {

// A state and its Jacobians with respect to P (n x nP each).
struct State {
  Vec q, qd, qdd;
  Mat Jq, Jqd, Jqdd;
};

struct PhaseConstraints {
  std::vector<ContactRow> held;   // contact rows held (positions, and forces in the dynamics)
  std::vector<int> independent;   // prescribed coordinates
  std::vector<int> dependent;     // the rest, solved for
};

// s.q / s.qd / s.qdd and their Jacobians are given in the rows `independent`; target: the
// held rows' positions (k_c) and their Jacobian (k_c x nP). guess: the dependent
// coordinates' start. Fills the dependent rows; with rates false only q and Jq.
// Throws std::runtime_error when Newton does not converge.
void complete_state(const BipedKernels& b, const PhaseConstraints& pc, const Vec& target,
                    const Mat& Jtarget, const Vec& guess, State& s, bool rates);

struct Efforts {
  Vec u;        // 6 torques
  Mat Ju;       // 6 x nP
  Vec lambda;   // loop rows, then held contact rows: forces from the ground, N
  Mat Jlambda;
};
Efforts inverse_dynamics(const BipedKernels& b, const std::vector<ContactRow>& held,
                         const State& s);

struct Impact {
  Vec qd_plus;
  Mat Jqd_plus;
  Vec impulse;   // loop rows, then held contact rows, N s
  Mat Jimpulse;
};
// qd- and q with their Jacobians in s.
Impact impact(const BipedKernels& b, const std::vector<ContactRow>& held, const State& s);

}  // namespace sinew::biped
