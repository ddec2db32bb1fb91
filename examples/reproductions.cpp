// The table of paper reproductions behind `sinew reproduce`.
#include "examples/reproduce.h"

namespace sinew {

const std::vector<Reproduction>& reproductions() {
  static const std::vector<Reproduction> table = {
      {"bird-leg", "quail leg held by ligaments: equilibria, sweeps, stability", reproduce_bird_leg},
      {"four-bar-kinematics", "crossed four-bar knee: ICR and actuated angle over flexion",
       reproduce_four_bar_kinematics},
      {"linear-motor", "leg with linear motors: attachment design of eight architectures",
       reproduce_linear_motor},
      {"vukobratovic",
       "compensating-mass biped: repeatable half-steps, monodromy, operating diagram",
       reproduce_vukobratovic},
      {"four-bar-biped",
       "four-bar-knee biped: optimal cyclic steps, criterion against speed for both knees",
       reproduce_four_bar_biped},
  };
  return table;
}

}  // namespace sinew
