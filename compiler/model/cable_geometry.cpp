// General planar belt geometry: a cable is a sequence of circles (pulleys, signed radius)
// and points (attachments, eyelets: radius 0). Between two consecutive elements the cable
// runs along their common tangent; on each pulley it wraps an arc.
//
// Signed radius rho: +r when the cable passes on the pulley's right (turns counter-clockwise
// around the centre), -r on its left. For a segment from element a to element b with
// centre difference D (|D| = d), the tangent direction phi satisfies
//     sin(phi - angle(D)) = (rho_a - rho_b) / d,   tangent length sqrt(d^2 - (rho_a - rho_b)^2)
// (same side: outer tangent |r_a - r_b|; opposite sides: crossed, r_a + r_b), and the wrap on
// pulley k is rho_k (phi_out - phi_in) up to a multiple of 2 pi r_k.
//
// Continuity: angle(D) is written as (world angle of a's body) + psi0 + atan2(D x u0, D . u0)
// with u0 the direction of D in a's frame at the reference configuration, so the atan2 cut
// sits opposite to the reference direction and the length is smooth in q over any motion
// that turns the segment by less than pi relative to a's body. The 2 pi multiple of each
// wrap is fixed once, at the reference configuration, to a wrap angle in [-pi/2, 3pi/2).
#include "compiler/model/cable_geometry.h"

#include <cmath>

#include "compiler/model/kinematics.h"

namespace sinew {

using GiNaC::ex;

namespace {

struct Element {
  int body;
  Vec local;  // centre (pulley) or point (attachment) in the body frame
  ex rho;     // signed radius, 0 for points
  double rho_ref;
  std::string what;  // for messages: "pulley 'knee'" or "attachment 2"
  SourceLoc loc;
};

std::string cable_element(const Cable& c) { return "cable '" + c.name + "'"; }

std::vector<Element> elements_of(const SymbolicModel& m, const Cable& c) {
  std::vector<Element> out;
  int index = 0;
  for (const PathElement& e : c.path) {
    ++index;
    Element el;
    el.loc = e.loc;
    if (e.kind == PathElement::Kind::Attach) {
      el.body = e.body;
      el.local = e.at;
      el.rho = 0;
      el.what = e.point.empty() ? "path element " + std::to_string(index) + " (attachment)"
                                : "attachment at point '" + e.point + "'";
    } else {
      const Pulley& p = m.mech->pulleys[e.pulley];
      el.body = p.body;
      el.local = p.center;
      const ex r = p.radius.subs(m.fold);
      el.rho = e.side == Side::Right ? r : -r;
      el.what = "pulley '" + p.name + "'";
    }
    el.rho_ref = at_reference(m, el.rho, cable_element(c));
    out.push_back(std::move(el));
  }
  return out;
}

bool depends_on_q(const SymbolicModel& m, const ex& e) {
  for (const auto& s : m.q)
    if (e.has(s)) return true;
  return false;
}

struct Placement {
  int body;
  Vec local;
};

bool same_point(const SymbolicModel& m, const Vec& u, const Vec& v) {
  return (u[0] - v[0]).subs(m.fold).is_zero() && (u[1] - v[1]).subs(m.fold).is_zero();
}

// Every (body, local point) that describes the same material point as (body, local): the
// point itself, and for a point on a revolute joint axis, the same point on the other body
// of that joint.
std::vector<Placement> placements(const SymbolicModel& m, int body, const Vec& local) {
  const Mechanism& mech = *m.mech;
  std::vector<Placement> out = {{body, local}};
  const Joint& own = mech.bodies[body].joint;
  if (body != 0 && own.type == JointType::Revolute && same_point(m, local, {0, 0}))
    out.push_back({own.parent, own.at});
  for (const Body& child : mech.bodies)
    if (child.id != 0 && child.joint.parent == body && child.joint.type == JointType::Revolute &&
        same_point(m, local, child.joint.at))
      out.push_back({child.id, {0, 0}});
  return out;
}

// number of coordinates a planar vector depends on
int q_count(const SymbolicModel& m, const Vec& v) {
  int n = 0;
  for (const auto& s : m.q) n += v[0].has(s) || v[1].has(s);
  return n;
}

}  // namespace

CableGeometry build_cable(const SymbolicModel& m, const Cable& cable) {
  const std::vector<Element> el = elements_of(m, cable);
  const size_t n = el.size();
  SINEW_ASSERT(n >= 2, "cable path with fewer than two elements survived resolve");
  CableGeometry g;

  for (size_t k = 0; k + 1 < n; ++k) {
    const Element& a = el[k];
    const Element& b = el[k + 1];
    // D = centre(b) - centre(a), expressed in whichever body frame needs the fewest joint
    // angles. A centre on a joint axis is fixed in both bodies of that joint, so each end
    // may be placed on either (a pulley at a joint and the next one on the child body: D is
    // constant in the child's frame).
    Vec d_vec;
    int frame = a.body, best = -1;
    for (const Placement& pa : placements(m, a.body, a.local))
      for (const Placement& pb : placements(m, b.body, b.local))
        for (int f : {pa.body, pb.body}) {
          const Vec da = point_in_frame(m, pa.body, pa.local, f);
          const Vec d = sub(point_in_frame(m, pb.body, pb.local, f), da);
          const int cost = q_count(m, d);
          if (best < 0 || cost < best) best = cost, d_vec = d, frame = f;
        }
    const ex d2 = simplify_trig(dot(d_vec, d_vec));
    const ex drho = a.rho - b.rho;
    const double d2_ref = at_reference(m, d2, cable_element(cable));
    const double drho_ref = a.rho_ref - b.rho_ref;
    if (d2_ref <= drho_ref * drho_ref * (1 + 1e-12))
      throw UserError(
          cable.loc, cable_element(cable),
          "no tangent from " + a.what + " to " + b.what +
              " at the reference configuration: the distance " + std::to_string(std::sqrt(d2_ref)) +
              " m is not larger than the radius difference " + std::to_string(std::fabs(drho_ref)) +
              " m (a point inside a pulley, or overlapping pulleys)",
          "move the pulleys or attachment apart, change a winding side, or set "
          "reference_q to a configuration where the cable is feasible");

    // direction of D in a's frame: psi0 + atan2(u0 x D, u0 . D), exact for any u0
    const double dx = at_reference(m, d_vec[0]), dy = at_reference(m, d_vec[1]);
    const double psi0 = std::atan2(dy, dx);
    const double norm = std::hypot(dx, dy);
    const Vec u0 = {dx / norm, dy / norm};
    ex local_angle = psi0;
    if (depends_on_q(m, d_vec[0]) || depends_on_q(m, d_vec[1]))
      local_angle += GiNaC::atan2(cross(u0, d_vec), dot(u0, d_vec));

    CableSegment s;
    s.direction = m.body_angle[frame] + local_angle + GiNaC::asin(drho / GiNaC::sqrt(d2));
    s.length = GiNaC::sqrt(d2 - drho * drho);
    // tangent points: centre + rho * (u rotated by -90 deg), u = (cos phi, sin phi)
    const Vec normal = {GiNaC::sin(s.direction), -GiNaC::cos(s.direction)};
    const Vec ca = point_in_frame(m, a.body, a.local, 0);
    const Vec cb = point_in_frame(m, b.body, b.local, 0);
    s.start = add(ca, scale(a.rho, normal));
    s.end = add(cb, scale(b.rho, normal));
    g.segments.push_back(std::move(s));
  }

  g.wraps.assign(n, ex(0));
  g.reference_wrap.assign(n, 0.0);
  ex length = 0;
  for (const CableSegment& s : g.segments) length += s.length;
  for (size_t k = 1; k + 1 < n; ++k) {
    if (el[k].rho_ref == 0) continue;  // eyelet: the cable turns on a point, no arc
    const ex turn = g.segments[k].direction - g.segments[k - 1].direction;
    const double sign = el[k].rho_ref > 0 ? 1.0 : -1.0;
    const double wrap_ref = sign * at_reference(m, turn, cable_element(cable));
    const double turns = std::ceil((-M_PI / 2 - wrap_ref) / (2 * M_PI));
    g.reference_wrap[k] = wrap_ref + 2 * M_PI * turns;
    // r * wrap = rho * (turn + sign * 2 pi turns)
    g.wraps[k] = el[k].rho * (turn + GiNaC::numeric(sign * turns) * 2 * GiNaC::Pi);
    length += g.wraps[k];
  }
  g.length = length;
  return g;
}

}  // namespace sinew
