// Recursive dynamics of a tree (docs/dynamics.md, "Recursive derivation"), one algorithm per
// file as in the rigid-body libraries (Pinocchio's crba.hxx, rnea.hxx):
//   rigid_body_tree.cpp    the tree in the form the recursions need, and composite inertias
//   crba.cpp               M by the composite-rigid-body algorithm
//   recursive_gravity.cpp  G from the composite first moments
//   rnea.cpp               h (and T) by recursive Newton-Euler with qdd = 0
//   coriolis.cpp           C = 1/2 dh/dqd, differentiated through the recursion (Let::diff)
// Featherstone, Rigid Body Dynamics Algorithms (2008), ch. 5-6, in body coordinates: every
// quantity of body b is expressed in b's frame, at b's origin. Planar M and G are the
// exception: they use world-aligned frames (rigid_body_tree.cpp).
//
// Why not the Lagrangian (derive_dynamics.cpp): M from Jacobians of expanded world positions
// costs O(n^3) terms for a chain and h by differentiating T again O(n^4); here M costs
// O(n^2) and h O(n). Every intermediate is a Let temporary (KernelSet::temporaries), so
// expressions stay small and the results must not be differentiated with GiNaC. The
// Lagrangian route stays as the independent check (tests compare both).
//
// The derivation calls these through DeriveContext (derive_context.h), which computes each
// once per model and only when a requested kernel needs it.
#pragma once

#include <utility>
#include <vector>

#include "compiler/model/let.h"
#include "compiler/model/spatial.h"
#include "compiler/model/symbolic_model.h"

namespace sinew {

// One body of the tree in the form the recursions need.
struct TreeBody {
  int parent = 0;
  spatial::Pose pose;                              // in the parent's frame
  std::vector<std::pair<int, spatial::Motion>> s;  // joint columns: coordinate, motion (body frame)
  std::vector<Vec> dp;                             // per column: d pose.p / dq (parent axes)
  GiNaC::ex offset2 = 0;                           // |pose.p|^2
  spatial::Inertia inertia;                        // about the body origin, body frame
  bool massless = true;
};

// The bodies in body frames, parents first (entry 0: the ground). No temporaries.
std::vector<TreeBody> rigid_body_tree(const SymbolicModel& m);

// The composite inertias, and the frames M and G are computed in: world-aligned for planar
// trees at least kAlignedDepth deep, else the body frames.
struct CompositeTree {
  bool aligned = false;
  std::vector<TreeBody> tree;               // in the frames below
  std::vector<spatial::Pose> pose;          // joint offsets, let-bound once per joint
  std::vector<spatial::Inertia> composite;  // of the subtree beyond each joint
  std::vector<GiNaC::ex> offset_dot_h;      // aligned: p_b . h_b, a shared temporary
};
CompositeTree composite_inertias(const SymbolicModel& m, const std::vector<TreeBody>& body_frames,
                                 Let& let);

// Planar models only ever rotate about z: the other rows of the rotational inertia are
// never used, so they are not carried (they would cost temporaries nobody reads).
void keep_planar_part(spatial::Inertia& in);

// Let-bound copies (each non-trivial entry a temporary)
spatial::Inertia let_inertia(Let& let, const spatial::Inertia& in);
spatial::Motion let_motion(Let& let, const spatial::Motion& x);
spatial::Force let_force(Let& let, const spatial::Force& x);

// M(q), n x n, exactly symmetric
GiNaC::matrix crba(const SymbolicModel& m, const CompositeTree& ct, Let& let);

// G(q) = dU_gravity/dq, n entries
std::vector<GiNaC::ex> recursive_gravity(const SymbolicModel& m, const CompositeTree& ct, Let& let);

// h(q, qd) = C qd + dU/dq (springs and elastic cables included) and T(q, qd)
struct RneaResult {
  std::vector<GiNaC::ex> bias;
  GiNaC::ex kinetic_energy;
};
RneaResult rnea(const SymbolicModel& m, const std::vector<TreeBody>& body_frames, Let& let);

// C(q, qd), the Christoffel form (Mdot - 2C skew): 1/2 dh/dqd through the temporaries
GiNaC::matrix coriolis(const SymbolicModel& m, const std::vector<GiNaC::ex>& bias, Let& let);

}  // namespace sinew
