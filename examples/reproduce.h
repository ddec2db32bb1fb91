// Paper reproductions behind `sinew reproduce <paper>`.
#pragma once

#include <string>
#include <vector>

namespace sinew {

struct ReproduceOptions {
  std::string json;   // write the results here ("" = don't)
  std::string out;    // write tables (CSV) and figures here ("" = don't)
  bool plots = true;  // draw figures when out is set
  bool quick = false;  // reduced sweeps (a test of the JSON contract); only some papers heed it
};

// Chevallereau & Abourachid, "Modeling of bird leg" (2021), sections 2-5.
int reproduce_bird_leg(const ReproduceOptions& opt);

// Aoustin & Hamon, crossed four-bar knee (2013): the knee's instantaneous centre of rotation
// and the actuated angle alpha_1 against the knee angle over the flexion range.
int reproduce_four_bar_kinematics(const ReproduceOptions& opt);

// Chevallereau, Wenger, Aoustin et al., leg design with linear actuation (2021): attachment
// points of the eight three-motor architectures optimised over the desired motions.
int reproduce_linear_motor(const ReproduceOptions& opt);

// Vukobratovic & Frank, on the stability of biped locomotion: the compensating-mass biped's
// repeatable half-steps, their monodromy, and the operating diagram over (T, alpha_m).
int reproduce_vukobratovic(const ReproduceOptions& opt);

// Aoustin & Hamon (2013), sections 4-5: optimal cyclic steps of the four-bar-knee biped and
// its revolute-knee twin, and their criterion over speed.
int reproduce_four_bar_biped(const ReproduceOptions& opt);

// One entry per paper: `sinew reproduce NAME` and `reproduce all` (in this order) read this
// table, so adding a paper is one entry here and its folder in examples/.
struct Reproduction {
  const char* name;  // the CLI's NAME, also OUT/<name>.json and OUT/<name>/ under `all`
  const char* doc;   // one line for --help
  int (*run)(const ReproduceOptions&);
};
const std::vector<Reproduction>& reproductions();

}  // namespace sinew
