// Tree kinematics, planar and spatial. Positions are built from relative joint transforms,
// never by rotating world vectors back, so an expression between two bodies contains only
// the joint coordinates between them (q4, not q1+q2+q3+q4 - (q1+q2+q3)). That keeps cable
// geometry and loop constraints short and lets CSE share sin/cos across kernels.
//
// Joint transforms (body frame in its parent's frame; `at` and `axis` in the parent frame):
//   revolute        origin at, rotation by offset + q about axis (planar: sign of axis z)
//   prismatic       origin at + (offset + q) axis, no rotation
//   fixed           origin at, rotation by offset about axis (planar: z)
//   (spatial revolute, prismatic, fixed: times the rest orientation Joint::rotation)
//   planar_floating origin at + (x, y), rotation by offset + theta
//   free            origin at + (x, y, z), rotation Rz(yaw) Ry(pitch) Rx(roll)
#include "compiler/model/kinematics.h"

#include <algorithm>
#include <cmath>

#include "compiler/model/differentiate.h"
#include "compiler/model/rotation.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

Vec rotate(const ex& angle, const Vec& v) {
  if (angle.is_zero()) return v;
  const ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

Vec add(const Vec& a, const Vec& b) {
  Vec r(a.size());
  for (size_t i = 0; i < a.size(); ++i) r[i] = a[i] + b[i];
  return r;
}
Vec sub(const Vec& a, const Vec& b) {
  Vec r(a.size());
  for (size_t i = 0; i < a.size(); ++i) r[i] = a[i] - b[i];
  return r;
}
Vec scale(const ex& k, const Vec& a) {
  Vec r(a.size());
  for (size_t i = 0; i < a.size(); ++i) r[i] = k * a[i];
  return r;
}
ex dot(const Vec& a, const Vec& b) {
  ex s = a[0] * b[0];
  for (size_t i = 1; i < a.size(); ++i) s += a[i] * b[i];
  return s;
}
ex cross(const Vec& a, const Vec& b) { return a[0] * b[1] - a[1] * b[0]; }

ex simplify_trig(const ex& e) {
  const GiNaC::wildcard x(0);
  const ex rule = GiNaC::pow(GiNaC::sin(x), 2) == 1 - GiNaC::pow(GiNaC::cos(x), 2);
  return e.expand().subs(rule, GiNaC::subs_options::algebraic).expand();
}

namespace {

Vec folded(const SymbolicModel& m, const Vec& v, size_t n) {
  Vec r(n);
  for (size_t i = 0; i < n; ++i) r[i] = v[i].subs(m.fold);
  return r;
}

bool is_identity(const matrix& r) {
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned j = 0; j < 3; ++j)
      if (!(r(i, j) - (i == j ? 1 : 0)).is_zero()) return false;
  return true;
}

// Spatial: the joint's fixed orientation at q = 0 (Joint::rotation), folded
matrix rest_rotation(const SymbolicModel& m, const Joint& j) {
  return GiNaC::ex_to<matrix>(j.rotation.subs(m.fold));
}

// Spatial: rotation of `body`'s frame relative to its parent's: the joint motion (in the
// parent frame) times the rest orientation.
matrix joint_rotation(const SymbolicModel& m, int body) {
  const Joint& j = m.mech->bodies[body].joint;
  const ex offset = j.offset.subs(m.fold);
  matrix motion;
  switch (j.type) {
    case JointType::Revolute:
      motion = axis_angle(folded(m, j.axis, 3), offset + m.q[j.coord]);
      break;
    case JointType::Fixed:
      motion = axis_angle(folded(m, j.axis, 3), offset);
      break;
    case JointType::Prismatic:
      motion = identity3();
      break;
    case JointType::Free:  // no rest orientation: the Euler angles are the orientation
      return elementary_rotation(2, m.q[j.coord + 3])
          .mul(elementary_rotation(1, m.q[j.coord + 4]))
          .mul(elementary_rotation(0, m.q[j.coord + 5]));
    case JointType::PlanarFloating:
      throw UserError(j.loc, "joint '" + j.name + "'",
                      "planar_floating joints exist only in planar models",
                      "use a free joint in a spatial model");
  }
  const matrix rest = rest_rotation(m, j);
  return is_identity(rest) ? motion : motion.mul(rest);
}

std::vector<int> ancestors(const Mechanism& mech, int body) {
  std::vector<int> chain;
  for (int b = body;; b = mech.bodies[b].joint.parent) {
    chain.push_back(b);
    if (b == 0) break;
  }
  return chain;
}

// Point p of `body` in the frame of its ancestor `up`, and the orientation of `body`
// relative to `up`: *angle (planar) or *rot (spatial), when not null.
Vec lift(const SymbolicModel& m, int body, Vec p, int up, ex* angle, matrix* rot) {
  const bool planar = m.mech->dim == 2;
  ex a = 0;
  matrix r = planar ? matrix(1, 1) : identity3();
  bool first = true;
  for (int b = body; b != up; b = m.mech->bodies[b].joint.parent) {
    if (planar) {
      const ex rel = relative_angle(m, b);
      p = add(joint_origin(m, b), rotate(rel, p));
      a += rel;
    } else {
      const matrix& rel = m.joint_rotation[b];
      p = add(joint_origin(m, b), mul(rel, p));
      r = first ? rel : rel.mul(r);
    }
    first = false;
  }
  if (angle) *angle = a;
  if (rot) *rot = r;
  return p;
}

}  // namespace

// Origin of `body` in its parent's frame, m.
Vec joint_origin(const SymbolicModel& m, int body) {
  const Joint& j = m.mech->bodies[body].joint;
  const size_t dim = static_cast<size_t>(m.mech->dim);
  Vec o = folded(m, j.at, dim);
  if (j.type == JointType::Prismatic) {
    const ex offset = j.offset.subs(m.fold);
    o = add(o, scale(offset + m.q[j.coord], folded(m, j.axis, dim)));
  } else if (j.type == JointType::PlanarFloating || j.type == JointType::Free) {
    for (size_t i = 0; i < dim; ++i) o[i] += m.q[j.coord + i];
  }
  return o;
}

// Spatial angular velocity Jacobian of a joint alone, in the body's own frame, 3 x n:
// omega_body = vee(R^T dR/dt) with R the joint rotation. A revolute axis is fixed under its
// rotation, so with R = Rot(axis, .) R0 it is R0^T axis in the body frame; for
// R = Rz(yaw) Ry(pitch) Rx(roll) the rates turn about Rx^T Ry^T z, Rx^T y, x.
matrix joint_omega_jacobian(const SymbolicModel& m, int body) {
  const Joint& j = m.mech->bodies[body].joint;
  matrix jw(3, m.q.size());
  auto set = [&](int col, const Vec& v) {
    for (unsigned i = 0; i < 3; ++i) jw(i, col) = v[i];
  };
  if (j.type == JointType::Revolute) {
    const matrix rest = rest_rotation(m, j);
    const Vec axis = folded(m, j.axis, 3);
    set(j.coord, is_identity(rest) ? axis : mul_transposed(rest, axis));
  } else if (j.type == JointType::Free) {
    const matrix ry = elementary_rotation(1, m.q[j.coord + 4]);
    const matrix rx = elementary_rotation(0, m.q[j.coord + 5]);
    set(j.coord + 3, mul_transposed(rx, mul_transposed(ry, {0, 0, 1})));
    set(j.coord + 4, mul_transposed(rx, {0, 1, 0}));
    set(j.coord + 5, {1, 0, 0});
  }
  return jw;
}

ex relative_angle(const SymbolicModel& m, int body) {
  const Joint& j = m.mech->bodies[body].joint;
  ex a = j.type == JointType::Prismatic ? ex(0) : j.offset.subs(m.fold);
  if (j.type == JointType::Revolute) {
    const ex sign = j.axis.size() == 3 ? j.axis[2].subs(m.fold) : ex(1);
    a += sign * m.q[j.coord];
  } else if (j.type == JointType::PlanarFloating) {
    a += m.q[j.coord + 2];
  }
  return a;
}

int common_ancestor(const Mechanism& mech, int a, int b) {
  const std::vector<int> up_a = ancestors(mech, a);
  const std::vector<int> up_b = ancestors(mech, b);
  for (int x : up_a)
    if (std::find(up_b.begin(), up_b.end(), x) != up_b.end()) return x;
  return 0;
}

Vec point_in_frame(const SymbolicModel& m, int body, const Vec& at, int frame) {
  const int common = common_ancestor(*m.mech, body, frame);
  const Vec local = folded(m, at, static_cast<size_t>(m.mech->dim));
  const Vec p = lift(m, body, local, common, nullptr, nullptr);
  if (frame == common) return p;
  ex frame_angle;
  matrix frame_rot;
  const Vec o = lift(m, frame, Vec(local.size(), ex(0)), common, &frame_angle, &frame_rot);
  if (m.mech->dim == 2) return rotate(-frame_angle, sub(p, o));
  return mul_transposed(frame_rot, sub(p, o));
}

ex angle_in_frame(const SymbolicModel& m, int body, int frame) {
  const int common = common_ancestor(*m.mech, body, frame);
  ex a, b;
  lift(m, body, {0, 0}, common, &a, nullptr);
  lift(m, frame, {0, 0}, common, &b, nullptr);
  return a - b;
}

matrix rotation_in_frame(const SymbolicModel& m, int body, int frame) {
  const int common = common_ancestor(*m.mech, body, frame);
  matrix a, b;
  lift(m, body, {0, 0, 0}, common, nullptr, &a);
  if (frame == common) return a;
  lift(m, frame, {0, 0, 0}, common, nullptr, &b);
  return mul_transposed(b, a);
}

void build_kinematics(SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  const bool planar = mech.dim == 2;
  const size_t nb = mech.bodies.size(), n = m.q.size();
  const Vec zero(static_cast<size_t>(mech.dim), ex(0));
  m.body_origin.assign(nb, zero);
  m.body_com.assign(nb, zero);
  if (planar) {
    m.body_angle.assign(nb, ex(0));
    m.omega_jacobian.assign(nb, matrix(1, n));
  } else {
    m.joint_rotation.assign(nb, identity3());
    m.body_rotation.assign(nb, identity3());
    m.omega_jacobian.assign(nb, matrix(3, n));
  }
  for (size_t b = 1; b < nb; ++b) {
    const int id = static_cast<int>(b);
    const int parent = mech.bodies[b].joint.parent;
    SINEW_ASSERT(parent < id, "bodies must be topologically sorted");
    if (planar) {
      m.body_angle[b] = m.body_angle[parent] + relative_angle(m, id);
      for (size_t j = 0; j < n; ++j)
        m.omega_jacobian[b](0, j) = differentiate(m.body_angle[b], m.q[j]);
    } else {
      m.joint_rotation[b] = joint_rotation(m, id);
      m.body_rotation[b] =
          parent == 0 ? m.joint_rotation[b] : m.body_rotation[parent].mul(m.joint_rotation[b]);
      // omega_b = R_rel^T omega_parent + omega of the joint, all in body frames
      m.omega_jacobian[b] = mul_transposed(m.joint_rotation[b], m.omega_jacobian[parent])
                                .add(joint_omega_jacobian(m, id));
    }
    m.body_origin[b] = point_in_frame(m, id, zero, 0);
    m.body_com[b] = point_in_frame(m, id, mech.bodies[b].com, 0);
  }
  for (const Point& pt : mech.points) m.point_world.push_back(point_in_frame(m, pt.body, pt.at, 0));
  for (const Pulley& pl : mech.pulleys)
    m.pulley_world.push_back(point_in_frame(m, pl.body, pl.center, 0));
}

double at_reference(const SymbolicModel& m, const GiNaC::ex& e, const std::string& element) {
  GiNaC::exmap values;
  for (size_t i = 0; i < m.q.size(); ++i)
    values[m.q[i]] = i < m.mech->reference_q.size() ? m.mech->reference_q[i] : 0.0;
  for (size_t i = 0; i < m.p.size(); ++i) values[m.p[i]] = m.p_defaults[i];
  const GiNaC::ex v = GiNaC::evalf(e.subs(values));
  if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real())
    throw UserError(m.mech->loc, element,
                    "value at the reference configuration is not a real number",
                    "check reference_q and the parameter values");
  const double d = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
  if (!std::isfinite(d))
    throw UserError(m.mech->loc, element, "value at the reference configuration is not finite",
                    "check reference_q and the parameter values");
  return d;
}

}  // namespace sinew
