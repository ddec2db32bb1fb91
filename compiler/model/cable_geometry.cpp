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
//
// Lift-off (wrap: when_touching): a cable touches a pulley only while its wrap angle is
// positive; otherwise the path runs straight from the element before to the element after.
// With W the when_touching wraps of a cable, every subset S of W touched gives a candidate
// path (the other wraps, always wraps and eyelets stay). Candidate S is the taut path when
// each wrap in S has a positive wrap angle on that path and each wrap not in S would have a
// wrap angle <= 0 if the cable were laid over it between its neighbours on that path (the
// straight segment clears it). The taut path of a cable past discs on prescribed sides is
// unique, so exactly one candidate holds at a feasible configuration; each quantity is the
// sum over S of c_S(q) (the candidate's 0/1 condition, a product of positive_step factors)
// times the candidate's value. Where a wrap angle crosses 0 the two candidates that differ
// in that pulley are the same curve (the tangent points merge, the arc is empty), so the
// length is continuous and, by the envelope argument, its gradient too: C1. The second
// derivative jumps there. CableGeometry::states = sum_S c_S is 1 (a check for tests). A
// when_touching wrap angle is the turn between its segments in [-pi/2, 3pi/2) (no 2 pi
// multiple: a cable that can leave a pulley does not wind up on it), so a cable that wraps
// more than three quarters of a turn needs wrap: always. Kernels are finite where every tangent the candidates use exists: the inactive
// candidates are evaluated too (no branch) and multiplied by 0.
#include "compiler/model/cable_geometry.h"

#include <cmath>
#include <map>
#include <tuple>

#include "compiler/model/kinematics.h"
#include "compiler/model/positive_step.h"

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
      const ex r = m.pulley_radius[e.pulley];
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

namespace {

// Lift-off enumerates 2^|W| candidate paths; beyond this the kernels grow too large to be
// useful (each candidate is a full path with its derivatives).
constexpr size_t kMaxWhenTouching = 6;

class CableBuilder {
 public:
  CableBuilder(const SymbolicModel& m, const Cable& cable)
      : m_(m), cable_(cable), el_(elements_of(m, cable)) {}

  CableGeometry build();

 private:
  bool in_nominal_order(size_t i, size_t j) const { return j == i + 1; }

  // tangent segment from element i to element j (i < j), built once
  const CableSegment& segment(size_t i, size_t j);
  struct Wrap {
    ex angle;       // wrap angle on the pulley, rad
    ex arc;         // r * angle, m
    double at_ref;  // angle at reference_q, rad
  };
  // wrap of element k with the cable arriving from element p and leaving to element n
  const Wrap& wrap(size_t p, size_t k, size_t n);

  const SymbolicModel& m_;
  const Cable& cable_;
  const std::vector<Element> el_;
  std::map<std::pair<size_t, size_t>, CableSegment> segments_;
  std::map<std::tuple<size_t, size_t, size_t>, Wrap> wraps_;
};

const CableSegment& CableBuilder::segment(size_t i, size_t j) {
  const auto key = std::make_pair(i, j);
  auto found = segments_.find(key);
  if (found != segments_.end()) return found->second;
  const SymbolicModel& m = m_;
  const Cable& cable = cable_;
  const Element& a = el_[i];
  const Element& b = el_[j];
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
  if (d2_ref <= drho_ref * drho_ref * (1 + 1e-12)) {
    std::string skipped;
    for (size_t k = i + 1; k < j; ++k) skipped += (skipped.empty() ? "" : ", ") + el_[k].what;
    throw UserError(
        cable.loc, cable_element(cable),
        "no tangent from " + a.what + " to " + b.what +
            (in_nominal_order(i, j) ? "" : " (the path when the cable leaves " + skipped + ")") +
            " at the reference configuration: the distance " + std::to_string(std::sqrt(d2_ref)) +
            " m is not larger than the radius difference " + std::to_string(std::fabs(drho_ref)) +
            " m (a point inside a pulley, or overlapping pulleys)",
        in_nominal_order(i, j)
            ? "move the pulleys or attachment apart, change a winding side, or set "
              "reference_q to a configuration where the cable is feasible"
            : "move the pulleys or attachment apart, or set wrap: always on the wraps "
              "between them");
  }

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
  return segments_.emplace(key, std::move(s)).first->second;
}

const CableBuilder::Wrap& CableBuilder::wrap(size_t p, size_t k, size_t n) {
  const auto key = std::make_tuple(p, k, n);
  auto found = wraps_.find(key);
  if (found != wraps_.end()) return found->second;
  const ex turn = segment(k, n).direction - segment(p, k).direction;
  const double sign = el_[k].rho_ref > 0 ? 1.0 : -1.0;
  const double wrap_ref = sign * at_reference(m_, turn, cable_element(cable_));
  const double turns = std::ceil((-M_PI / 2 - wrap_ref) / (2 * M_PI));
  Wrap w;
  w.at_ref = wrap_ref + 2 * M_PI * turns;
  if (cable_.path[k].wrap == WrapMode::Always) {
    // r * wrap = rho * (turn + sign * 2 pi turns): the cable may wind any number of turns
    w.arc = el_[k].rho * (turn + GiNaC::numeric(sign * turns) * 2 * GiNaC::Pi);
    w.angle = GiNaC::numeric(sign) * turn + GiNaC::numeric(turns) * 2 * GiNaC::Pi;
  } else {
    // A cable that can leave the pulley cannot wind up on it: its wrap angle is the turn
    // between the two segments taken into [-pi/2, 3pi/2), phi = sign * turn mod 2 pi,
    // written pi/2 + atan2(-cos phi, sin phi). So a finger turned by a full revolution is
    // where it started, and the cuts of the segment directions cancel.
    const ex phi = GiNaC::numeric(sign) * turn;
    w.angle = GiNaC::Pi / 2 + GiNaC::atan2(-GiNaC::cos(phi), GiNaC::sin(phi));
    w.arc = GiNaC::numeric(sign) * el_[k].rho * w.angle;
  }
  return wraps_.emplace(key, std::move(w)).first->second;
}

CableGeometry CableBuilder::build() {
  const size_t n = el_.size();
  SINEW_ASSERT(n >= 2, "cable path with fewer than two elements survived resolve");
  CableGeometry g;
  g.wraps.assign(n, ex(0));
  g.wrap_angles.assign(n, ex(0));
  g.reference_wrap.assign(n, 0.0);

  std::vector<size_t> free;  // when_touching wraps
  for (size_t k = 1; k + 1 < n; ++k)
    if (cable_.path[k].kind == PathElement::Kind::Wrap &&
        cable_.path[k].wrap == WrapMode::WhenTouching)
      free.push_back(k);
  if (free.size() > kMaxWhenTouching)
    throw UserError(cable_.loc, cable_element(cable_),
                    "more than " + std::to_string(kMaxWhenTouching) +
                        " wraps that may leave their pulleys (wrap: when_touching, the "
                        "default): the geometry enumerates every combination",
                    "set wrap: always on the wraps that stay in contact over the motion");

  if (free.empty()) {
    // every element is on the path: one candidate, no selection
    for (size_t k = 0; k + 1 < n; ++k) g.segments.push_back(segment(k, k + 1));
    ex length = 0;
    for (const CableSegment& s : g.segments) length += s.length;
    for (size_t k = 1; k + 1 < n; ++k) {
      if (el_[k].rho_ref == 0) continue;  // eyelet: the cable turns on a point, no arc
      const Wrap& w = wrap(k - 1, k, k + 1);
      g.reference_wrap[k] = w.at_ref;
      g.wraps[k] = w.arc;
      g.wrap_angles[k] = w.angle;
      length += g.wraps[k];
    }
    g.length = length;
    g.states = 1;
    return g;
  }

  g.lift_off = true;
  g.segments.assign(n - 1, CableSegment{0, 0, {0, 0}, {0, 0}});
  ex length = 0, states = 0;
  std::vector<double> ref_angle(n, 0.0);
  for (unsigned mask = 0; mask < (1u << free.size()); ++mask) {
    std::vector<bool> on(n, true);
    for (size_t b = 0; b < free.size(); ++b) on[free[b]] = (mask >> b) & 1u;
    std::vector<size_t> path;  // the elements this candidate touches, in order
    for (size_t k = 0; k < n; ++k)
      if (on[k]) path.push_back(k);
    // neighbours on the candidate path of any element (on it or not)
    auto prev_on = [&](size_t k) { size_t p = k - 1; while (!on[p]) --p; return p; };
    auto next_on = [&](size_t k) { size_t q = k + 1; while (!on[q]) ++q; return q; };

    ex cond = 1;
    for (size_t k : free) {
      const ex& angle = wrap(prev_on(k), k, next_on(k)).angle;
      cond *= on[k] ? positive_step(angle) : 1 - positive_step(angle);
    }
    ex l = 0;
    for (size_t i = 0; i + 1 < path.size(); ++i) l += segment(path[i], path[i + 1]).length;
    for (size_t i = 1; i + 1 < path.size(); ++i)
      if (el_[path[i]].rho_ref != 0) l += wrap(path[i - 1], path[i], path[i + 1]).arc;
    states += cond;
    length += cond * l;

    const bool active_at_ref = at_reference(m_, cond, cable_element(cable_)) > 0.5;
    for (size_t k = 1; k + 1 < n; ++k) {
      if (el_[k].rho_ref == 0) continue;
      const Wrap& w = wrap(prev_on(k), k, next_on(k));
      g.wrap_angles[k] += cond * w.angle;
      if (on[k]) g.wraps[k] += cond * w.arc;
      if (active_at_ref) g.reference_wrap[k] = w.at_ref;
    }
    // drawing: nominal piece k is the segment leaving element k on this candidate, or a
    // point where the straight segment passes a pulley the cable has left
    for (size_t k = 0; k + 1 < n; ++k) {
      const CableSegment& s = on[k] ? segment(k, next_on(k)) : segment(prev_on(k), next_on(k));
      CableSegment& out = g.segments[k];
      for (size_t c = 0; c < 2; ++c) {
        out.start[c] += cond * (on[k] ? s.start[c] : s.end[c]);
        out.end[c] += cond * s.end[c];
      }
      if (on[k]) out.length += cond * s.length;
    }
  }
  g.length = length;
  g.states = states;
  return g;
}

}  // namespace

CableGeometry build_cable(const SymbolicModel& m, const Cable& cable) {
  return CableBuilder(m, cable).build();
}

}  // namespace sinew
