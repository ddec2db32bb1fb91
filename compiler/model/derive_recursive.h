// Recursive dynamics of a tree (derive_recursive.cpp): M by the composite-rigid-body
// algorithm, G from composite first moments, h by recursive Newton-Euler with qdd = 0, T
// from the recursive body velocities, C = 1/2 dh/dqd. The intermediates are appended to
// ks.temporaries (KernelSet), so the results must not be differentiated with GiNaC.
#pragma once

#include <vector>

#include "compiler/model/kernel_set.h"
#include "compiler/model/symbolic_model.h"

namespace sinew {

struct RecursiveDynamics {
  GiNaC::matrix mass_matrix;  // n x n, exactly symmetric
  std::vector<GiNaC::ex> gravity, bias;
  GiNaC::ex kinetic_energy;
  GiNaC::matrix coriolis;  // Christoffel C: Mdot - 2C skew
};

// coriolis: also C (it costs more than the rest together); else coriolis is empty
RecursiveDynamics derive_recursive_dynamics(const SymbolicModel& m, KernelSet& ks,
                                            bool coriolis = true);

}  // namespace sinew
