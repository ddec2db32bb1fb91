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
// GiNaC's term order and some of its normal forms follow its hash values, which depend on
// symbol serials and on addresses (they change from process to process): e.g. (a - b)^2
// prints as (b - a)^2 in every other run. Lowering does not depend on them: every
// expression is lowered as sign * C, with C a representative that is canonical up to sign,
// and operands of sums and products are ordered by a key that depends only on the
// expression and the positions of the input symbols. The same KernelSet, and the same
// KernelSet rebuilt in another process, lower to the same Program.
//
// KernelSet::temporaries are lowered as their definitions (once each: memoised).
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
