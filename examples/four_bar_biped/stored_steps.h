// Optimal steps at 2.2 km/h (converged local optima, IPOPT's Solve_Succeeded; the full
// `sinew reproduce four-bar-biped` reaches them from three starts), the start of the quick
// reproduction and of the convergence test. P as in parametrisation.h.
#pragma once

#include <Eigen/Dense>

#include <string>

namespace sinew::biped {

// knee: "four_bar" or "revolute"; empty when none is stored.
Eigen::VectorXd stored_step(const std::string& knee);
// The same with the toe phase (ToeLayout), a local optimum with the stance foot's angle at the
// heel impact bounded by -0.314 rad (GaitConfig::toe_foot_angle_max).
Eigen::VectorXd stored_toe_step(const std::string& knee);

}  // namespace sinew::biped
