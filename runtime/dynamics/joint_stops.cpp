#include "runtime/dynamics/joint_stops.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "runtime/dynamics/kkt.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

namespace {

// The velocity after an impact of coordinate i on its stop with coefficient e.
Eigen::VectorXd stop_impact(const DynamicModel& model, const Eigen::VectorXd& p,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& qd, int i, double e) {
  const int n = static_cast<int>(q.size()), m = model.nloop_rows();
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m + 1, n);
  if (m > 0) J.topRows(m) = model.constraint_jacobian(q, p);
  J(m, i) = 1;
  Eigen::VectorXd c = Eigen::VectorXd::Zero(m + 1);
  c[m] = -e * qd[i];
  const Eigen::MatrixXd M = model.mass_matrix(q, p);
  return solve_kkt(M, J, M * qd, c).x;
}

}  // namespace

std::vector<EventHook> joint_stop_hooks(const DynamicModel& model, const Eigen::VectorXd& p,
                                        const JointStops& s) {
  const Eigen::Index n = s.lower.size();
  if (s.upper.size() != n || static_cast<Eigen::Index>(s.names.size()) != n)
    throw std::invalid_argument("joint stops: lower, upper and names need one entry per coordinate");
  if (!(s.restitution >= 0 && s.restitution <= 1))
    throw std::invalid_argument("joint stops: the restitution must be in [0, 1], got " +
                                format_number(s.restitution));
  std::vector<EventHook> hooks;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(s.lower[i] < s.upper[i]))
      throw std::invalid_argument("joint stops: " + s.names[i] + " has lower >= upper");
    for (int side = 0; side < 2; ++side) {
      const double bound = side == 0 ? s.lower[i] : s.upper[i];
      if (!std::isfinite(bound)) continue;
      const double sign = side == 0 ? 1 : -1;  // guard > 0 inside the range
      EventHook h;
      h.name = s.names[i] + " reached its " + (side == 0 ? "lower" : "upper") + " stop " +
               format_number(bound);
      h.direction = -1;
      const int k = static_cast<int>(i);
      h.guard = [k, bound, sign](double, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
        return sign * (q[k] - bound);
      };
      const StopAction action = s.action;
      const double e = s.restitution, rest = s.rest_speed;
      h.action = [&model, &p, k, bound, sign, action, e, rest](double, Eigen::VectorXd& q,
                                                               Eigen::VectorXd& qd) {
        if (action == StopAction::End) return false;
        // restart just inside the range: CVODE ignores a guard that is exactly 0 at the
        // restart until it moves away from 0, so a short rebound that falls back through
        // the stop within one step would go unseen; from > 0 any return is a sign change
        q[k] = bound + sign * 1e-10 * (1 + std::fabs(bound));
        qd = stop_impact(model, p, q, qd, k, e);
        return std::fabs(qd[k]) >= rest;  // at rest on the stop: end (see the header)
      };
      hooks.push_back(std::move(h));
    }
  }
  return hooks;
}

}  // namespace sinew
