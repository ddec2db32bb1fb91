// Scheduling: Program -> Function (compiler/codegen/ir.h). Drops dead values, orders the
// rest depth-first (post-order) from the outputs, in kernel order and row-major entry
// order, and numbers them densely; this order is what makes temporaries t0, t1, ...
// deterministic. Paired sin/cos (compiler/codegen/sincos.h) are placed next to each
// other, sin first.
//
// With several kernels, values needed by more than one kernel come first (the shared
// section), then each kernel's own values in its section, so evaluate_all can skip the
// work of kernels whose output is not requested.
#pragma once

#include "compiler/codegen/ir.h"

namespace sinew::codegen {

Function schedule(const Program& prog);

}  // namespace sinew::codegen
