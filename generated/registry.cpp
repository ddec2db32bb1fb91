#include "generated/registry.h"

// The committed generated models (generated/<model>/), one per spec in specs/.
// Regenerate all with: for s in specs/*.yaml; do build/sinew compile $s -o generated; done
// tests/unit/test_generated_fresh.cpp checks they match the specs and that this list is
// complete.
#include "generated/compensating_mass_biped/compensating_mass_biped.h"
#include "generated/double_pendulum_minus/double_pendulum_minus.h"
#include "generated/double_pendulum_plus/double_pendulum_plus.h"
#include "generated/four_bar_biped/four_bar_biped.h"
#include "generated/human_half_body/human_half_body.h"
#include "generated/human_leg/human_leg.h"
#include "generated/human_leg_motors/human_leg_motors.h"
#include "generated/quail_leg/quail_leg.h"
#include "generated/quail_leg_3cables/quail_leg_3cables.h"
#include "generated/quail_leg_bio4/quail_leg_bio4.h"
#include "generated/quail_leg_finger_left/quail_leg_finger_left.h"
#include "generated/revolute_knee_biped/revolute_knee_biped.h"
#include "generated/vukobratovic_6dof_biped/vukobratovic_6dof_biped.h"

namespace {
const sinew_model_info* (*const kModels[])(void) = {
    compensating_mass_biped_model_info,
    double_pendulum_minus_model_info,
    double_pendulum_plus_model_info,
    four_bar_biped_model_info,
    human_half_body_model_info,
    human_leg_model_info,
    human_leg_motors_model_info,
    quail_leg_model_info,
    quail_leg_3cables_model_info,
    quail_leg_bio4_model_info,
    quail_leg_finger_left_model_info,
    revolute_knee_biped_model_info,
    vukobratovic_6dof_biped_model_info,
};
}  // namespace

namespace sinew {

const sinew_model_info* linked_model(const std::string& name) {
  for (auto info : kModels)
    if (name == info()->name) return info();
  return nullptr;
}

std::vector<std::string> linked_model_names() {
  std::vector<std::string> names;
  for (auto info : kModels) names.emplace_back(info()->name);
  return names;
}

}  // namespace sinew
