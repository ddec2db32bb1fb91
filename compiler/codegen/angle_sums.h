// Sines and cosines of sums of coordinates, taken directly instead of by angle addition.
//
// The recursive derivation composes each body's world rotation from its parent's:
// for a planar chain cos(q0 + q1) arrives as cos q0 cos q1 - sin q0 sin q1, and the
// rotation of body k is a chain of k such products (at n = 7, 36 operations and the
// longest dependency chain of the mass matrix). With one sincos per coordinate that is the
// cheapest form; with vectorised sines and cosines (EmitOptions::vector_trig) a sine of a
// sum costs about as little as a sine of a coordinate, so this pass recognises every value
// that equals +-sin(a) or +-cos(a) of an integer combination a of coordinates and replaces
// it by that call on the sum. The products it replaced become dead and are not scheduled.
//
// Recognition is exact algebra, not pattern shapes: each value x*y +- z*w whose factors
// are known +-sin/cos of such combinations is expanded by the product-to-sum identities
// (cos A cos B = (cos(A-B) + cos(A+B))/2, ...) and accepted when the expansion is one
// term of coefficient +-1. Values built that way are exactly equal to the call in exact
// arithmetic; in doubles both agree to a few ulp.
#pragma once

#include "compiler/codegen/ir.h"

namespace sinew::codegen {

// prog with the recognised values replaced (rebuilt through a Builder, so CSE and the
// operand order stay canonical); replaced: how many values were replaced, if not null.
Program direct_angle_sums(const Program& prog, int* replaced = nullptr);

}  // namespace sinew::codegen
