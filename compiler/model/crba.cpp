// The mass matrix by the composite-rigid-body algorithm (recursive_dynamics.h).
#include "compiler/model/recursive_dynamics.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;
namespace sp = spatial;

// Column i of M is the force that the composite body beyond joint i needs for a unit rate
// of coordinate i, carried up the tree and projected on each joint it passes.
matrix crba(const SymbolicModel& m, const CompositeTree& ct, Let& let) {
  const size_t nb = ct.tree.size(), n = m.q.size();
  const std::vector<TreeBody>& tree = ct.tree;
  matrix mm(n, n);
  for (size_t b = 1; b < nb; ++b)
    for (size_t k = 0; k < tree[b].s.size(); ++k) {
      const auto& [i, col] = tree[b].s[k];
      sp::Force f = let_force(let, sp::apply(ct.composite[b], col));
      for (size_t k2 = k; k2 < tree[b].s.size(); ++k2) {
        const auto& [i2, col2] = tree[b].s[k2];
        mm(i2, i) = mm(i, i2) = sp::dot(col2, f);
      }
      // a rotation about +-z through the body's origin: f = (I w, w x h), and its moment
      // about the parent's origin gains p x (w x h) = +-p.h, the shared temporary
      const bool about_z = ct.aligned && col.v[0].is_zero() && col.v[1].is_zero() &&
                           col.v[2].is_zero() && col.w[0].is_zero() && col.w[1].is_zero() &&
                           (col.w[2] == 1 || col.w[2] == -1);
      for (int a = static_cast<int>(b); tree[a].parent != 0;) {
        if (a == static_cast<int>(b) && about_z) {
          f.n[2] = let(f.n[2] + col.w[2] * ct.offset_dot_h[b]);
        } else {
          f = let_force(let, sp::to_parent(ct.pose[a], f));
        }
        a = tree[a].parent;
        for (const auto& [i2, col2] : tree[a].s) mm(i2, i) = mm(i, i2) = sp::dot(col2, f);
      }
    }
  return mm;
}

}  // namespace sinew
