// Reproduction of Chevallereau & Abourachid, "Modeling of bird leg" (2021), sections 2-5.
#include <iostream>

#include "examples/reproduce.h"

namespace sinew {

int reproduce_bird_leg(const ReproduceOptions& opt) {
  (void)opt;
  std::cerr << "sinew reproduce bird-leg: not implemented yet\n";
  return 3;
}

}  // namespace sinew
