// Common-subexpression elimination by hash-consing: every value is created through a
// Builder, which returns the existing value when the same operation on the same operands
// was built before (a + b and b + a are the same). Lowering all kernels of a model through
// one Builder shares sin/cos/sqrt/powers across all outputs; one Builder per kernel gives
// each kernel function its own CSE.
//
// The Builder also folds constants locally (c1 + c2, x * 1, x * 0, x + 0, x / 1, -(-x),
// f(constant)), and turns additions of negated values into subtractions, so no later pass
// has to. A fold that would give a non-finite value is not done (the code computes it).
#pragma once

#include <cstdint>
#include <map>
#include <tuple>
#include <vector>

#include "compiler/codegen/ir.h"

namespace sinew::codegen {

class Builder {
 public:
  // Appends to prog.values; prog must outlive the Builder.
  explicit Builder(Program& prog) : prog_(prog) {}

  int constant(double v);
  int input(InputKind kind, int index);
  int add(int a, int b);
  int sub(int a, int b);
  int mul(int a, int b);
  int div(int a, int b);
  int neg(int a);
  // b only for two-argument functions (atan2(a, b), pow(a, b)).
  int call(Fn fn, int a, int b = -1);
  // in, with its operands renamed through nv (old value -> value of this Builder): how a
  // pass that rebuilds a Program copies the values it leaves alone
  int copy(const Instr& in, const std::vector<int>& nv);

  const Instr& at(int v) const { return prog_.values[v]; }
  bool is_const(int v, double c) const { return at(v).op == Op::Const && at(v).value == c; }

 private:
  // op, a, b, constant bits, input kind, input index, fn
  using Key = std::tuple<int, int, int, std::uint64_t, int, int, int>;
  int intern(const Instr& in);
  bool is_const(int v) const { return at(v).op == Op::Const; }
  double cval(int v) const { return at(v).value; }
  // constant(v) when v is finite, else -1
  int folded(double v);
  // canonical operand order of commutative operations: constants, then inputs (q, qd, p by
  // index), then temporaries by creation; a + b and b + a then print alike everywhere
  bool before(int a, int b) const;

  Program& prog_;
  std::map<Key, int> table_;
};

}  // namespace sinew::codegen
