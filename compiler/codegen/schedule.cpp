#include "compiler/codegen/schedule.h"

#include <utility>

#include "compiler/diagnostics.h"

namespace sinew::codegen {
namespace {

constexpr int kUnused = -1, kShared = -2;

// Iterative post-order DFS (expressions can be deep chains): calls post(v) once every
// operand of v has been visited. seen[] is shared between calls.
template <class Post>
void post_order(const Program& prog, int root, std::vector<char>& seen, Post post) {
  if (seen[root]) return;
  std::vector<std::pair<int, int>> stack{{root, 0}};
  seen[root] = 1;
  while (!stack.empty()) {
    auto [v, i] = stack.back();
    if (i < 2) {
      ++stack.back().second;
      int child = i == 0 ? prog.values[v].a : prog.values[v].b;
      if (child >= 0 && !seen[child]) {
        seen[child] = 1;
        stack.push_back({child, 0});
      }
      continue;
    }
    stack.pop_back();
    post(v);
  }
}

// owner[v]: the one kernel that needs v, kShared, or kUnused.
std::vector<int> owners(const Program& prog) {
  std::vector<int> owner(prog.values.size(), kUnused);
  for (size_t k = 0; k < prog.outputs.size(); ++k) {
    std::vector<char> seen(prog.values.size(), 0);
    for (int root : prog.outputs[k])
      post_order(prog, root, seen, [&](int v) {
        owner[v] =
            owner[v] == kUnused || owner[v] == static_cast<int>(k) ? static_cast<int>(k) : kShared;
      });
  }
  // a sin/cos pair is computed in one place: shared when its members' kernels differ
  for (size_t v = 0; v < prog.values.size(); ++v) {
    int p = prog.values[v].partner;
    if (p < 0) continue;
    SINEW_ASSERT(owner[v] != kUnused && owner[p] != kUnused, "schedule: dead sin/cos pair");
    if (owner[v] != owner[p]) owner[v] = owner[p] = kShared;
  }
  return owner;
}

}  // namespace

Function schedule(const Program& prog) {
  const std::vector<int> owner = owners(prog);
  std::vector<int> index(prog.values.size(), -1);  // Program value -> Function code index
  Function f;

  auto place = [&](int v) {
    index[v] = static_cast<int>(f.code.size());
    f.code.push_back(prog.values[v]);
  };
  // places v, and its partner right after (sin before cos)
  auto place_with_partner = [&](int v, std::vector<char>& seen) {
    int p = prog.values[v].partner;
    if (p < 0) return place(v);
    seen[p] = 1;
    bool v_is_sin = prog.values[v].fn == Fn::Sin;
    place(v_is_sin ? v : p);
    place(v_is_sin ? p : v);
  };

  // shared section: walk every kernel's graph, place only shared values
  std::vector<char> seen(prog.values.size(), 0);
  for (const auto& entries : prog.outputs)
    for (int root : entries)
      post_order(prog, root, seen, [&](int v) {
        if (owner[v] == kShared && index[v] < 0) place_with_partner(v, seen);
      });

  // one section per kernel: its own values; everything else is placed already
  for (size_t k = 0; k < prog.outputs.size(); ++k) {
    f.sections.push_back(static_cast<int>(f.code.size()));
    std::vector<char> seen_k(prog.values.size(), 0);
    for (size_t v = 0; v < prog.values.size(); ++v) seen_k[v] = index[v] >= 0;
    for (int root : prog.outputs[k])
      post_order(prog, root, seen_k, [&](int v) {
        if (index[v] < 0) place_with_partner(v, seen_k);
      });
  }

  for (Instr& in : f.code) {
    if (in.a >= 0) in.a = index[in.a];
    if (in.b >= 0) in.b = index[in.b];
    if (in.partner >= 0) in.partner = index[in.partner];
  }
  for (const auto& entries : prog.outputs) {
    std::vector<int> out;
    for (int v : entries) out.push_back(index[v]);
    f.outputs.push_back(std::move(out));
  }
  return f;
}

}  // namespace sinew::codegen
