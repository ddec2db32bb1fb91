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

const char* joint_type(JointType t) {
  switch (t) {
    case JointType::Revolute:
      return "revolute";
    case JointType::Prismatic:
      return "prismatic";
    case JointType::Fixed:
      return "fixed";
  }
  return "?";
}

std::string place(const Mechanism& m, int body, const Vec& at, const std::string& point) {
  if (!point.empty()) return point;
  return m.bodies[body].name + " " + text(at);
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
      out << "  joint " << b.joint.name << " (" << joint_type(b.joint.type) << ") at "
          << text(b.joint.at);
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

}  // namespace

std::string summarize(const Mechanism& m) {
  std::ostringstream out;
  size_t symbolic = 0;
  for (const Parameter& p : m.params) symbolic += p.symbolic;
  out << "model " << m.name << ": " << (m.dim == 2 ? "planar" : "spatial") << ", "
      << plural(m.coords.size(), "coordinate") << ", "
      << (std::to_string(m.bodies.size()) + (m.bodies.size() == 1 ? " body" : " bodies"))
      << " (incl. ground), " << plural(m.params.size(), "parameter") << " (" << symbolic
      << " symbolic), " << plural(m.points.size(), "point") << ", "
      << plural(m.pulleys.size(), "pulley") << ", " << plural(m.cables.size(), "cable") << ", "
      << plural(m.springs.size(), "spring") << "\n";
  out << "gravity: " << text(m.gravity) << "\n";
  out << "coordinates:\n";
  for (size_t i = 0; i < m.coords.size(); ++i)
    out << "  q[" << i << "] " << m.coords[i].name << " (" << m.coords[i].unit << ")  joint of "
        << m.bodies[m.coords[i].body].name << "  reference " << number(m.reference_q[i]) << "\n";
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
  return out.str();
}

}  // namespace sinew
