// Inverse dynamics of a constrained, possibly under-actuated mechanism, and the centre of
// pressure of a foot. Unknowns: actuator efforts u (columns of B) and the constraint forces
// lambda (loop rows, active contacts), from
//   B u + J^T lambda = M qdd + h,
// solved in least squares with the minimum norm of [u; lambda] (SI units mixed: N m and N)
// when the unknowns are redundant (flat foot, double support, redundant loops).
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/forward_dynamics.h"

namespace sinew {

struct InverseDynamics {
  Eigen::VectorXd u;                         // na actuator efforts (N m or N)
  Eigen::VectorXd tau;                       // n generalized actuator forces B u
  Eigen::VectorXd loop_forces;               // m
  std::vector<ContactForce> contact_forces;  // per active contact, N
  int unknowns = 0;                          // na + constraint rows
  int rank = 0;                              // of [B, J^T]
  double residual = 0;  // ||B u + J^T lambda - (M qdd + h)||_2: > 0 when not producible
  double constraint_residual = 0;  // ||J qdd + Jdot qd||_2: qdd violating the constraints
  bool exact = false;   // both residuals <= 1e-8 (1 + ||M qdd + h||)
  // "exact: residual 2.1e-15, 8 unknowns of rank 7 (minimum-norm forces)" or
  // "not producible by the actuators: residual 3.2 (12 unknowns of rank 6) ..."
  std::string message;
};

// B: n x na, e.g. model.actuation_matrix(q, p) or selection_matrix(nq, actuated).
InverseDynamics inverse_dynamics(const DynamicModel& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                 const Eigen::VectorXd& p, const Eigen::MatrixXd& B,
                                 const ContactSet& contacts = {},
                                 const DynamicsOptions& options = {});
// Actuated coordinates by index: B = selection_matrix(nq, actuated).
InverseDynamics inverse_dynamics(const DynamicModel& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                 const Eigen::VectorXd& p, const std::vector<int>& actuated,
                                 const ContactSet& contacts = {},
                                 const DynamicsOptions& options = {});

// n x na with a 1 at (actuated[j], j); throws std::invalid_argument for a bad index.
Eigen::MatrixXd selection_matrix(int nq, const std::vector<int>& actuated);

// The ground reaction of a set of contacts and its centre of pressure (the ZMP for a flat
// foot): cop = sum_i p_i N_i / sum_i N_i over the ground coordinates p_i (x in the plane).
struct GroundWrench {
  Eigen::VectorXd force;  // dim: sum of the forces, N
  double normal = 0;      // sum of N_i, N
  Eigen::VectorXd cop;    // dim - 1, m; NaN when sum N_i <= 0
  // every N_i >= 0: the CoP then lies in the convex hull of the contact points (the ZMP
  // criterion); false means a contact pulls on the ground
  bool inside = false;
  std::string message;    // "" or "contact 'toe' pulls on the ground (N = -3.1 N)" ...
};

// forces: e.g. ForwardDynamics::contact_forces; foot: the contact indices to sum (empty:
// all of forces).
GroundWrench ground_wrench(const DynamicModel& model, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& p, const std::vector<ContactForce>& forces,
                           const std::vector<int>& foot = {});

}  // namespace sinew
