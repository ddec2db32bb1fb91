#include "examples/four_bar_biped/stored_steps.h"

namespace sinew::biped {

Eigen::VectorXd stored_step(const std::string& knee) {
  (void)knee;
  return {};
}

}  // namespace sinew::biped
