// Pairs sin(x) and cos(x) of the same x so they are computed together: the schedule puts
// them next to each other and the emitter writes them in one declaration, which gcc turns
// into a single sincos() call. Only values live in some output are paired.
#pragma once

#include "compiler/codegen/ir.h"

namespace sinew::codegen {

// Sets Instr::partner on both members of every live sin/cos pair; returns the number of pairs.
int pair_sincos(Program& prog);

// live[v]: value v is needed by some output of prog.
std::vector<bool> live_values(const Program& prog);

}  // namespace sinew::codegen
