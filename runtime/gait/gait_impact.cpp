#include "runtime/gait/gait_impact.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "runtime/solvers/nonlinear.h"

namespace sinew {

namespace {

std::string names(const DynamicModel& model, const std::vector<int>& contacts) {
  std::string s;
  for (int c : contacts) s += (s.empty() ? "'" : ", '") + model.contact_name(c) + "'";
  return s.empty() ? "none" : s;
}

}  // namespace

GaitImpact gait_impact(const DynamicModel& model, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qd_minus, const Eigen::VectorXd& p,
                       const ContactSet& touching, const ContactSet& stance,
                       const ContactSet& staying, const GaitImpactOptions& options) {
  model.check(staying);
  for (int c : staying.active)
    if (!stance.contains(c) || touching.contains(c))
      throw std::invalid_argument("gait_impact: staying contact '" + model.contact_name(c) +
                                  "' is not an old stance contact (stance " +
                                  names(model, stance.active) + ", touching " +
                                  names(model, touching.active) + ")");
  GaitImpact g;
  g.outcomes = plastic_impact(model, q, qd_minus, p, touching, stance, options.dynamics);
  std::vector<int> want = staying.active;
  std::sort(want.begin(), want.end());
  const int total = static_cast<int>(g.outcomes.outcomes.size());
  for (int i = 0; i < total; ++i) {
    const ImpactResult& r = g.outcomes.outcomes[i];
    if (r.consistent) g.consistent.push_back(i);
    std::vector<int> kept;
    for (int c : r.held.active)
      if (!touching.contains(c)) kept.push_back(c);
    std::sort(kept.begin(), kept.end());
    if (kept == want) g.expected = i;
  }
  // plastic_impact enumerates every split of stance \ touching: one of them is `staying`
  const ImpactResult& r = g.result();
  g.expected_consistent = r.consistent;
  double margin = std::numeric_limits<double>::infinity();
  std::string cone;
  for (const ContactForce& f : r.contact_impulses) {
    margin = std::min(margin, f.normal);
    if (options.friction >= 0) {
      const double m = options.friction * f.normal - f.tangential.norm();
      margin = std::min(margin, m);
      if (m < -options.dynamics.sign_tol) {
        g.expected_in_cone = false;
        cone += (cone.empty() ? "" : ", ") + ("'" + model.contact_name(f.contact) + "' (|i_t| " +
                                              format_number(f.tangential.norm()) + " > f i_n " +
                                              format_number(options.friction * f.normal) +
                                              " N s)");
      }
    }
  }
  for (double v : r.takeoff_velocity) margin = std::min(margin, v);
  g.margin = std::isfinite(margin) ? margin : 0;

  std::string what = "expected outcome " + std::to_string(g.expected + 1) + " of " +
                     std::to_string(total) + " (" +
                     (r.released.active.empty() ? std::string("all stay")
                                                : "lift-off of " + names(model, r.released.active)) +
                     ")";
  if (g.expected_consistent)
    what += " consistent";
  else
    what += " inconsistent: " + r.message;
  if (!g.expected_in_cone) what += "; outside the friction cone: " + cone;
  std::string others;
  for (int i : g.consistent)
    if (i != g.expected) others += (others.empty() ? "" : ", ") + std::to_string(i + 1);
  if (!others.empty()) what += "; also consistent: outcome " + others;
  g.message = what;
  return g;
}

double impulse_centre_of_pressure(const DynamicModel& model, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& p, const ImpactResult& impact,
                                  const ContactSet& foot) {
  const Eigen::MatrixXd pos = model.contact_positions(q, p);
  double sn = 0, sxn = 0;
  for (int c : foot.active) {
    const auto it = std::find_if(impact.contact_impulses.begin(), impact.contact_impulses.end(),
                                 [c](const ContactForce& f) { return f.contact == c; });
    if (it == impact.contact_impulses.end())
      throw std::invalid_argument("impulse_centre_of_pressure: contact '" +
                                  model.contact_name(c) + "' is not held by the impact");
    sn += it->normal;
    sxn += pos(c, 0) * it->normal;
  }
  return sn == 0 ? std::numeric_limits<double>::quiet_NaN() : sxn / sn;
}

}  // namespace sinew
