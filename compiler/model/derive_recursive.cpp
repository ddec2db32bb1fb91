// Recursive dynamics (docs/dynamics.md, "Recursive derivation"): the mass matrix by the
// composite-rigid-body algorithm, gravity from composite first moments, the bias by the
// recursive Newton-Euler algorithm with qdd = 0, the kinetic energy from the recursive
// body velocities, and the Coriolis matrix as 1/2 dh/dqd differentiated through the
// recursion (Let::diff). Featherstone, Rigid Body Dynamics Algorithms (2008), ch. 5-6, in
// body coordinates: every quantity of body b is expressed in b's frame, at b's origin.
// Planar M and G are the exception: they use world-aligned frames (world_aligned below).
//
// Why not the Lagrangian (derive_dynamics.cpp): M from Jacobians of expanded world positions
// costs O(n^3) terms for a chain and h by differentiating T again O(n^4); here M costs
// O(n^2) and h O(n). Every intermediate is a Let temporary, so expressions stay small.
// The Lagrangian route stays as the independent check (tests compare both).
#include "compiler/model/derive_recursive.h"

#include <algorithm>

#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"
#include "compiler/model/let.h"
#include "compiler/model/rotation.h"
#include "compiler/model/spatial.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;
namespace sp = spatial;

namespace {

// One body of the tree in the form the recursions need.
struct TreeBody {
  int parent = 0;
  sp::Pose pose;                              // in the parent's frame
  std::vector<std::pair<int, sp::Motion>> s;  // joint columns: coordinate, motion (body frame)
  std::vector<Vec> dp;                        // per column: d pose.p / dq (parent axes)
  ex offset2 = 0;                             // |pose.p|^2
  sp::Inertia inertia;                        // about the body origin, body frame
  bool massless = true;
};

Vec embed(const Vec& v) { return v.size() == 3 ? v : Vec{v[0], v[1], ex(0)}; }

int joint_coordinate_count(JointType type) {
  switch (type) {
    case JointType::Revolute:
    case JointType::Prismatic:
      return 1;
    case JointType::PlanarFloating:
      return 3;
    case JointType::Free:
      return 6;
    case JointType::Fixed:
      return 0;
  }
  return 0;
}

// Planar models only ever rotate about z: the other rows of the rotational inertia are
// never used, so they are not carried (they would cost temporaries nobody reads).
void keep_planar_part(sp::Inertia& in) {
  const ex izz = in.I(2, 2);
  in.I = matrix(3, 3);
  in.I(2, 2) = izz;
  in.h[2] = 0;
}

std::vector<TreeBody> tree_of(const SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  const bool planar = mech.dim == 2;
  std::vector<TreeBody> tree(mech.bodies.size());
  for (size_t b = 1; b < mech.bodies.size(); ++b) {
    const int id = static_cast<int>(b);
    const Body& body = mech.bodies[b];
    TreeBody& t = tree[b];
    t.parent = body.joint.parent;
    t.pose.p = embed(joint_origin(m, id));
    ex angle;
    if (planar) {
      angle = relative_angle(m, id);
      t.pose.R = elementary_rotation(2, angle);
    } else {
      t.pose.R = m.joint_rotation[b];
    }
    const matrix jw = planar ? matrix() : joint_omega_jacobian(m, id);
    const int count = joint_coordinate_count(body.joint.type);
    for (int k = 0; k < count; ++k) {
      const int coord = body.joint.coord + k;
      const GiNaC::symbol& q = m.q[coord];
      sp::Motion col;
      col.w = planar ? Vec{0, 0, differentiate(angle, q)}
                     : Vec{jw(0, coord), jw(1, coord), jw(2, coord)};
      Vec dp(3);
      for (unsigned i = 0; i < 3; ++i) dp[i] = differentiate(t.pose.p[i], q);
      col.v = mul_transposed(t.pose.R, dp);
      t.s.emplace_back(coord, col);
      t.dp.push_back(dp);
    }
    t.offset2 = sp::dot(t.pose.p, t.pose.p);
    const ex mass = body.mass.subs(m.fold);
    const matrix ic = GiNaC::ex_to<matrix>(body.inertia.subs(m.fold));
    matrix i3(3, 3);
    if (planar)
      i3(2, 2) = ic(0, 0);
    else
      i3 = ic;
    Vec com(3);
    for (size_t i = 0; i < body.com.size(); ++i) com[i] = body.com[i].subs(m.fold);
    if (planar) com[2] = 0;
    t.inertia = sp::body_inertia(mass, com, i3);
    if (planar) keep_planar_part(t.inertia);
    t.massless = mass.is_zero() && i3.is_zero_matrix();
  }
  return tree;
}

// Planar trees for M and G in world-aligned frames: the axes of the world, the origin at each
// body's frame origin. A step from child to parent is then a translation only, so the
// forces of the CRBA columns and the composite first moments are carried up without a 2x2
// rotation per step, and gravity is the same vector in every frame. What rotates is each
// body's own data, once: its absolute rotation (one complex multiplication per joint), its
// joint offset, joint axes and first moment. (Pinocchio's CRBA works in world axes too.)
// Used from kAlignedDepth bodies between the ground and the deepest leaf on (measured in
// derive_recursive_dynamics).
constexpr int kAlignedDepth = 4;

std::vector<TreeBody> world_aligned(const std::vector<TreeBody>& tree, Let& let) {
  std::vector<TreeBody> out(tree.size());
  std::vector<matrix> absolute(tree.size(), identity3());
  for (size_t b = 1; b < tree.size(); ++b) {
    const TreeBody& t = tree[b];
    const matrix& up = absolute[t.parent];
    // a z-rotation (c, -s; s, c): let-bound once, its negation shared
    const matrix r = up.mul(t.pose.R);
    const ex c = let(r(0, 0)), sn = let(r(1, 0));
    absolute[b] = identity3();
    absolute[b](0, 0) = absolute[b](1, 1) = c;
    absolute[b](1, 0) = sn;
    absolute[b](0, 1) = -sn;
    TreeBody& a = out[b];
    a.parent = t.parent;
    a.pose.R = identity3();
    a.pose.p = mul(up, t.pose.p);  // not let-bound: composites factor by the rotation
    a.offset2 = t.offset2;
    for (size_t k = 0; k < t.s.size(); ++k) {
      sp::Motion col;
      col.w = t.s[k].second.w;  // about z: the same in every planar frame
      col.v = let(mul(up, t.dp[k]));
      a.s.emplace_back(t.s[k].first, col);
    }
    a.inertia = t.inertia;
    a.inertia.h = mul(absolute[b], t.inertia.h);  // m and I_zz do not change
    a.massless = t.massless;
  }
  return out;
}

sp::Inertia let_inertia(Let& let, const sp::Inertia& in) {
  sp::Inertia out;
  out.m = let(in.m);
  out.h = let(in.h);
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = i; j < 3; ++j) out.I(i, j) = out.I(j, i) = let(in.I(i, j));
  return out;
}
sp::Motion let_motion(Let& let, const sp::Motion& x) { return {let(x.w), let(x.v)}; }
sp::Force let_force(Let& let, const sp::Force& x) { return {let(x.n), let(x.f)}; }

}  // namespace

RecursiveDynamics derive_recursive_dynamics(const SymbolicModel& m, KernelSet& ks, bool coriolis) {
  const Mechanism& mech = *m.mech;
  const bool planar = mech.dim == 2;
  const size_t nb = mech.bodies.size(), n = m.q.size();
  const std::vector<TreeBody> body_frames = tree_of(m);
  Let let(ks);
  RecursiveDynamics out;
  // M and G of planar trees at least kAlignedDepth deep in world-aligned frames, the rest in
  // body frames. The aligned frames cost an absolute rotation per body and save a rotation
  // per CRBA step, so they win with depth. Per-call ops of M + G of the symbolic n-link
  // chain, body / aligned: n = 3: 47 / 51, 4: 83 / 79, 5: 126 / 114, 7: 239 / 200,
  // 9: 391 / 302, 15: 1030 / 714; the four-bar biped (legs 4-5 deep): M 385 / 352, G 200 / 155.
  int depth = 0;
  {
    std::vector<int> d(nb, 0);
    for (size_t b = 1; b < nb; ++b) depth = std::max(depth, d[b] = d[body_frames[b].parent] + 1);
  }
  const bool aligned = planar && depth >= kAlignedDepth;
  const std::vector<TreeBody> tree = aligned ? world_aligned(body_frames, let) : body_frames;

  // the joint offsets once per joint as temporaries: every column that passes a joint
  // multiplies by them (in world-aligned frames they are the rotated offsets)
  std::vector<sp::Pose> crba_pose(nb);
  for (size_t b = 1; b < nb; ++b) crba_pose[b] = {tree[b].pose.R, let(tree[b].pose.p)};

  // Composite inertias, leaves first (bodies are sorted parents first).
  // In world-aligned frames, p_b . h_b (joint offset . composite first moment) is one
  // temporary: the composite update adds 2 p.h, and the first CRBA step of a revolute
  // column at b adds p.h to its moment (below). Bound explicitly, because the lowering does
  // not reassociate sums to find it (that would depend on GiNaC's term order).
  std::vector<sp::Inertia> composite(nb);
  std::vector<ex> offset_dot_h(nb);
  for (size_t b = 1; b < nb; ++b) composite[b] = let_inertia(let, tree[b].inertia);
  for (size_t b = nb - 1; b >= 1; --b) {
    const int p = tree[b].parent;
    if (p == 0) continue;
    if (aligned) offset_dot_h[b] = let(sp::dot(crba_pose[b].p, composite[b].h));
    sp::Inertia moved =
        aligned ? sp::translate_to_parent(tree[b].pose.p, crba_pose[b].p, tree[b].offset2,
                                          offset_dot_h[b], composite[b])
               : sp::to_parent(tree[b].pose, composite[b]);
    if (planar) keep_planar_part(moved);
    composite[p] = let_inertia(let, sp::sum(composite[p], moved));
  }

  // CRBA: column i of M is the force that the composite body beyond joint i needs for a
  // unit rate of coordinate i, carried up the tree and projected on each joint it passes.
  out.mass_matrix = matrix(n, n);
  for (size_t b = 1; b < nb; ++b)
    for (size_t k = 0; k < tree[b].s.size(); ++k) {
      const auto& [i, col] = tree[b].s[k];
      sp::Force f = let_force(let, sp::apply(composite[b], col));
      for (size_t k2 = k; k2 < tree[b].s.size(); ++k2) {
        const auto& [i2, col2] = tree[b].s[k2];
        out.mass_matrix(i2, i) = out.mass_matrix(i, i2) = sp::dot(col2, f);
      }
      // a rotation about +-z through the body's origin: f = (I w, w x h), and its moment
      // about the parent's origin gains p x (w x h) = +-p.h, the shared temporary
      const bool about_z = aligned && col.v[0].is_zero() && col.v[1].is_zero() &&
                           col.v[2].is_zero() && col.w[0].is_zero() && col.w[1].is_zero() &&
                           (col.w[2] == 1 || col.w[2] == -1);
      for (int a = static_cast<int>(b); tree[a].parent != 0;) {
        if (a == static_cast<int>(b) && about_z) {
          f.n[2] = let(f.n[2] + col.w[2] * offset_dot_h[b]);
        } else {
          f = let_force(let, sp::to_parent(crba_pose[a], f));
        }
        a = tree[a].parent;
        for (const auto& [i2, col2] : tree[a].s)
          out.mass_matrix(i2, i) = out.mass_matrix(i, i2) = sp::dot(col2, f);
      }
    }

  // Gravity: the subtree beyond joint i weighs m_c g at its centre, so its wrench about
  // the joint's frame origin is (h_c x g, m_c g) in that frame.
  Vec g(3, ex(0));
  for (size_t i = 0; i < mech.gravity.size(); ++i) g[i] = mech.gravity[i].subs(m.fold);
  std::vector<Vec> gravity_in(nb);
  gravity_in[0] = g;
  out.gravity.assign(n, ex(0));
  for (size_t b = 1; b < nb; ++b) {
    gravity_in[b] = let(mul_transposed(tree[b].pose.R, gravity_in[tree[b].parent]));
    const sp::Force w{sp::cross(composite[b].h, gravity_in[b]),
                      {composite[b].m * gravity_in[b][0], composite[b].m * gravity_in[b][1],
                       composite[b].m * gravity_in[b][2]}};
    for (const auto& [i, col] : tree[b].s) out.gravity[i] = -sp::dot(col, w);
  }

  // RNEA with qdd = 0. The base accelerates against gravity, so the gravity forces come out
  // of the same pass; the joint's own velocity product is the apparent derivative of S qd.
  std::vector<sp::Motion> v(nb), a(nb);
  std::vector<sp::Force> f(nb);
  a[0].v = {-g[0], -g[1], -g[2]};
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

  // h = qd^T Gamma_i qd + dU/dq with Gamma_i symmetric, so dh/dqd = 2 C (Christoffel C).
  out.coriolis = matrix(n, n);
  if (!coriolis) return out;
  std::vector<ex> h_let(n);
  for (size_t i = 0; i < n; ++i) h_let[i] = let(out.bias[i]);
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < n; ++i) out.coriolis(i, j) = let.diff(h_let[i], m.qd[j]) / 2;
  return out;
}

}  // namespace sinew
