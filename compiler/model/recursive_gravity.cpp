// The gravity forces from the composite first moments (recursive_dynamics.h).
#include "compiler/model/recursive_dynamics.h"
#include "compiler/model/rotation.h"

namespace sinew {

using GiNaC::ex;
namespace sp = spatial;

// The subtree beyond joint i weighs m_c g at its centre, so its wrench about the joint's
// frame origin is (h_c x g, m_c g) in that frame; G_i is minus its power on the joint column.
std::vector<ex> recursive_gravity(const SymbolicModel& m, const CompositeTree& ct, Let& let) {
  const std::vector<TreeBody>& tree = ct.tree;
  const size_t nb = tree.size();
  Vec g(3, ex(0));
  for (size_t i = 0; i < m.gravity.size(); ++i) g[i] = m.gravity[i];
  std::vector<Vec> gravity_in(nb);
  gravity_in[0] = g;
  std::vector<ex> out(m.q.size(), ex(0));
  for (size_t b = 1; b < nb; ++b) {
    gravity_in[b] = let(mul_transposed(tree[b].pose.R, gravity_in[tree[b].parent]));
    const sp::Inertia& c = ct.composite[b];
    const sp::Force w{sp::cross(c.h, gravity_in[b]),
                      {c.m * gravity_in[b][0], c.m * gravity_in[b][1], c.m * gravity_in[b][2]}};
    for (const auto& [i, col] : tree[b].s) out[i] = -sp::dot(col, w);
  }
  return out;
}

}  // namespace sinew
