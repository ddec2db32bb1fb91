// Hoisting of parameter-only values: what a kernel computes from p alone (composite masses,
// m c, m c^2 + I, products of lengths, ...) is the same at every call with the same
// parameters. `<model>_prepare(p, pc)` computes those values of evaluate_all once per
// parameter set into pc[<model>_npc], and `<model>_evaluate_all_prepared(q, qd, pc, outs)`
// reads them instead of recomputing (emit_cpp.cpp). With folded parameters nothing is
// parameter-only (constants are folded already) and pc is empty.
//
// Op counts are reported both ways (JSON sidecar: ops_per_call and ops_prepare next to ops),
// so the per-call cost of a model with symbolic parameters can be compared with one whose
// parameters are numbers.
#pragma once

#include <vector>

#include "compiler/codegen/ir.h"

namespace sinew::codegen {

struct Hoisting {
  std::vector<bool> hoisted;  // per value of the Function: computed by prepare
  std::vector<int> slot;      // per value: its pc index when prepare stores it, else -1
  int slots = 0;              // size of pc
};

// Values that depend on parameters and constants only, and are not leaves; a hoisted value
// gets a pc slot when a per-call value or an output reads it.
Hoisting hoist(const Function& f);

// Operation counts of the per-call part (hoisted values excluded) or of prepare alone.
OpCounts count_ops(const Function& f, const Hoisting& h, bool prepare);

}  // namespace sinew::codegen
