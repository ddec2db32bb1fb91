// summarize(): the human-readable view of a resolved Mechanism printed by `sinew check`.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>

#include "compiler/mechanism/resolve.h"

namespace sinew {
namespace {

// shortest decimal that reads back as the same double: 0.0329, not 0.03289999999999999869;
// at least all integer digits, so 20000 does not print as 2e+04
std::string number(double v) {
  char buf[32];
  int precision = 1;
  for (; precision < 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  if (std::fabs(v) >= 1 && std::fabs(v) < 1e15)
    precision = std::max(precision, static_cast<int>(std::floor(std::log10(std::fabs(v)))) + 1);
  std::snprintf(buf, sizeof buf, "%.*g", precision, v);
  return buf;
}

std::string text(const GiNaC::ex& e) {
  if (GiNaC::is_a<GiNaC::numeric>(e) && GiNaC::ex_to<GiNaC::numeric>(e).is_real())
    return number(GiNaC::ex_to<GiNaC::numeric>(e).to_double());
  std::ostringstream s;
  s << e;
  return s.str();
}

std::string text(const Vec& v) {
  std::string s = "[";
  for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + text(v[i]);
  return s + "]";
}

std::string plural(size_t n, const std::string& word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

std::string place(const Mechanism& m, int body, const Vec& at, const std::string& point) {
  if (!point.empty()) return point;
  return m.bodies[body].name + " " + text(at);
}

std::string place(const Mechanism& m, const PointRef& r) { return place(m, r.body, r.at, r.point); }

// "planar_floating: base_x, base_y, base_theta" for joints with several coordinates
std::string joint_kind(const Mechanism& m, const Joint& j) {
  std::string s = joint_type_name(j.type);
  if (joint_dofs(j.type) < 2) return s;
  for (int i = 0; i < joint_dofs(j.type); ++i) s += (i ? ", " : ": ") + m.coords[j.coord + i].name;
  return s;
}

bool is_identity(const Mechanism& m, const GiNaC::matrix& r) {
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned k = 0; k < 3; ++k)
      if (m.value_of(r(i, k)) != (i == k ? 1.0 : 0.0)) return false;
  return true;
}

// the joint's geometry beyond its origin: axis (spatial, or planar prismatic) and rotation
std::string joint_geometry(const Mechanism& m, const Joint& j) {
  std::string s;
  const bool one_axis = j.type == JointType::Revolute || j.type == JointType::Prismatic;
  if (one_axis && (m.dim == 3 || j.type == JointType::Prismatic))
    s += " axis " + text(Vec(j.axis.begin(), j.axis.begin() + m.dim));
  if (one_axis && m.dim == 2 && j.type == JointType::Revolute && m.value_of(j.axis[2]) < 0)
    s += " axis -z";
  if (m.dim == 3 && !is_identity(m, j.rotation)) {
    s += " rotation [";
    for (unsigned i = 0; i < 3; ++i) {
      s += i ? ", [" : "[";
      for (unsigned k = 0; k < 3; ++k) s += (k ? ", " : "") + number(m.value_of(j.rotation(i, k)));
      s += "]";
    }
    s += "]";
  }
  return s;
}

void print_parameters(const Mechanism& m, std::ostream& out) {
  out << "parameters:\n";
  for (const Parameter& p : m.params) {
    out << "  " << p.name << " = " << number(p.value);
    if (!p.unit.empty()) out << " " << p.unit;
    if (!GiNaC::is_a<GiNaC::numeric>(p.definition)) out << "  (= " << p.definition << ")";
    if (p.symbolic) out << "  [symbolic]";
    if (!p.doc.empty()) out << "  -- " << p.doc;
    out << "\n";
  }
}

void print_bodies(const Mechanism& m, std::ostream& out) {
  out << "bodies:\n";
  std::function<void(int, int)> print = [&](int id, int depth) {
    const Body& b = m.bodies[id];
    out << std::string(2 * depth + 2, ' ') << b.name;
    if (id != 0) {
      out << "  joint " << b.joint.name << " (" << joint_kind(m, b.joint) << ") at "
          << text(b.joint.at) << joint_geometry(m, b.joint);
      if (!b.joint.offset.is_zero()) out << " offset " << text(b.joint.offset);
      out << "  mass " << text(b.mass);
      if (!b.mass.is_zero()) out << " com " << text(b.com);
    }
    std::string points;
    for (const Point& p : m.points)
      if (p.body == id) points += (points.empty() ? "" : ", ") + p.name + " " + text(p.at);
    if (!points.empty()) out << "  points: " << points;
    out << "\n";
    for (const Body& child : m.bodies)
      if (child.id != 0 && child.joint.parent == id) print(child.id, depth + 1);
  };
  print(0, 0);
}

void print_cables(const Mechanism& m, std::ostream& out) {
  out << "cables:\n";
  for (const Cable& c : m.cables) {
    out << "  " << c.name << "  ";
    if (c.model == CableModel::Inextensible)
      out << "inextensible";
    else
      out << "elastic k " << text(c.stiffness) << " rest " << text(c.rest_length)
          << (c.tension_only ? " tension-only" : "");
    out << ": ";
    for (size_t i = 0; i < c.path.size(); ++i) {
      const PathElement& e = c.path[i];
      out << (i ? " -> " : "");
      if (e.kind == PathElement::Kind::Attach)
        out << place(m, e.body, e.at, e.point);
      else
        out << m.pulleys[e.pulley].name << " (" << (e.side == Side::Left ? "left" : "right") << ")";
    }
    out << "\n";
  }
}

void print_loops(const Mechanism& m, std::ostream& out) {
  out << "loops:\n";
  for (const Loop& l : m.loops) {
    const int equations = (m.dim == 2 ? 2 : 3) + (l.orientation ? (m.dim == 2 ? 1 : 3) : 0);
    out << "  " << l.name << "  " << place(m, l.a) << " = " << place(m, l.b);
    if (l.orientation) {
      out << "  orientation";
      if (!l.angle_offset.is_zero()) out << " offset " << text(l.angle_offset);
    }
    out << "  (" << plural(static_cast<size_t>(equations), "equation") << ")\n";
  }
}

}  // namespace

std::string summarize(const Mechanism& m) {
  std::ostringstream out;
  size_t symbolic = 0, actuated = 0;
  for (const Parameter& p : m.params) symbolic += p.symbolic;
  for (const Coordinate& c : m.coords) actuated += c.actuated;
  out << "model " << m.name << ": " << (m.dim == 2 ? "planar" : "spatial") << ", "
      << plural(m.coords.size(), "coordinate")
      << (actuated ? " (" + std::to_string(actuated) + " actuated)" : "") << ", "
      << (std::to_string(m.bodies.size()) + (m.bodies.size() == 1 ? " body" : " bodies"))
      << " (incl. ground), " << plural(m.params.size(), "parameter") << " (" << symbolic
      << " symbolic), " << plural(m.points.size(), "point") << ", "
      << plural(m.pulleys.size(), "pulley") << ", " << plural(m.cables.size(), "cable") << ", "
      << plural(m.springs.size(), "spring") << ", " << plural(m.loops.size(), "loop") << ", "
      << plural(m.contacts.size(), "contact") << "\n";
  out << "gravity: " << text(m.gravity) << "\n";
  out << "coordinates:\n";
  for (size_t i = 0; i < m.coords.size(); ++i)
    out << "  q[" << i << "] " << m.coords[i].name << " (" << m.coords[i].unit << ")  joint of "
        << m.bodies[m.coords[i].body].name << "  reference " << number(m.reference_q[i])
        << (m.coords[i].actuated ? "  [actuated]" : "")
        << (m.coords[i].prescribed ? "  prescribed " + text(m.coords[i].program) : "") << "\n";
  print_parameters(m, out);
  print_bodies(m, out);
  out << "pulleys:\n";
  for (const Pulley& p : m.pulleys)
    out << "  " << p.name << "  on " << m.bodies[p.body].name << " center " << text(p.center)
        << " radius " << text(p.radius) << "\n";
  print_cables(m, out);
  out << "springs:\n";
  for (const Spring& s : m.springs)
    out << "  " << s.name << "  k " << text(s.stiffness) << " rest " << text(s.rest_length) << ": "
        << place(m, s.from.body, s.from.at, s.from.point) << " -> "
        << place(m, s.to.body, s.to.at, s.to.point) << "\n";
  print_loops(m, out);
  out << "contacts:\n";
  for (const Contact& c : m.contacts) out << "  " << c.name << "  " << place(m, c.point) << "\n";
  if (!m.motors.empty()) {  // only then: the summaries of motor-less specs stay as they were
    out << "motors:\n";
    for (const Motor& mo : m.motors)
      out << "  " << mo.name << "  " << place(m, mo.from.body, mo.from.at, mo.from.point) << " -> "
          << place(m, mo.to.body, mo.to.at, mo.to.point) << "\n";
  }
  return out.str();
}

}  // namespace sinew
