#include "runtime/dynamics/forward_dynamics.h"

#include "runtime/dynamics/kkt.h"

namespace sinew {

ForwardDynamics forward_dynamics(const DynamicModel& model, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                 const Eigen::VectorXd& p, const ContactSet& contacts,
                                 const DynamicsOptions& options) {
  const ConstraintStack s = model.stack(q, qd, p, contacts);
  const KktSolution k = solve_kkt(model.mass_matrix(q, p), s.J, tau - model.bias(q, qd, p),
                                  -s.bias, options.rank_tol);
  ForwardDynamics out;
  out.qdd = k.x;
  model.split(s, k.mu, out.loop_forces, out.contact_forces);
  out.constraint_rows = s.rows();
  out.rank = k.rank;
  out.constraint_residual = k.constraint_residual;
  return out;
}

}  // namespace sinew
