// The bias forces by the recursive Newton-Euler algorithm with qdd = 0, and the kinetic
// energy from the same body velocities (recursive_dynamics.h).
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/recursive_dynamics.h"

namespace sinew {

using GiNaC::ex;
namespace sp = spatial;

// The base accelerates against gravity, so the gravity forces come out of the same pass;
// the joint's own velocity product is the apparent derivative of S qd.
RneaResult rnea(const SymbolicModel& m, const std::vector<TreeBody>& body_frames, Let& let) {
  const size_t nb = body_frames.size(), n = m.q.size();
  Vec g(3, ex(0));
  for (size_t i = 0; i < m.gravity.size(); ++i) g[i] = m.gravity[i];
  std::vector<sp::Motion> v(nb), a(nb);
  std::vector<sp::Force> f(nb);
  a[0].v = {-g[0], -g[1], -g[2]};
  RneaResult out;
  out.kinetic_energy = 0;
  for (size_t b = 1; b < nb; ++b) {
    const TreeBody& t = body_frames[b];
    sp::Motion vj;
    for (const auto& [i, col] : t.s)
      for (unsigned r = 0; r < 3; ++r) {
        vj.w[r] += col.w[r] * m.qd[i];
        vj.v[r] += col.v[r] * m.qd[i];
      }
    sp::Motion cj;
    for (unsigned r = 0; r < 3; ++r) {
      cj.w[r] = time_derivative(vj.w[r], m);
      cj.v[r] = time_derivative(vj.v[r], m);
    }
    v[b] = let_motion(let, sp::sum(sp::to_child(t.pose, v[t.parent]), vj));
    a[b] = let_motion(let,
                      sp::sum(sp::sum(sp::to_child(t.pose, a[t.parent]), cj), sp::cross(v[b], vj)));
    if (t.massless) continue;
    const sp::Force momentum = let_force(let, sp::apply(t.inertia, v[b]));
    f[b] = let_force(let, sp::sum(sp::apply(t.inertia, a[b]), sp::cross(v[b], momentum)));
    out.kinetic_energy += sp::dot(v[b], momentum) / 2;
  }
  out.bias.assign(n, ex(0));
  for (size_t b = nb - 1; b >= 1; --b) {
    const TreeBody& t = body_frames[b];
    for (const auto& [i, col] : t.s) out.bias[i] = sp::dot(col, f[b]);
    if (t.parent != 0)
      f[t.parent] = let_force(let, sp::sum(f[t.parent], sp::to_parent(t.pose, f[b])));
  }
  // springs and elastic cables: their potential is not in the tree pass
  const ex elastic = m.potential - m.gravity_potential;
  if (!elastic.is_zero())
    for (size_t i = 0; i < n; ++i) out.bias[i] += differentiate(elastic, m.q[i]);
  return out;
}

}  // namespace sinew
