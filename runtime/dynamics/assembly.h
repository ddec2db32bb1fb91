// Assembly of closed loops: solve Phi(q) = 0 for the dependent coordinates with the
// independent ones held, e.g. the coupler and rocker angles of a four-bar given the crank.
// Square systems go to solve_nonlinear (Powell hybrid, then damped Newton); over- or
// under-determined ones to Gauss-Newton with minimum-norm least-squares steps, which also
// finds the closest miss when the closure is unreachable.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/dynamics/dynamic_model.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

struct AssemblyOptions {
  NonlinearOptions solver;  // tol: on ||Phi||_2 (m), default 1e-10
  double rank_tol = 1e-8;   // relative pivot threshold for the rank of dPhi/dq_dependent
};

struct AssemblyResult {
  Eigen::VectorXd q;           // n: the independent coordinates as given, the others solved
  bool converged = false;      // ||Phi|| <= tol
  double residual = 0;         // ||Phi(q)||_2 (loops and ground heights), m
  int iterations = 0;
  int equations = 0, unknowns = 0;
  int rank = 0;                // of dPhi/dq_dependent at q
  bool singular = false;       // rank < min(equations, unknowns): a dead point of the loop
  // "assembled in 5 iterations, |Phi| = 3e-16 (damped Newton)";
  // "closure unreachable: the closest configuration leaves |Phi| = 0.25 (worst row 'Phi 1'
  //  = -0.25) ..."; "assembled, but the closure is singular: ..."
  std::string message;
};

// independent: coordinate indices held at their value in q0; the rest are solved from q0.
// on_ground: contacts whose normal coordinate (height) is also set to 0.
AssemblyResult assemble(const DynamicModel& model, const Eigen::VectorXd& q0,
                        const Eigen::VectorXd& p, const std::vector<int>& independent,
                        const ContactSet& on_ground = {}, const AssemblyOptions& options = {});

// A contact point held at a given world position (all contact_dim coordinates), e.g. the
// toe a foot rotates about.
struct PinnedContact {
  int contact = -1;
  Eigen::VectorXd at;  // contact_dim, m
};

// As above, with the points of `pinned` also held at their positions (dim rows each, after
// the loop rows and the heights of on_ground).
AssemblyResult assemble(const DynamicModel& model, const Eigen::VectorXd& q0,
                        const Eigen::VectorXd& p, const std::vector<int>& independent,
                        const ContactSet& on_ground, const std::vector<PinnedContact>& pinned,
                        const AssemblyOptions& options = {});

}  // namespace sinew
