// The tree of bodies as the recursions see it (recursive_dynamics.h): joint poses, joint
// columns, body inertias about their origins; and the composite inertias that the CRBA and
// the gravity recursion share.
#include <algorithm>

#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"
#include "compiler/model/recursive_dynamics.h"
#include "compiler/model/rotation.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;
namespace sp = spatial;

namespace {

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

// Planar trees for M and G in world-aligned frames: the axes of the world, the origin at each
// body's frame origin. A step from child to parent is then a translation only, so the
// forces of the CRBA columns and the composite first moments are carried up without a 2x2
// rotation per step, and gravity is the same vector in every frame. What rotates is each
// body's own data, once: its absolute rotation (one complex multiplication per joint), its
// joint offset, joint axes and first moment. (Pinocchio's CRBA works in world axes too.)
// Used from kAlignedDepth bodies between the ground and the deepest leaf on (measured in
// composite_inertias).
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

}  // namespace

void keep_planar_part(sp::Inertia& in) {
  const ex izz = in.I(2, 2);
  in.I = matrix(3, 3);
  in.I(2, 2) = izz;
  in.h[2] = 0;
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

std::vector<TreeBody> rigid_body_tree(const SymbolicModel& m) {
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
    const BodyInertia& bi = m.body_inertia[b];
    matrix i3(3, 3);
    if (planar)
      i3(2, 2) = bi.inertia(0, 0);
    else
      i3 = bi.inertia;
    Vec com(3);
    for (size_t i = 0; i < bi.com.size(); ++i) com[i] = bi.com[i];
    if (planar) com[2] = 0;
    t.inertia = sp::body_inertia(bi.mass, com, i3);
    if (planar) keep_planar_part(t.inertia);
    t.massless = bi.mass.is_zero() && i3.is_zero_matrix();
  }
  return tree;
}

CompositeTree composite_inertias(const SymbolicModel& m, const std::vector<TreeBody>& body_frames,
                                 Let& let) {
  const bool planar = m.mech->dim == 2;
  const size_t nb = body_frames.size();
  CompositeTree ct;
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
  ct.aligned = planar && depth >= kAlignedDepth;
  ct.tree = ct.aligned ? world_aligned(body_frames, let) : body_frames;
  const std::vector<TreeBody>& tree = ct.tree;

  // the joint offsets once per joint as temporaries: every column that passes a joint
  // multiplies by them (in world-aligned frames they are the rotated offsets)
  ct.pose.resize(nb);
  for (size_t b = 1; b < nb; ++b) ct.pose[b] = {tree[b].pose.R, let(tree[b].pose.p)};

  // Composite inertias, leaves first (bodies are sorted parents first).
  // In world-aligned frames, p_b . h_b (joint offset . composite first moment) is one
  // temporary: the composite update adds 2 p.h, and the first CRBA step of a revolute
  // column at b adds p.h to its moment (crba.cpp). Bound explicitly, because the lowering
  // does not reassociate sums to find it (that would depend on GiNaC's term order).
  ct.composite.resize(nb);
  ct.offset_dot_h.resize(nb);
  for (size_t b = 1; b < nb; ++b) ct.composite[b] = let_inertia(let, tree[b].inertia);
  for (size_t b = nb - 1; b >= 1; --b) {
    const int p = tree[b].parent;
    if (p == 0) continue;
    if (ct.aligned) ct.offset_dot_h[b] = let(sp::dot(ct.pose[b].p, ct.composite[b].h));
    sp::Inertia moved = ct.aligned
                            ? sp::translate_to_parent(tree[b].pose.p, ct.pose[b].p, tree[b].offset2,
                                                      ct.offset_dot_h[b], ct.composite[b])
                            : sp::to_parent(tree[b].pose, ct.composite[b]);
    if (planar) keep_planar_part(moved);
    ct.composite[p] = let_inertia(let, sp::sum(ct.composite[p], moved));
  }
  return ct;
}

}  // namespace sinew
