// d e / d x for the expressions derive builds, without GiNaC's ex::diff.
//
// Why: GiNaC's function::derivative first tries an explicit derivative and, for sin and cos
// and every other built-in function, gets there by throwing and catching an exception; with
// thousands of sin/cos factors that unwinding was a sixth of the whole compile. This one
// knows the derivatives of the functions specs use, visits each distinct subexpression once
// (memoised, so shared subtrees cost once), and hands anything else to GiNaC.
#pragma once

#include <ginac/ginac.h>

namespace sinew {

GiNaC::ex differentiate(const GiNaC::ex& e, const GiNaC::symbol& x);

}  // namespace sinew
