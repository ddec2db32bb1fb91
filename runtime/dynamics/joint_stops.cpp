#include "runtime/dynamics/joint_stops.h"

#include <cmath>
#include <stdexcept>

#include "runtime/dynamics/kkt.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

void check_joint_stops(const JointStops& s, int nq) {
  if (s.empty()) return;
  const auto n = static_cast<size_t>(nq);
  if (s.lower.size() != nq || s.upper.size() != nq || s.names.size() != n ||
      (!s.action.empty() && s.action.size() != n) ||
      (!s.restitution.empty() && s.restitution.size() != n))
    throw std::invalid_argument(
        "joint stops: lower, upper, names (and action, restitution when given) need one entry "
        "per coordinate, nq = " + std::to_string(nq));
  if (!(s.rest_speed >= 0))
    throw std::invalid_argument("joint stops: rest_speed must be >= 0");
  for (int i = 0; i < nq; ++i) {
    if (!(s.lower[i] < s.upper[i]))
      throw std::invalid_argument("joint stops: " + s.names[i] + " has lower >= upper");
    const double e = s.restitution.empty() ? 0 : s.restitution[i];
    if (!(e >= 0 && e <= 1))
      throw std::invalid_argument("joint stops: the restitution of " + s.names[i] +
                                  " must be in [0, 1], got " + format_number(e));
  }
}

std::vector<StopSide> stop_sides(const JointStops& s) {
  std::vector<StopSide> sides;
  for (Eigen::Index i = 0; i < s.lower.size(); ++i) {
    if (std::isfinite(s.lower[i])) sides.push_back({static_cast<int>(i), s.lower[i], 1});
    if (std::isfinite(s.upper[i])) sides.push_back({static_cast<int>(i), s.upper[i], -1});
  }
  return sides;
}

StopImpactResult stop_impact(const DynamicModel& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd_minus, const Eigen::VectorXd& p,
                             const ContactSet& contacts, const std::vector<StopSide>& held,
                             const StopSide& side, double e, const DynamicsOptions& options) {
  StopImpactResult r;
  r.contacts = contacts;
  r.held = held;
  const Eigen::MatrixXd M = model.mass_matrix(q, p);
  const int i = side.coordinate, dim = model.contact_dim();
  for (;;) {
    std::vector<int> coords;
    for (const StopSide& h : r.held) coords.push_back(h.coordinate);
    coords.push_back(i);  // the impacting row last
    const ConstraintStack s = model.stack(q, Eigen::VectorXd(), p, r.contacts, coords);
    Eigen::VectorXd c = Eigen::VectorXd::Zero(s.rows());
    c[s.rows() - 1] = -e * qd_minus[i];
    const KktSolution k = solve_kkt(M, s.J, M * qd_minus, c, options.rank_tol);
    r.qd_plus = k.x;
    r.impulse = side.sign * k.mu[s.rows() - 1];
    // the most pulling contact or held stop, if any pulls
    double worst = -options.sign_tol;
    int worst_contact = -1, worst_stop = -1;
    for (size_t a = 0; a < s.contacts.size(); ++a) {
      const double n = k.mu[s.loop_rows + dim * static_cast<int>(a) + dim - 1];
      if (n < worst) worst = n, worst_contact = static_cast<int>(a), worst_stop = -1;
    }
    for (size_t h = 0; h < r.held.size(); ++h) {
      const double n = r.held[h].sign * k.mu[s.coordinate_row(static_cast<int>(h))];
      if (n < worst) worst = n, worst_stop = static_cast<int>(h), worst_contact = -1;
    }
    if (worst_contact >= 0) {
      auto& a = r.contacts.active;
      r.released.push_back("contact '" + model.contact_name(a[worst_contact]) +
                           "' (normal impulse " + format_number(worst) + " N s)");
      a.erase(a.begin() + worst_contact);
    } else if (worst_stop >= 0) {
      const StopSide& h = r.held[worst_stop];
      r.released.push_back("the " + std::string(h.side()) + " stop of '" +
                           model.kernels().q_names().at(h.coordinate) + "' (impulse " +
                           format_number(worst) + ")");
      r.held.erase(r.held.begin() + worst_stop);
    } else {
      return r;
    }
  }
}

}  // namespace sinew
