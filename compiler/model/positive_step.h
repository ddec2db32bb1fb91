// positive_step(x): 1 for x > 0, else 0 (0 at x = 0 and for NaN), as a GiNaC function.
//
// Why a function of its own: the cable geometry selects the touching or the lifted-off
// path of a pulley by the sign of its wrap angle. GiNaC's step() is 1/2 at 0 and has no
// derivative; this one has derivative 0 everywhere, which is exact for the sums
// sum_S c_S(q) L_S(q) the geometry builds: the selected quantities agree where a switch
// changes (the tangent points merge), so the delta terms of the derivative vanish.
// Lowering turns it into Fn::Step, emitted as (x > 0.0 ? 1.0 : 0.0): no branch, no NaN.
#pragma once

#include <ginac/ginac.h>

namespace sinew {

DECLARE_FUNCTION_1P(positive_step)

}  // namespace sinew
