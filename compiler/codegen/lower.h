// Lowering: GiNaC expressions of a KernelSet -> Program (compiler/codegen/ir.h).
//
// Every expression is built through one codegen::Builder (compiler/codegen/cse.h), so
// equal subexpressions become one value (CSE across all lowered kernels). On the way:
//  - integer powers become multiplications by repeated squaring (x^2 -> x*x, x^-1 -> 1/x),
//    half-integer powers use sqrt (x^(1/2) -> sqrt(x), x^(-1/2) -> 1/sqrt(x),
//    x^(3/2) -> x*sqrt(x)); other exponents call pow;
//  - sums are sums and differences (no multiplications by -1), products are
//    coefficient * numerator / denominator;
//  - numbers (rationals, floats, GiNaC constants such as Pi) become doubles.
// Operands of sums and products are ordered by a structural key that depends only on the
// expression and on the positions of the input symbols, never on GiNaC's internal term
// order (which follows symbol creation serials): the same KernelSet always lowers to the
// same Program, whatever symbols the process created before.
//
// Supported: add, mul, power, numeric (real), the input symbols, sin, cos, tan, asin, acos,
// atan, atan2, exp, log, abs, and GiNaC constants. Anything else, or a symbol that is not
// an input, is an internal error (SINEW_ASSERT) naming it and the kernel.
#pragma once

#include <vector>

#include "compiler/codegen/ir.h"
#include "compiler/model/kernel_set.h"

namespace sinew::codegen {

// Lowers the given kernels (indices into ks.kernels, in that order) into one Program with
// shared values; Program::outputs[i] are the row-major entries of ks.kernels[kernels[i]].
Program lower(const KernelSet& ks, const std::vector<int>& kernels);

}  // namespace sinew::codegen
