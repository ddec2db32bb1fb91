// Paper reproductions behind `sinew reproduce <paper>`.
#pragma once

#include <string>

namespace sinew {

struct ReproduceOptions {
  std::string json;   // write the results here ("" = don't)
  std::string out;    // write tables (CSV) and figures here ("" = don't)
  bool plots = true;  // draw figures when out is set
};

// Chevallereau & Abourachid, "Modeling of bird leg" (2021), sections 2-5.
int reproduce_bird_leg(const ReproduceOptions& opt);

// Aoustin & Hamon, crossed four-bar knee (2013): the knee's instantaneous centre of rotation
// and the actuated angle alpha_1 against the knee angle over the flexion range.
int reproduce_four_bar_kinematics(const ReproduceOptions& opt);

// Chevallereau, Wenger, Aoustin et al., leg design with linear actuation (2021): attachment
// points of the eight three-motor architectures optimised over the desired motions.
int reproduce_linear_motor(const ReproduceOptions& opt);

}  // namespace sinew
