#include "compiler/codegen/hoist.h"

namespace sinew::codegen {

Hoisting hoist(const Function& f) {
  Hoisting h;
  const size_t n = f.code.size();
  h.hoisted.assign(n, false);
  h.slot.assign(n, -1);
  // p-only: a P input, a constant, or an operation whose operands are all p-only
  std::vector<bool> p_only(n, false);
  for (size_t i = 0; i < n; ++i) {
    const Instr& in = f.code[i];
    if (in.op == Op::Const) {
      p_only[i] = true;
    } else if (in.op == Op::Input) {
      p_only[i] = in.input == InputKind::P;
    } else {
      p_only[i] = (in.a < 0 || p_only[in.a]) && (in.b < 0 || p_only[in.b]);
      h.hoisted[i] = p_only[i];
    }
  }
  // a sin/cos pair stays together on one side
  for (size_t i = 0; i < n; ++i)
    if (f.code[i].partner >= 0 && h.hoisted[i] != h.hoisted[f.code[i].partner])
      h.hoisted[i] = h.hoisted[f.code[i].partner] = false;
  auto need = [&](int v) {
    if (v >= 0 && h.hoisted[v] && h.slot[v] < 0) h.slot[v] = h.slots++;
  };
  // slots in code order of first use, so pc's layout is deterministic
  for (size_t i = 0; i < n; ++i) {
    if (h.hoisted[i] || f.code[i].leaf()) continue;
    need(f.code[i].a);
    need(f.code[i].b);
  }
  for (const std::vector<int>& out : f.outputs)
    for (int v : out) need(v);
  return h;
}

OpCounts count_ops(const Function& f, const Hoisting& h, bool prepare) {
  Function part;
  for (size_t i = 0; i < f.code.size(); ++i) {
    Instr in = f.code[i];
    if (in.leaf() || h.hoisted[i] != prepare) in = Instr{};  // a constant: counts nothing
    // the pair test of count_ops compares positions; keep them
    part.code.push_back(in);
  }
  return count_ops(part);
}

}  // namespace sinew::codegen
