// sinew reproduce vukobratovic (exploration build)
#include <iostream>
#include <iomanip>

#include "examples/reproduce.h"
#include "examples/vukobratovic/gait.h"

namespace sinew {

int reproduce_vukobratovic(const ReproduceOptions& opt) {
  (void)opt;
  using namespace vukobratovic;
  const Biped b(biped_spec_path());
  for (double T : {0.6, 0.8, 1.0}) for (double am : {0.1, 0.2, 0.3}) {
  OrbitOptions oo;
  const Orbit o = find_orbit(b.half_step(T, am), 0, T, Biped::mirror(), forcing_guess(b, T, am), oo);
  std::cout << "guess " << forcing_guess(b, T, am).transpose() << "\n";
  std::cout << "T " << T << " am " << am << " conv " << o.converged << " it " << o.iterations << " res " << o.residual
            << " x0 " << o.x0.transpose() << " ev " << o.eigenvalues.transpose() << " " << o.message << "\n";
  if (o.converged) {
    GaitMeasures g = measure(b, T, am, o.x0);
    std::cout << "  psi " << g.psi_range << " theta " << g.theta_range << " mu " << g.friction << " Rz " << g.min_normal << " v " << g.speed << "\n";
  }
  }
  return 0;
}

}  // namespace sinew
