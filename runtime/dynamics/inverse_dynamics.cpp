#include "runtime/dynamics/inverse_dynamics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/dynamics/kkt.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

Eigen::MatrixXd selection_matrix(int nq, const std::vector<int>& actuated) {
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(nq, static_cast<int>(actuated.size()));
  for (size_t j = 0; j < actuated.size(); ++j) {
    if (actuated[j] < 0 || actuated[j] >= nq)
      throw std::invalid_argument("actuated coordinate " + std::to_string(actuated[j]) +
                                  " out of range (nq = " + std::to_string(nq) + ")");
    B(actuated[j], static_cast<int>(j)) = 1;
  }
  return B;
}

InverseDynamics inverse_dynamics(const DynamicModel& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                 const Eigen::VectorXd& p, const std::vector<int>& actuated,
                                 const ContactSet& contacts, const DynamicsOptions& options) {
  return inverse_dynamics(model, q, qd, qdd, p, selection_matrix(model.nq(), actuated), contacts,
                          options);
}

InverseDynamics inverse_dynamics(const DynamicModel& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& qdd,
                                 const Eigen::VectorXd& p, const Eigen::MatrixXd& B,
                                 const ContactSet& contacts, const DynamicsOptions& options) {
  const int n = model.nq();
  if (B.rows() != n)
    throw std::invalid_argument("inverse_dynamics: actuation matrix has " +
                                std::to_string(B.rows()) + " rows, nq = " + std::to_string(n));
  const ConstraintStack s = model.stack(q, qd, p, contacts);
  const int na = static_cast<int>(B.cols()), k = s.rows();
  const Eigen::VectorXd rhs = model.mass_matrix(q, p) * qdd + model.bias(q, qd, p);
  Eigen::MatrixXd A(n, na + k);
  A << B, s.J.transpose();
  const LeastSquares ls = solve_least_squares(A, rhs, options.rank_tol);

  InverseDynamics out;
  out.u = ls.x.head(na);
  out.tau = B * out.u;
  model.split(s, ls.x.tail(k), out.loop_forces, out.contact_forces);
  out.unknowns = na + k;
  out.rank = ls.rank;
  out.residual = ls.residual;
  out.constraint_residual = k > 0 ? (s.J * qdd + s.bias).norm() : 0.0;
  const double tol = 1e-8 * (1 + rhs.norm());
  out.exact = out.residual <= tol && out.constraint_residual <= tol;
  const std::string shape = std::to_string(out.unknowns) + " unknowns of rank " +
                            std::to_string(out.rank);
  if (out.constraint_residual > tol)
    out.message = "qdd violates the active constraints: |J qdd + Jdot qd| = " +
                  format_number(out.constraint_residual) + "; ";
  if (out.residual > tol)
    out.message += "not producible by the actuators and constraints: residual " +
                   format_number(out.residual) + " (" + shape + ", least squares)";
  else
    out.message += std::string(out.exact ? "exact" : "dynamics met") + ": residual " +
                   format_number(out.residual) + ", " + shape +
                   (out.rank < out.unknowns ? " (minimum-norm efforts and forces)" : "");
  return out;
}

GroundWrench ground_wrench(const DynamicModel& model, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& p, const std::vector<ContactForce>& forces,
                           const std::vector<int>& foot) {
  const int dim = model.contact_dim();
  const Eigen::MatrixXd pos = model.contact_positions(q, p);
  GroundWrench w;
  w.force = Eigen::VectorXd::Zero(dim);
  Eigen::VectorXd moment = Eigen::VectorXd::Zero(dim - 1);
  w.inside = true;
  for (const ContactForce& f : forces) {
    if (!foot.empty() && std::find(foot.begin(), foot.end(), f.contact) == foot.end()) continue;
    w.force += f.force;
    w.normal += f.normal;
    moment += pos.row(f.contact).head(dim - 1).transpose() * f.normal;
    if (f.normal < 0) {
      w.inside = false;
      w.message += std::string(w.message.empty() ? "" : "; ") + "contact '" +
                   model.contact_name(f.contact) + "' pulls on the ground (N = " +
                   format_number(f.normal) + " N)";
    }
  }
  if (w.normal > 0) {
    w.cop = moment / w.normal;
  } else {
    w.cop = Eigen::VectorXd::Constant(dim - 1, NAN);
    w.inside = false;
    w.message += std::string(w.message.empty() ? "" : "; ") +
                 "no centre of pressure: total normal force " + format_number(w.normal) + " N";
  }
  return w;
}

}  // namespace sinew
