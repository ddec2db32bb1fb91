// Plastic (perfectly inelastic, no-slip) impact map. With the configuration fixed over the
// impact, the post-impact velocity and the impulses solve
//   M (qd+ - qd-) = J_Phi^T i_Phi + J_r^T i_r,   J_Phi qd+ = 0,   J_r qd+ = 0,
// J_Phi the loop rows and J_r the rows of the contacts held after the impact (the one
// touching down, and the old stance where it stays) and of the coordinates held on joint
// stops (held_coordinates: qd+_i = 0 through the impact). qd+ is the M-orthogonal projection
// of qd- onto the null space of the held rows, so kinetic energy never increases.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/forward_dynamics.h"

namespace sinew {

struct ImpactResult {
  ContactSet held;                             // constrained after the impact
  ContactSet released;                         // were in contact, leave at the impact
  Eigen::VectorXd qd_plus;                     // n
  Eigen::VectorXd loop_impulses;               // m, N s (or N m s)
  std::vector<ContactForce> contact_impulses;  // per held contact, N s
  std::vector<double> takeoff_velocity;        // per released contact: normal velocity, m/s
  double kinetic_before = 0, kinetic_after = 0;  // J
  int rank = 0, redundant = 0;                 // of the held rows
  double constraint_residual = 0;              // ||J qd+||_2
  // every held normal impulse >= -sign_tol and every take-off velocity >= -sign_tol
  bool consistent = false;
  // "consistent" or "contact 'toe 1' would pull (normal impulse -0.3 N s); contact ..."
  std::string message;
};

// The impact map with a given outcome. held and released must not overlap.
ImpactResult impact_map(const DynamicModel& model, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& qd_minus, const Eigen::VectorXd& p,
                        const ContactSet& held, const ContactSet& released,
                        const DynamicsOptions& options = {},
                        const std::vector<int>& held_coordinates = {});

// The outcomes of a touchdown: every split of the old stance (the contacts not touching down
// now) into contacts that stay and contacts that lift off, ordered by the number staying,
// from all lifting off (lift_off(), the walking-gait assumption) to all staying (stay()).
// Partial splits matter for feet: after a heel strike the old flat foot may roll onto its
// toe alone. preferred: the first consistent outcome in that order, -1 when none is.
struct ImpactOutcomes {
  std::vector<ImpactResult> outcomes;
  int preferred = -1;
  // "outcome 1 of 4 (lift-off of 'heel1', 'toe1') consistent" or, when none is, each verdict
  std::string message;
  const ImpactResult& lift_off() const { return outcomes.front(); }
  const ImpactResult& stay() const { return outcomes.back(); }
  // outcomes[preferred]; throws std::logic_error when preferred is -1
  const ImpactResult& chosen() const;
};

// touching: contacts reaching the ground now; stance: contacts on the ground before (at most
// 10 not touching; std::invalid_argument beyond).
ImpactOutcomes plastic_impact(const DynamicModel& model, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& qd_minus, const Eigen::VectorXd& p,
                              const ContactSet& touching, const ContactSet& stance,
                              const DynamicsOptions& options = {},
                              const std::vector<int>& held_coordinates = {});

}  // namespace sinew
