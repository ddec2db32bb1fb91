#include "compiler/codegen/sincos.h"

#include <map>

namespace sinew::codegen {

std::vector<bool> live_values(const Program& prog) {
  std::vector<bool> live(prog.values.size(), false);
  for (const auto& entries : prog.outputs)
    for (int v : entries) live[v] = true;
  // operands precede their users, so one backward sweep reaches everything
  for (size_t i = prog.values.size(); i-- > 0;) {
    if (!live[i]) continue;
    const Instr& in = prog.values[i];
    if (in.a >= 0) live[in.a] = true;
    if (in.b >= 0) live[in.b] = true;
  }
  return live;
}

int pair_sincos(Program& prog) {
  std::vector<bool> live = live_values(prog);
  std::map<int, int> sin_of;  // argument -> sin value (hash-consing: at most one each)
  for (size_t i = 0; i < prog.values.size(); ++i) {
    const Instr& in = prog.values[i];
    if (live[i] && in.op == Op::Call && in.fn == Fn::Sin) sin_of[in.a] = static_cast<int>(i);
  }
  int pairs = 0;
  for (size_t i = 0; i < prog.values.size(); ++i) {
    Instr& in = prog.values[i];
    if (!live[i] || in.op != Op::Call || in.fn != Fn::Cos) continue;
    auto s = sin_of.find(in.a);
    if (s == sin_of.end()) continue;
    in.partner = s->second;
    prog.values[s->second].partner = static_cast<int>(i);
    ++pairs;
  }
  return pairs;
}

}  // namespace sinew::codegen
