// Planar kinematics on the body tree. Positions are built from relative joint transforms,
// never by rotating world vectors back, so an expression between two bodies contains only
// the joint angles between them (q4, not q1+q2+q3+q4 - (q1+q2+q3)). That keeps cable
// geometry short and lets CSE share sin/cos of the same sums across kernels.
#include "compiler/model/kinematics.h"

#include <algorithm>
#include <cmath>

namespace sinew {

using GiNaC::ex;

Vec rotate(const ex& angle, const Vec& v) {
  if (angle.is_zero()) return v;
  const ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  return {c * v[0] - s * v[1], s * v[0] + c * v[1]};
}

Vec add(const Vec& a, const Vec& b) { return {a[0] + b[0], a[1] + b[1]}; }
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1]}; }
Vec scale(const ex& k, const Vec& a) { return {k * a[0], k * a[1]}; }
ex dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1]; }
ex cross(const Vec& a, const Vec& b) { return a[0] * b[1] - a[1] * b[0]; }

ex simplify_trig(const ex& e) {
  const GiNaC::wildcard x(0);
  const ex rule = GiNaC::pow(GiNaC::sin(x), 2) == 1 - GiNaC::pow(GiNaC::cos(x), 2);
  return e.expand().subs(rule, GiNaC::subs_options::algebraic).expand();
}

// Angle of `body` relative to its parent, rad.
ex relative_angle(const SymbolicModel& m, int body) {
  const Joint& j = m.mech->bodies[body].joint;
  ex a = j.offset.subs(m.fold);
  if (j.type == JointType::Revolute) {
    const ex sign = j.axis.size() == 3 ? j.axis[2].subs(m.fold) : ex(1);
    a += sign * m.q[j.coord];
  }
  return a;
}

// Origin of `body` in its parent's frame, m.
static Vec joint_origin(const SymbolicModel& m, int body) {
  const Joint& j = m.mech->bodies[body].joint;
  Vec o = {j.at[0].subs(m.fold), j.at[1].subs(m.fold)};
  if (j.type == JointType::Prismatic)
    o = add(o, scale(m.q[j.coord], {j.axis[0].subs(m.fold), j.axis[1].subs(m.fold)}));
  return o;
}

static std::vector<int> ancestors(const Mechanism& mech, int body) {
  std::vector<int> chain;
  for (int b = body;; b = mech.bodies[b].joint.parent) {
    chain.push_back(b);
    if (b == 0) break;
  }
  return chain;
}

// Point of `body` (local coords `at`) in the frame of its ancestor `up`, and the angle of
// `body` relative to `up`.
static Vec lift(const SymbolicModel& m, int body, Vec p, int up, ex* angle) {
  ex a = 0;
  for (int b = body; b != up; b = m.mech->bodies[b].joint.parent) {
    const ex rel = relative_angle(m, b);
    p = add(joint_origin(m, b), rotate(rel, p));
    a += rel;
  }
  if (angle) *angle = a;
  return p;
}

Vec point_in_frame(const SymbolicModel& m, int body, const Vec& at, int frame) {
  const std::vector<int> up_body = ancestors(*m.mech, body);
  const std::vector<int> up_frame = ancestors(*m.mech, frame);
  int common = 0;
  for (int b : up_body)
    if (std::find(up_frame.begin(), up_frame.end(), b) != up_frame.end()) {
      common = b;
      break;
    }
  const Vec local = {at[0].subs(m.fold), at[1].subs(m.fold)};
  const Vec p = lift(m, body, local, common, nullptr);
  if (frame == common) return p;
  ex frame_angle;
  const Vec o = lift(m, frame, {0, 0}, common, &frame_angle);
  return rotate(-frame_angle, sub(p, o));
}

void build_kinematics(SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  SINEW_ASSERT(mech.dim == 2, "build_kinematics: planar only");
  m.body_angle.assign(mech.bodies.size(), ex(0));
  m.body_origin.assign(mech.bodies.size(), Vec{0, 0});
  for (size_t b = 1; b < mech.bodies.size(); ++b) {
    const int parent = mech.bodies[b].joint.parent;
    SINEW_ASSERT(parent < static_cast<int>(b), "bodies must be topologically sorted");
    m.body_angle[b] = m.body_angle[parent] + relative_angle(m, static_cast<int>(b));
    m.body_origin[b] = point_in_frame(m, static_cast<int>(b), {0, 0}, 0);
  }
  for (const Point& pt : mech.points) m.point_world.push_back(point_in_frame(m, pt.body, pt.at, 0));
  for (const Pulley& pl : mech.pulleys)
    m.pulley_world.push_back(point_in_frame(m, pl.body, pl.center, 0));
}

}  // namespace sinew

namespace sinew {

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
