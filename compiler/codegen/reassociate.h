// Reassociation of sums and products by when their terms are ready (tree-height reduction).
//
// Lowering builds a sum in the order the derivation wrote it: M[k][k] of a chain arrives as
// ((M[k+1][k+1] + pc) + 2 (...)), so each step down the chain adds two additions to the
// longest dependency path although one of them only adds a number known from the start.
// On an out-of-order core a kernel of a few hundred operations runs at the speed of that
// path, not of its operation count (chain_7's M+G: 14 operations after the sines and
// cosines, at 4 cycles each about as long as the sincos itself).
//
// The pass regroups every cluster of single-use additions and subtractions (and, separately,
// of single-use multiplications): the terms of the cluster are combined two at a time, always
// the two that are ready first (Huffman's rule; for operations of equal latency it gives
// the least finishing time of the cluster). Ready times come from a latency model: inputs and
// parameter-only values at 0 (hoisted into prepare or computed while the sines wait), a call
// kCallLatency after its argument, any other operation one unit after its last operand.
// Values used more than once (shared partial sums, outputs) are cluster boundaries, so no
// sharing is lost: the operation count never grows and usually stays the same.
//
// It changes the rounding of the regrouped sums (results agree with the interpreted path to
// a few ulp of the largest term), so it runs only where the kernels are timed against
// latency: with EmitOptions::vector_trig (LowerOptions::reassociate).
#pragma once

#include "compiler/codegen/ir.h"

namespace sinew::codegen {

// Latency of a call in units of one arithmetic operation (a sincos of 4 lanes is ~60 cycles,
// an addition or multiply-add 3-4).
inline constexpr int kCallLatency = 16;

// prog with its sum and product clusters regrouped; regrouped: how many clusters of three or
// more terms were rebuilt, if not null.
Program reassociate(const Program& prog, int* regrouped = nullptr);

// Length of the longest dependency path to any output, in the latency model above.
int critical_path(const Program& prog);
int critical_path(const Function& f);

}  // namespace sinew::codegen
