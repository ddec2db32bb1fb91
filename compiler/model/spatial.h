// Spatial vector algebra on GiNaC expressions, for the recursive derivations
// (recursive_dynamics.h). Featherstone's quantities, written out in 3-vectors instead of
// 6x6 matrices so that no multiplication by a structural zero is ever formed:
//   Motion  (w, v): angular velocity and the velocity of the frame origin, frame coordinates
//   Force   (n, f): moment about the frame origin and force, frame coordinates
//   Inertia (m, h, I): mass, first moment m c, and rotational inertia about the frame origin
//   Pose    (R, p): a child frame in its parent's: x_parent = R x_child + p
// Planar models use the same code with z-rotations and zero z components: GiNaC drops the
// products with zero, so the planar kernels carry no 3D overhead.
//
// Every function returns plain expressions; the caller decides which of them become
// temporaries (Let), which is what keeps recursive expressions linear in size.
#pragma once

#include <ginac/ginac.h>

#include "compiler/mechanism/mechanism.h"

namespace sinew::spatial {

struct Motion {
  Vec w{0, 0, 0}, v{0, 0, 0};
};
struct Force {
  Vec n{0, 0, 0}, f{0, 0, 0};
};
struct Inertia {
  GiNaC::ex m = 0;
  Vec h{0, 0, 0};
  GiNaC::matrix I = GiNaC::matrix(3, 3);  // about the frame origin, symmetric
};
struct Pose {
  GiNaC::matrix R = GiNaC::matrix(3, 3);
  Vec p{0, 0, 0};
};

Vec cross(const Vec& a, const Vec& b);
GiNaC::ex dot(const Vec& a, const Vec& b);

// Body inertia about its frame origin from mass, CoM and the inertia about the CoM (frame
// axes): I_O = I_c + m (|c|^2 1 - c c^T).
Inertia body_inertia(const GiNaC::ex& mass, const Vec& com, const GiNaC::matrix& inertia_com);

// A parent-frame motion seen in the child frame: (R^T w, R^T (v + w x p)).
Motion to_child(const Pose& x, const Motion& parent);
// A child-frame force seen in the parent frame: (R n + p x R f, R f).
Force to_parent(const Pose& x, const Force& child);
// A child-frame inertia about the parent origin in parent axes:
// m, R h + m p, R I R^T + m (|p|^2 1 - p p^T) + 2 (p . R h) 1 - R h p^T - p (R h)^T.
Inertia to_parent(const Pose& x, const Inertia& child);
// The same for a pure translation (R = 1), with |p|^2 given: when p is an offset rotated
// into other axes, its length is known from the unrotated components (GiNaC cannot see
// c^2 + s^2 = 1 through Let temporaries). p_moment is the same offset in another form (a
// temporary) for the rotational-inertia terms, so that their products p_i h_j can be the
// ones the CRBA's force steps compute; p is used for the first moment. pm_h = p_moment . h
// of the child (a temporary the caller shares with the CRBA step of the child's column).
Inertia translate_to_parent(const Vec& p, const Vec& p_moment, const GiNaC::ex& p2,
                            const GiNaC::ex& pm_h, const Inertia& child);

Inertia sum(const Inertia& a, const Inertia& b);
Motion sum(const Motion& a, const Motion& b);
Force sum(const Force& a, const Force& b);

// Momentum of a motion: (I w + h x v, m v + w x h).
Force apply(const Inertia& in, const Motion& m);
// Spatial cross products: a x b (motion) and a x* f (force).
Motion cross(const Motion& a, const Motion& b);
Force cross(const Motion& a, const Force& f);
// Power of a force on a motion: w . n + v . f.
GiNaC::ex dot(const Motion& m, const Force& f);

}  // namespace sinew::spatial
