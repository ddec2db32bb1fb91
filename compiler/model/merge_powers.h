// Products with the powers of one sum merged, whatever sign GiNaC gave the sum.
//
// Why: GiNaC writes a sum under an integer power with the sign that makes its first term's
// coefficient positive ((b - a)^-2 for (a - b)^-2), and its first term is the first in its
// hash order, which is seeded with addresses and so changes from run to run. A sum under a
// fractional power, or as a plain factor, keeps its sign. So the same product, say
// x^(-3/2) * x^(-2) with x a sum, is x^(-7/2) in one run and x^(-3/2) * (-x)^(-2) in another,
// and every derivative of it has a different shape (two terms instead of one): the kernels
// differed between runs by operation counts (the quail leg's cable wrap angles, asin of
// r / sqrt(x), with --parameters symbolic). Lowering sees through signs (lower.cpp) but not
// through a missing merge.
//
// merge_powers rewrites every product of e so that its shape is the same in every run:
//  - a sum that is a plain factor takes the sign GiNaC gives that sum under an integer
//    power (so x * (-x)^2 meets x^2 as (+-x)^3, the same in every run up to sign, which
//    lowering ignores);
//  - powers of one sum of either sign become one power: the integer one takes the other's
//    base, x^a * (-x)^n = (-1)^n x^(a + n) (for x > 0, where x^a is real). Two fractional
//    powers of opposite sums (sqrt(x) sqrt(-x)) stay as they are.
// Subexpressions that need neither come back unchanged (the same GiNaC object).
#pragma once

#include <ginac/ginac.h>

namespace sinew {

// One rewrite with a memo: reuse it for expressions that share subexpressions.
class PowerMerger : public GiNaC::map_function {
 public:
  GiNaC::ex operator()(const GiNaC::ex& e) override;

 private:
  GiNaC::exhashmap<GiNaC::ex> memo_;
};

GiNaC::ex merge_powers(const GiNaC::ex& e);

}  // namespace sinew
