// The impacts of a walking gait with loop constraints (Aoustin & Hamon 2013, eqs 12-17), on
// top of plastic_impact (runtime/dynamics/impact.h), which solves
//   M (qd+ - qd-) = J_Phi^T i_Phi + J_r^T i_r,  J_Phi qd+ = 0 (eq 13),  J_r qd+ = 0 (eqs 15-16)
// for every split of the old stance into contacts that stay and contacts that take off.
// The gait adds what its constraints need: the outcome it expects (e.g. the rear toe taking
// off while the front foot lands flat), whether that outcome is the physical one (its normal
// impulses >= 0, the take-off velocities >= 0, eq 36's friction cone on the impulses) and
// whether another outcome is consistent too (an ambiguous impact), and the centre of
// pressure of the impulses of a foot landing flat (eq 17, in world x).
// docs/dynamics_runtime.md, "Gait phases".
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/dynamics/impact.h"

namespace sinew {

struct GaitImpactOptions {
  DynamicsOptions dynamics;  // rank_tol, sign_tol (the sign checks' tolerance)
  double friction = -1;      // Coulomb coefficient for eq 36 (|i_t| <= f i_n); < 0: unchecked
};

struct GaitImpact {
  ImpactOutcomes outcomes;          // every split, from all taking off to all staying
  int expected = -1;                // index of the expected outcome in outcomes.outcomes
  bool expected_consistent = false; // its impulse and take-off signs hold
  bool expected_in_cone = true;     // every held impulse inside the friction cone (or unchecked)
  std::vector<int> consistent;      // indices of every consistent outcome
  // the smallest margin of the expected outcome's checks: min over held normal impulses
  // (N s), take-off normal velocities (m/s) and, with friction, f i_n - |i_t| (N s); > 0
  // strictly physical, the quantity a gait optimiser can keep >= 0
  double margin = 0;
  // "expected outcome 2 of 4 (lift-off of 'toe_1') consistent; also consistent: 1" or why not
  std::string message;
  const ImpactResult& result() const { return outcomes.outcomes.at(expected); }
};

// touching: the contacts that reach the ground now; stance: the contacts on the ground
// before; staying: the old stance contacts the gait expects to stay (the rest take off).
// Throws std::invalid_argument when staying is not a subset of stance \ touching.
GaitImpact gait_impact(const DynamicModel& model, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qd_minus, const Eigen::VectorXd& p,
                       const ContactSet& touching, const ContactSet& stance,
                       const ContactSet& staying, const GaitImpactOptions& options = {});

// Centre of pressure of the held impulses of `foot` (a subset of the outcome's held
// contacts, e.g. its heel and toe), world x: sum x_c i_cn / sum i_cn. With the foot flat
// this is the paper's eq 17 (its l_ZMP is this minus the ankle's x). NaN when the foot's
// normal impulses sum to 0; std::invalid_argument when a contact of foot is not held.
double impulse_centre_of_pressure(const DynamicModel& model, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& p, const ImpactResult& impact,
                                  const ContactSet& foot);

}  // namespace sinew
