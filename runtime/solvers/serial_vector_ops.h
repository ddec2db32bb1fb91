// Compiled replacements for the SUNDIALS serial N_Vector operations that CVODE's Adams
// method with fixed-point iteration calls on every step (linear sums, scaling, the
// weighted RMS norm, the fused Nordsieck updates).
//
// Why: Debian's libsundials 6.4.1 (libsundials-cvode6) is built without optimisation
// (its N_VLinearSum_Serial spills every argument to the stack: objdump -d shows -O0
// code), and for the small systems of runtime/analysis/periodic_orbit.cpp these vector
// operations took about 60 % of all instructions (callgrind, the 10 x 10 operating diagram
// of bench/bench_vukobratovic.cpp). The replacements compute the same expressions in the
// same order, element by element, so results do not change.
#pragma once

#include <nvector/nvector_serial.h>

namespace sinew {

// Points v's operation table at the compiled versions. N_VClone copies the table, so call
// it on the template vector before CVodeInit / SUNNonlinSol_FixedPoint clone it.
void use_compiled_serial_ops(N_Vector v);

}  // namespace sinew
