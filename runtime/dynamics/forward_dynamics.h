// Constrained forward dynamics: qdd and the constraint forces from
//   [[M, J^T], [J, 0]] [qdd; -lambda] = [tau - h; -Jdot qd],
// J the loop rows stacked with the rows of the active contacts (see solve_kkt for the
// factorisation and how redundant rows are handled).
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/dynamics/dynamic_model.h"

namespace sinew {

struct DynamicsOptions {
  double rank_tol = 1e-10;  // relative pivot threshold for the rank of the stacked J
  double sign_tol = 1e-9;   // impulses / velocities within this of 0 count as 0 in checks
};

struct ForwardDynamics {
  Eigen::VectorXd qdd;                       // n, rad/s^2 or m/s^2
  Eigen::VectorXd loop_forces;               // m: lambda of the loop rows (N or N m)
  std::vector<ContactForce> contact_forces;  // per active contact, in ContactSet order, N
  int constraint_rows = 0;                   // loop rows + dim per active contact
  int rank = 0;                              // of the stacked J
  int redundant() const { return constraint_rows - rank; }
  double constraint_residual = 0;            // ||J qdd + Jdot qd||_2
};

// tau: n generalized forces (actuators: actuation_matrix * u). Throws std::runtime_error
// when M is not positive definite on the constraint null space.
ForwardDynamics forward_dynamics(const DynamicModel& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                 const Eigen::VectorXd& p, const ContactSet& contacts = {},
                                 const DynamicsOptions& options = {});

}  // namespace sinew
