// Optimal steps at 2.2 km/h found by `sinew reproduce four-bar-biped` (its JSON's P), the
// start of the quick reproduction and of the convergence test. P as in parametrisation.h.
#pragma once

#include <Eigen/Dense>

#include <string>

namespace sinew::biped {

// knee: "four_bar" or "revolute"; empty when none is stored.
Eigen::VectorXd stored_step(const std::string& knee);

}  // namespace sinew::biped
