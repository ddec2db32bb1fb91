// Test mechanisms for the dynamics tests, built by hand (the spec v2 front end is not
// there yet) from plain numbers, and the same models as MJCF for MuJoCo. A TestModel lists
// its bodies parents first; coordinates are named after the joints.
#pragma once

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "compiler/mechanism/mechanism.h"
#include "compiler/model/derive.h"
#include "compiler/model/symbolic_model.h"

namespace sinew::testing {

using V3 = std::array<double, 3>;

struct TestBody {
  std::string name;
  int parent = 0;  // 0 = ground, else 1 + index into TestModel::bodies
  JointType type = JointType::Revolute;
  V3 at{}, axis{0, 0, 1};  // planar: at[2] = 0; axis {0,0,+-1} or a slide direction
  double offset = 0;
  V3 rest_axis{0, 0, 1};  // spatial: Joint::rotation, rest_angle about rest_axis
  double rest_angle = 0;
  double mass = 0;
  V3 com{};
  std::array<double, 9> inertia{};  // 3x3 row-major about the com; planar: [8] = izz
  // spatial: inertia = R diag(principal) R^T, R by principal_angle about principal_axis
  V3 principal{}, principal_axis{0, 0, 1};
  double principal_angle = 0;
  std::vector<std::string> names;  // coordinate names; empty: named after the body
};

struct TestModel {
  std::string name = "test";
  int dim = 2;
  double g = 9.81;
  std::vector<TestBody> bodies;
  std::vector<Loop> loops;
  std::vector<Contact> contacts;
  std::vector<Spring> springs;
  std::vector<std::string> actuated;  // coordinate names
};

// coordinate names a body's joint adds
inline std::vector<std::string> coordinate_names(const TestBody& b) {
  if (!b.names.empty()) return b.names;
  switch (b.type) {
    case JointType::Revolute:
    case JointType::Prismatic:
      return {b.name};
    case JointType::Fixed:
      return {};
    case JointType::PlanarFloating:
      return {b.name + "_x", b.name + "_y", b.name + "_theta"};
    case JointType::Free:
      return {b.name + "_x",   b.name + "_y",     b.name + "_z",
              b.name + "_yaw", b.name + "_pitch", b.name + "_roll"};
  }
  return {};
}

inline Vec vec_of(const V3& v, int dim) {
  Vec r;
  for (int i = 0; i < dim; ++i) r.push_back(GiNaC::ex(v[i]));
  return r;
}

// rotation matrix (row-major) about a unit axis
inline std::array<double, 9> rotation(const V3& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), k = 1 - c;
  return {c + k * a[0] * a[0],        k * a[0] * a[1] - s * a[2], k * a[0] * a[2] + s * a[1],
          k * a[0] * a[1] + s * a[2], c + k * a[1] * a[1],        k * a[1] * a[2] - s * a[0],
          k * a[0] * a[2] - s * a[1], k * a[1] * a[2] + s * a[0], c + k * a[2] * a[2]};
}

inline Mechanism to_mechanism(const TestModel& t) {
  Mechanism m;
  m.name = t.name;
  m.file = t.name + ".yaml";
  m.dim = t.dim;
  m.gravity = t.dim == 2 ? Vec{0, -t.g} : Vec{0, 0, -t.g};
  Body ground;
  ground.name = "ground";
  ground.joint.type = JointType::Fixed;
  ground.joint.parent = -1;
  ground.joint.at = vec_of({0, 0, 0}, t.dim);
  ground.joint.axis = {0, 0, 1};
  ground.com = vec_of({0, 0, 0}, t.dim);
  ground.inertia = GiNaC::matrix(t.dim == 2 ? 1 : 3, t.dim == 2 ? 1 : 3);
  m.bodies.push_back(ground);
  for (const TestBody& tb : t.bodies) {
    Body b;
    b.name = tb.name;
    b.id = static_cast<int>(m.bodies.size());
    b.joint.name = tb.name;
    b.joint.type = tb.type;
    b.joint.parent = tb.parent;
    b.joint.at = vec_of(tb.at, t.dim);
    b.joint.axis = t.dim == 2 && tb.type != JointType::Prismatic ? Vec{0, 0, GiNaC::ex(tb.axis[2])}
                                                                 : vec_of(tb.axis, 3);
    if (t.dim == 2 && tb.type == JointType::Prismatic) b.joint.axis[2] = 0;
    b.joint.offset = tb.offset;
    if (t.dim == 3) {
      const std::array<double, 9> r = rotation(tb.rest_axis, tb.rest_angle);
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) b.joint.rotation(i, j) = r[3 * i + j];
    }
    const std::vector<std::string> names = coordinate_names(tb);
    if (!names.empty()) b.joint.coord = static_cast<int>(m.coords.size());
    for (size_t i = 0; i < names.size(); ++i) {
      Coordinate c;
      c.name = names[i];
      c.body = b.id;
      const bool linear = tb.type == JointType::Prismatic ||
                          ((tb.type == JointType::PlanarFloating || tb.type == JointType::Free) &&
                           static_cast<int>(i) < t.dim);
      c.unit = linear ? "m" : "rad";
      for (const std::string& a : t.actuated) c.actuated = c.actuated || a == c.name;
      m.coords.push_back(c);
    }
    b.mass = tb.mass;
    b.com = vec_of(tb.com, t.dim);
    if (t.dim == 2) {
      b.inertia = GiNaC::matrix(1, 1);
      b.inertia(0, 0) = tb.inertia[8];
    } else {
      b.inertia = GiNaC::matrix(3, 3);
      for (unsigned r = 0; r < 3; ++r)
        for (unsigned c = 0; c < 3; ++c) b.inertia(r, c) = tb.inertia[3 * r + c];
    }
    m.bodies.push_back(b);
  }
  m.loops = t.loops;
  m.contacts = t.contacts;
  m.springs = t.springs;
  m.reference_q.assign(m.coords.size(), 0.0);
  return m;
}

inline KernelSet dynamics_kernels(const Mechanism& mech, DynamicsMode mode = DynamicsMode::On) {
  BuildOptions opt;
  opt.dynamics = mode;
  return derive_kernels(build_model(mech, opt));
}

// ---- random model parameters -------------------------------------------------------------

inline double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

inline V3 unit(V3 v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

// a random rigid-body inertia about the com: R diag(d) R^T with moments that satisfy the
// triangle inequality, so every product of inertia is non-zero
inline void random_inertia(std::mt19937& rng, TestBody& b) {
  b.principal = {uniform(rng, 0.05, 0.1), uniform(rng, 0.05, 0.1), uniform(rng, 0.05, 0.1)};
  b.principal_axis = unit({uniform(rng, -1, 1), uniform(rng, -1, 1), uniform(rng, -1, 1)});
  b.principal_angle = uniform(rng, 0.3, 2.5);
  const std::array<double, 9> r = rotation(b.principal_axis, b.principal_angle);
  b.inertia = {};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k)
        b.inertia[3 * i + j] += r[3 * i + k] * b.principal[k] * r[3 * j + k];
}

inline TestBody planar_link(std::mt19937& rng, const std::string& name, int parent, V3 at) {
  TestBody b;
  b.name = name;
  b.parent = parent;
  b.at = at;
  b.mass = uniform(rng, 0.5, 2);
  b.com = {uniform(rng, -0.1, 0.1), uniform(rng, 0.1, 0.4), 0};
  b.inertia[8] = uniform(rng, 0.01, 0.1);
  return b;
}

// planar chain of revolute joints, links along y; link 3 turns about -z
inline TestModel planar_chain(std::mt19937& rng, int links = 5) {
  TestModel t;
  t.name = "planar_chain";
  for (int i = 0; i < links; ++i) {
    TestBody b = planar_link(rng, "q" + std::to_string(i + 1), i,
                             {uniform(rng, -0.1, 0.1), i == 0 ? 0.0 : uniform(rng, 0.3, 0.5), 0});
    if (i == 2) b.axis = {0, 0, -1};
    if (i == 1) b.offset = 0.3;
    t.bodies.push_back(b);
  }
  return t;
}

// a planar floating base (x, y, theta) carrying a chain of `links` revolute links
inline TestModel planar_floating_chain(std::mt19937& rng, int links = 3) {
  TestModel t = planar_chain(rng, links + 1);
  t.name = "planar_floating";
  t.bodies[0].type = JointType::PlanarFloating;
  t.bodies[0].name = "base";
  t.bodies[0].at = {0.1, 0.8, 0};
  t.bodies[0].offset = 0.2;
  return t;
}

inline TestBody spatial_body(std::mt19937& rng, const std::string& name, int parent, JointType type,
                             V3 axis) {
  TestBody b;
  b.name = name;
  b.parent = parent;
  b.type = type;
  b.axis = unit(axis);
  b.at = {uniform(rng, -0.3, 0.3), uniform(rng, -0.3, 0.3), uniform(rng, 0.1, 0.5)};
  b.mass = uniform(rng, 0.5, 2);
  b.com = {uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2), uniform(rng, -0.2, 0.2)};
  random_inertia(rng, b);
  return b;
}

// a spatial tree: revolute joints about different axes (one with an offset), a prismatic
// joint, a branch and a welded (fixed, rotated) body
inline TestModel spatial_tree(std::mt19937& rng) {
  TestModel t;
  t.name = "spatial_tree";
  t.dim = 3;
  t.bodies.push_back(spatial_body(rng, "r1", 0, JointType::Revolute, {0.3, -0.5, 0.8}));
  t.bodies.back().offset = 0.4;
  t.bodies.push_back(spatial_body(rng, "r2", 1, JointType::Revolute, {1, 0, 0}));
  t.bodies.back().rest_axis = unit({0.5, 1, -0.3});
  t.bodies.back().rest_angle = 0.6;
  t.bodies.push_back(spatial_body(rng, "s3", 2, JointType::Prismatic, {1, 1, 0}));
  t.bodies.back().offset = 0.05;
  t.bodies.back().rest_axis = unit({1, 0, 0.2});
  t.bodies.back().rest_angle = -0.4;
  t.bodies.push_back(spatial_body(rng, "r4", 3, JointType::Revolute, {0, 1, 0}));
  t.bodies.push_back(spatial_body(rng, "r5", 1, JointType::Revolute, {0, 0.6, 0.8}));
  t.bodies.push_back(spatial_body(rng, "w6", 5, JointType::Fixed, {0.2, 0.1, -1}));
  t.bodies.back().offset = 0.7;
  t.bodies.push_back(spatial_body(rng, "r7", 6, JointType::Revolute, {0, 0, 1}));
  return t;
}

// a free-floating base (x, y, z, yaw, pitch, roll) with two revolute branches
inline TestModel spatial_floating_tree(std::mt19937& rng) {
  TestModel t;
  t.name = "spatial_floating";
  t.dim = 3;
  t.bodies.push_back(spatial_body(rng, "base", 0, JointType::Free, {0, 0, 1}));
  t.bodies.push_back(spatial_body(rng, "a1", 1, JointType::Revolute, {0.1, 1, 0.2}));
  t.bodies.push_back(spatial_body(rng, "a2", 2, JointType::Revolute, {1, 0, 0}));
  t.bodies.push_back(spatial_body(rng, "b1", 1, JointType::Revolute, {0, 0.3, 1}));
  return t;
}

inline PointRef point_ref(int body, V3 at, int dim) {
  PointRef p;
  p.body = body;
  p.at = vec_of(at, dim);
  return p;
}

// a planar floating 3-link chain whose tip is pinned to the base body (a loop), with a foot
// contact: every family of dynamics kernels but the motors and the prescribed coordinates
inline TestModel planar_looped_chain(std::mt19937& rng) {
  TestModel t = planar_floating_chain(rng, 3);
  Loop loop;
  loop.name = "pin";
  loop.a = point_ref(1, {0.1, 0.05, 0}, 2);
  loop.b = point_ref(static_cast<int>(t.bodies.size()), {0.2, 0, 0}, 2);
  t.loops.push_back(loop);
  Contact c;
  c.name = "foot";
  c.point = point_ref(2, {0.1, -0.05, 0}, 2);
  t.contacts.push_back(c);
  return t;
}

// a planar biped-sized tree: floating trunk and two legs of 5 revolute joints (n = 13)
inline TestModel planar_biped(std::mt19937& rng) {
  TestModel t;
  t.name = "planar_biped";
  t.bodies.push_back(planar_link(rng, "trunk", 0, {0, 1, 0}));
  t.bodies[0].type = JointType::PlanarFloating;
  for (const char* side : {"l", "r"}) {
    int parent = 1;
    for (const char* joint : {"hip", "knee", "ankle", "heel", "toe"}) {
      t.bodies.push_back(planar_link(rng, std::string(side) + "_" + joint, parent, {0, -0.4, 0}));
      t.bodies.back().com[1] *= -1;
      parent = static_cast<int>(t.bodies.size());
    }
  }
  return t;
}

// A planar spec's Mechanism as a TestModel, every number at the parameter defaults, so that a
// committed spec can be written as MJCF too (revolute, fixed and planar-floating joints).
inline TestModel from_mechanism(const Mechanism& mech) {
  TestModel t;
  t.name = mech.name;
  t.dim = mech.dim;
  t.g = -mech.value_of(mech.gravity[1]);
  auto v = [&](const GiNaC::ex& e) { return mech.value_of(e); };
  for (size_t i = 1; i < mech.bodies.size(); ++i) {
    const Body& b = mech.bodies[i];
    TestBody tb;
    tb.name = b.name;
    tb.parent = b.joint.parent;
    tb.type = b.joint.type;
    tb.at = {v(b.joint.at[0]), v(b.joint.at[1]), 0};
    tb.axis = {0, 0, v(b.joint.axis[2])};
    tb.offset = v(b.joint.offset);
    tb.mass = v(b.mass);
    tb.com = {v(b.com[0]), v(b.com[1]), 0};
    tb.inertia[8] = v(b.inertia(0, 0));
    for (int k = 0; k < joint_dofs(b.joint.type); ++k)
      tb.names.push_back(mech.coords[b.joint.coord + k].name);
    t.bodies.push_back(tb);
  }
  return t;
}

// ---- the same model as MJCF ------------------------------------------------------------

inline std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

inline std::string triple(const V3& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }

inline void mjcf_body(const TestModel& t, int id, std::ostringstream& s) {
  const TestBody& b = t.bodies[id - 1];
  const V3 zaxis = {0, 0, 1};
  V3 pos = b.at;
  V3 qaxis = b.axis;
  double qangle = b.offset;
  if (t.dim == 2) qaxis = zaxis;  // planar offsets turn counter-clockwise whatever the axis sign
  if (b.type == JointType::Prismatic) {
    for (int i = 0; i < 3; ++i) pos[i] += b.offset * b.axis[i];
    qangle = 0;
  }
  if (b.type == JointType::Free) qangle = 0;
  // body quat = (offset about the axis) * (rest orientation); joint axes in the body frame
  const double h = qangle / 2, hr = t.dim == 3 ? b.rest_angle / 2 : 0;
  const std::array<double, 4> qa = {std::cos(h), std::sin(h) * qaxis[0], std::sin(h) * qaxis[1],
                                    std::sin(h) * qaxis[2]};
  const std::array<double, 4> qb = {std::cos(hr), std::sin(hr) * b.rest_axis[0],
                                    std::sin(hr) * b.rest_axis[1], std::sin(hr) * b.rest_axis[2]};
  const std::array<double, 4> quat = {
      qa[0] * qb[0] - qa[1] * qb[1] - qa[2] * qb[2] - qa[3] * qb[3],
      qa[0] * qb[1] + qa[1] * qb[0] + qa[2] * qb[3] - qa[3] * qb[2],
      qa[0] * qb[2] - qa[1] * qb[3] + qa[2] * qb[0] + qa[3] * qb[1],
      qa[0] * qb[3] + qa[1] * qb[2] - qa[2] * qb[1] + qa[3] * qb[0]};
  const std::array<double, 9> r0 = rotation(b.rest_axis, t.dim == 3 ? b.rest_angle : 0);
  const V3 body_axis = {r0[0] * b.axis[0] + r0[3] * b.axis[1] + r0[6] * b.axis[2],
                        r0[1] * b.axis[0] + r0[4] * b.axis[1] + r0[7] * b.axis[2],
                        r0[2] * b.axis[0] + r0[5] * b.axis[1] + r0[8] * b.axis[2]};
  s << "<body name=\"" << b.name << "\" pos=\"" << triple(pos) << "\" quat=\"" << num(quat[0])
    << " " << triple({quat[1], quat[2], quat[3]}) << "\">\n";
  auto joint = [&](const std::string& name, const char* type, const V3& axis) {
    s << "  <joint name=\"" << name << "\" type=\"" << type << "\" pos=\"0 0 0\" axis=\""
      << triple(axis) << "\" damping=\"0\" armature=\"0\" frictionloss=\"0\" stiffness=\"0\"/>\n";
  };
  const std::vector<std::string> names = coordinate_names(b);
  switch (b.type) {
    case JointType::Revolute:
      joint(names[0], "hinge", t.dim == 2 ? V3{0, 0, b.axis[2]} : body_axis);
      break;
    case JointType::Prismatic:
      joint(names[0], "slide", body_axis);
      break;
    case JointType::Fixed:
      break;
    case JointType::PlanarFloating:  // slide axes are in the (offset-rotated) body frame
      joint(names[0], "slide", {std::cos(b.offset), -std::sin(b.offset), 0});
      joint(names[1], "slide", {std::sin(b.offset), std::cos(b.offset), 0});
      joint(names[2], "hinge", zaxis);
      break;
    case JointType::Free:  // MuJoCo turns later hinge axes with the earlier ones: Z-Y-X
      joint(names[0], "slide", {1, 0, 0});
      joint(names[1], "slide", {0, 1, 0});
      joint(names[2], "slide", zaxis);
      joint(names[3], "hinge", zaxis);
      joint(names[4], "hinge", {0, 1, 0});
      joint(names[5], "hinge", {1, 0, 0});
      break;
  }
  const std::array<double, 9>& I = b.inertia;
  if (t.dim == 2)  // only izz matters for rotations about z with the com in the plane
    s << "  <inertial pos=\"" << triple(b.com) << "\" mass=\"" << num(b.mass) << "\" diaginertia=\""
      << triple({I[8], I[8], I[8]}) << "\"/>\n";
  else  // principal frame and moments: MuJoCo's own eigen-decomposition of fullinertia is
        // good to about 1e-9 only
    s << "  <inertial pos=\"" << triple(b.com) << "\" mass=\"" << num(b.mass) << "\" quat=\""
      << num(std::cos(b.principal_angle / 2)) << " "
      << triple({std::sin(b.principal_angle / 2) * b.principal_axis[0],
                 std::sin(b.principal_angle / 2) * b.principal_axis[1],
                 std::sin(b.principal_angle / 2) * b.principal_axis[2]})
      << "\" diaginertia=\"" << triple(b.principal) << "\"/>\n";
  for (size_t c = 0; c < t.bodies.size(); ++c)
    if (t.bodies[c].parent == id) mjcf_body(t, static_cast<int>(c) + 1, s);
  s << "</body>\n";
}

inline std::string to_mjcf(const TestModel& t) {
  std::ostringstream s;
  s << "<mujoco model=\"" << t.name << "\">\n<compiler angle=\"radian\"/>\n"
    << "<option gravity=\"" << (t.dim == 2 ? triple({0, -t.g, 0}) : triple({0, 0, -t.g}))
    << "\"><flag contact=\"disable\"/></option>\n<worldbody>\n";
  for (size_t c = 0; c < t.bodies.size(); ++c)
    if (t.bodies[c].parent == 0) mjcf_body(t, static_cast<int>(c) + 1, s);
  s << "</worldbody>\n</mujoco>\n";
  return s.str();
}

}  // namespace sinew::testing
