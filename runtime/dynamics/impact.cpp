#include "runtime/dynamics/impact.h"

#include <algorithm>
#include <bitset>
#include <stdexcept>

#include "runtime/dynamics/kkt.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

ImpactResult impact_map(const DynamicModel& model, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& qd_minus, const Eigen::VectorXd& p,
                        const ContactSet& held, const ContactSet& released,
                        const DynamicsOptions& options,
                        const std::vector<int>& held_coordinates) {
  for (int c : released.active)
    if (held.contains(c))
      throw std::invalid_argument("impact_map: contact '" + model.contact_name(c) +
                                  "' is both held and released");
  model.check(released);
  const ConstraintStack s = model.stack(q, Eigen::VectorXd(), p, held, held_coordinates);
  const Eigen::MatrixXd M = model.mass_matrix(q, p);
  const KktSolution k =
      solve_kkt(M, s.J, M * qd_minus, Eigen::VectorXd::Zero(s.rows()), options.rank_tol);

  ImpactResult r;
  r.held = held;
  r.released = released;
  r.qd_plus = k.x;
  model.split(s, k.mu, r.loop_impulses, r.contact_impulses);
  r.kinetic_before = model.kinetic_energy(q, qd_minus, p);
  r.kinetic_after = model.kinetic_energy(q, r.qd_plus, p);
  r.rank = k.rank;
  r.redundant = k.redundant;
  r.constraint_residual = k.constraint_residual;

  r.consistent = true;
  auto fail = [&](const std::string& why) {
    r.consistent = false;
    r.message += (r.message.empty() ? "" : "; ") + why;
  };
  for (const ContactForce& f : r.contact_impulses)
    if (f.normal < -options.sign_tol)
      fail("contact '" + model.contact_name(f.contact) + "' would pull (normal impulse " +
           format_number(f.normal) + " N s)");
  if (!released.active.empty()) {
    const int dim = model.contact_dim();
    const Eigen::VectorXd v = model.contact_jacobian(q, p) * r.qd_plus;
    for (int c : released.active) {
      const double vn = v[dim * c + dim - 1];
      r.takeoff_velocity.push_back(vn);
      if (vn < -options.sign_tol)
        fail("contact '" + model.contact_name(c) + "' would move into the ground (" +
             format_number(vn) + " m/s)");
    }
  }
  if (r.consistent) r.message = "consistent";
  return r;
}

const ImpactResult& ImpactOutcomes::chosen() const {
  if (preferred < 0) throw std::logic_error("no consistent impact outcome: " + message);
  return outcomes[preferred];
}

ImpactOutcomes plastic_impact(const DynamicModel& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd_minus, const Eigen::VectorXd& p,
                              const ContactSet& touching, const ContactSet& stance,
                              const DynamicsOptions& options,
                              const std::vector<int>& held_coordinates) {
  std::vector<int> old;
  for (int c : stance.active)
    if (!touching.contains(c)) old.push_back(c);
  const int k = static_cast<int>(old.size());
  if (k > 10)
    throw std::invalid_argument("plastic_impact: " + std::to_string(k) +
                                " stance contacts give too many outcomes to enumerate");
  // staying subsets as bit masks, fewest staying first
  std::vector<unsigned> masks;
  for (unsigned mask = 0; mask < (1u << k); ++mask) masks.push_back(mask);
  std::stable_sort(masks.begin(), masks.end(), [](unsigned a, unsigned b) {
    return std::bitset<32>(a).count() < std::bitset<32>(b).count();
  });
  ImpactOutcomes o;
  std::string verdicts;
  for (unsigned mask : masks) {
    ContactSet held = touching, released;
    for (int i = 0; i < k; ++i) (mask >> i & 1u ? held : released).active.push_back(old[i]);
    o.outcomes.push_back(impact_map(model, q, qd_minus, p, held, released, options, held_coordinates));
    const ImpactResult& r = o.outcomes.back();
    std::string leaving;
    for (int c : released.active)
      leaving += (leaving.empty() ? "'" : ", '") + model.contact_name(c) + "'";
    const std::string what = "outcome " + std::to_string(o.outcomes.size()) + " of " +
                             std::to_string(masks.size()) + " (" +
                             (leaving.empty() ? "all stay" : "lift-off of " + leaving) + ")";
    if (r.consistent && o.preferred < 0) {
      o.preferred = static_cast<int>(o.outcomes.size()) - 1;
      o.message = what + " consistent";
    }
    verdicts += (verdicts.empty() ? "" : "; ") + what + ": " + r.message;
  }
  if (o.preferred < 0) o.message = "no consistent outcome: " + verdicts;
  return o;
}

}  // namespace sinew
