// Spec format v2 on valid input: closed loops, contacts, actuators, planar_floating and free
// joints, spatial axes and fixed rotations, the mapping form of a spatial inertia. The
// error cases are files in tests/error/ (test_spec_errors.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "compiler/mechanism/resolve.h"
#include "test_spec_v2_samples.h"

namespace sinew {
namespace {

std::vector<std::string> coord_names(const Mechanism& m) {
  std::vector<std::string> names;
  for (const Coordinate& c : m.coords) names.push_back(c.name);
  return names;
}

std::vector<std::string> actuated(const Mechanism& m) {
  std::vector<std::string> names;
  for (const Coordinate& c : m.coords)
    if (c.actuated) names.push_back(c.name);
  return names;
}

std::vector<double> values(const Mechanism& m, const Vec& v) {
  std::vector<double> out;
  for (const GiNaC::ex& e : v) out.push_back(m.value_of(e));
  return out;
}

const Body& body(const Mechanism& m, const std::string& name) {
  const int id = m.find_body(name);
  EXPECT_GE(id, 0) << name;
  return m.bodies.at(id);
}

// rotation matrix at the parameter defaults
std::vector<std::vector<double>> numeric(const Mechanism& m, const GiNaC::matrix& r) {
  std::vector<std::vector<double>> out(3, std::vector<double>(3));
  for (unsigned i = 0; i < 3; ++i)
    for (unsigned k = 0; k < 3; ++k) out[i][k] = m.value_of(r(i, k));
  return out;
}

void expect_orthonormal(const std::vector<std::vector<double>>& r) {
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      double dot = 0;
      for (int l = 0; l < 3; ++l) dot += r[l][i] * r[l][k];
      EXPECT_NEAR(dot, i == k ? 1 : 0, 1e-14) << i << "," << k;
    }
  const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                     r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                     r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  EXPECT_NEAR(det, 1, 1e-14);
}

TEST(SpecV2, FourBarLoopContactsActuators) {
  const Mechanism m = parse_mechanism(kFourBarSpec, "four_bar.yaml");
  EXPECT_EQ(coord_names(m), (std::vector<std::string>{"q_crank", "q_coupler", "q_rocker"}));
  EXPECT_EQ(actuated(m), (std::vector<std::string>{"q_crank", "q_rocker"}));
  for (const Coordinate& c : m.coords) EXPECT_EQ(c.unit, "rad");
  ASSERT_EQ(m.loops.size(), 1u);
  const Loop& knee = m.loops[0];
  EXPECT_EQ(knee.name, "knee");
  EXPECT_EQ(knee.a.body, m.find_body("coupler"));
  EXPECT_EQ(knee.a.point, "coupler_tip");
  EXPECT_EQ(knee.b.body, m.find_body("rocker"));
  EXPECT_EQ(values(m, knee.b.at), (std::vector<double>{0.10, 0}));
  EXPECT_FALSE(knee.orientation);
  EXPECT_TRUE(knee.angle_offset.is_zero());
  EXPECT_EQ(knee.loc.line, 42);
  ASSERT_EQ(m.contacts.size(), 2u);
  EXPECT_EQ(m.contacts[0].name, "toe");
  EXPECT_EQ(m.contacts[0].point.point, "foot");
  EXPECT_EQ(values(m, m.contacts[0].point.at), (std::vector<double>{0.06, -0.03}));
  EXPECT_EQ(m.contacts[1].name, "heel");
  EXPECT_EQ(m.contacts[1].point.body, m.find_body("coupler"));
  EXPECT_TRUE(m.contacts[1].point.point.empty());
  EXPECT_DOUBLE_EQ(m.reference_q[1], -1.145);
}

// The reference configuration of the docs' example really closes the loop (to the 3
// decimals written), so the example is a mechanism, not only a valid file.
TEST(SpecV2, FourBarReferenceConfigurationClosesTheLoop) {
  const Mechanism m = parse_mechanism(kFourBarSpec, "four_bar.yaml");
  const double q1 = m.reference_q[0], q2 = m.reference_q[1], q3 = m.reference_q[2];
  const double l_crank = 0.05, l_coupler = 0.12, l_rocker = 0.10, l_ground = 0.10;
  const double ax = l_crank * std::cos(q1) + l_coupler * std::cos(q1 + q2);
  const double ay = l_crank * std::sin(q1) + l_coupler * std::sin(q1 + q2);
  const double bx = l_ground + l_rocker * std::cos(q3), by = l_rocker * std::sin(q3);
  EXPECT_NEAR(ax, bx, 1e-4);
  EXPECT_NEAR(ay, by, 1e-4);
}

TEST(SpecV2, FreeJointAndRevoluteWithAxisAndRotation) {
  const Mechanism m = parse_mechanism(kHopper3dSpec, "hopper3d.yaml");
  EXPECT_EQ(m.dim, 3);
  EXPECT_EQ(values(m, m.gravity), (std::vector<double>{0, 0, -9.81}));
  EXPECT_EQ(coord_names(m), (std::vector<std::string>{"torso_x", "torso_y", "torso_z", "torso_yaw",
                                                      "torso_pitch", "torso_roll", "hip"}));
  std::vector<std::string> units;
  for (const Coordinate& c : m.coords) units.push_back(c.unit);
  EXPECT_EQ(units, (std::vector<std::string>{"m", "m", "m", "rad", "rad", "rad", "rad"}));
  const Body& torso = body(m, "torso");
  EXPECT_EQ(torso.joint.type, JointType::Free);
  EXPECT_EQ(torso.joint.coord, 0);
  EXPECT_EQ(values(m, torso.joint.at), (std::vector<double>{0, 0, 0}));
  for (int i = 0; i < 6; ++i) EXPECT_EQ(m.coords[i].body, torso.id);
  // inertia mapping: products fill both off-diagonal entries, missing ones are 0
  EXPECT_DOUBLE_EQ(m.value_of(torso.inertia(0, 2)), 0.01);
  EXPECT_DOUBLE_EQ(m.value_of(torso.inertia(2, 0)), 0.01);
  EXPECT_TRUE(torso.inertia(0, 1).is_zero());
  EXPECT_DOUBLE_EQ(m.value_of(torso.inertia(1, 1)), 0.08);
  const Body& leg = body(m, "leg");
  EXPECT_EQ(leg.joint.coord, 6);
  EXPECT_EQ(values(m, leg.joint.axis), (std::vector<double>{0, 1, 0}));
  EXPECT_TRUE(m.coords[6].actuated);
  EXPECT_EQ(actuated(m), (std::vector<std::string>{"hip"}));
  // rotation {axis: x, angle: pi/12} is Rx(pi/12)
  const auto r = numeric(m, leg.joint.rotation);
  const double c = std::cos(M_PI / 12), s = std::sin(M_PI / 12);
  const std::vector<std::vector<double>> rx = {{1, 0, 0}, {0, c, -s}, {0, s, c}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(r[i][k], rx[i][k], 1e-15) << i << "," << k;
  // joints without 'rotation' keep the identity
  EXPECT_EQ(numeric(m, torso.joint.rotation),
            numeric(m, GiNaC::matrix{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}));
  ASSERT_EQ(m.contacts.size(), 1u);
  EXPECT_EQ(m.contacts[0].point.body, leg.id);
  EXPECT_EQ(values(m, m.contacts[0].point.at), (std::vector<double>{0, 0, -0.4}));
  EXPECT_TRUE(m.loops.empty());
}

TEST(SpecV2, PlanarFloatingNamesAndSelectedActuators) {
  const Mechanism m = parse_mechanism(kFloatingSpec, "sled.yaml");
  EXPECT_EQ(coord_names(m), (std::vector<std::string>{"bx", "by", "bth", "q_arm", "body2_x",
                                                      "body2_y", "body2_theta"}));
  std::vector<std::string> units;
  for (const Coordinate& c : m.coords) units.push_back(c.unit);
  EXPECT_EQ(units, (std::vector<std::string>{"m", "m", "rad", "m", "m", "m", "rad"}));
  // actuated: [x, bth] selects by role or by name; 'actuators' adds body2_theta
  EXPECT_EQ(actuated(m), (std::vector<std::string>{"bx", "bth", "body2_theta"}));
  const Body& base = body(m, "base");
  EXPECT_EQ(base.joint.type, JointType::PlanarFloating);
  EXPECT_EQ(base.joint.name, "base");
  EXPECT_EQ(base.joint.coord, 0);
  EXPECT_EQ(body(m, "pole").joint.coord, 4);
  EXPECT_EQ(m.coords[1].loc.line, 5);  // each name is located where it is written
  EXPECT_EQ(m.coords[1].loc.col, 60);
  EXPECT_EQ(values(m, body(m, "arm").joint.axis), (std::vector<double>{0, 1, 0}));
  ASSERT_EQ(m.loops.size(), 1u);
  EXPECT_TRUE(m.loops[0].orientation);
  EXPECT_DOUBLE_EQ(m.value_of(m.loops[0].angle_offset), M_PI / 4);
  EXPECT_EQ(m.loops[0].a.body, m.find_body("mount"));
  EXPECT_EQ(values(m, m.loops[0].a.at), (std::vector<double>{0, 0}));
}

// 'actuated' entries are coordinate names before they are roles
TEST(SpecV2, ActuatedPrefersCoordinateNamesOverRoles) {
  const Mechanism m = parse_mechanism(
      "model: r\nbodies:\n  - {name: a, parent: ground, joint: {name: j, type: planar_floating, "
      "names: [y, x, th], actuated: [x, theta]}}\n",
      "r.yaml");
  EXPECT_EQ(actuated(m), (std::vector<std::string>{"x", "th"}));
}

TEST(SpecV2, EulerRotationIsZYXAndOrthonormal) {
  const Mechanism m = parse_mechanism(kSpatialLoopSpec, "arm_loop.yaml");
  const auto rz = numeric(m, body(m, "upper").joint.rotation);  // [pi/2, 0, 0]: Rz(pi/2)
  const std::vector<std::vector<double>> want = {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}};
  EXPECT_EQ(rz, want);  // exact: GiNaC evaluates cos(pi/2) to 0
  const auto ry = numeric(m, body(m, "tool").joint.rotation);  // [0, pi/2, 0]: Ry(pi/2)
  EXPECT_EQ(ry, (std::vector<std::vector<double>>{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}));
  // a general one: Rz(yaw) Ry(pitch) Rx(roll), compared with the product written out
  const auto r = numeric(m, body(m, "lower").joint.rotation);
  expect_orthonormal(r);
  const double y = 0.3, p = -0.2, q = 0.1;
  EXPECT_NEAR(r[0][0], std::cos(y) * std::cos(p), 1e-15);
  EXPECT_NEAR(r[2][0], -std::sin(p), 1e-15);
  EXPECT_NEAR(r[2][1], std::cos(p) * std::sin(q), 1e-15);
  EXPECT_NEAR(r[1][0], std::sin(y) * std::cos(p), 1e-15);
  EXPECT_NEAR(r[0][1], std::cos(y) * std::sin(p) * std::sin(q) - std::sin(y) * std::cos(q), 1e-15);
  EXPECT_EQ(values(m, body(m, "upper").joint.axis), (std::vector<double>{0, 0, -1}));
  EXPECT_EQ(m.coords[1].unit, "m");
  ASSERT_EQ(m.loops.size(), 1u);
  EXPECT_TRUE(m.loops[0].orientation);
  EXPECT_EQ(m.loops[0].b.body, 0);
}

// axis-angle and Euler angles describe the same rotation about a body axis
TEST(SpecV2, AxisAngleMatchesEulerAngles) {
  auto rotation = [](const std::string& r) {
    const Mechanism m = parse_mechanism(
        "model: r\nplanar: false\nbodies:\n  - {name: a, parent: ground, joint: {name: q, "
        "rotation: " +
            r + "}}\n",
        "r.yaml");
    return numeric(m, m.bodies[1].joint.rotation);
  };
  const auto a = rotation("{axis: [0, 0, 1], angle: 0.7}"), b = rotation("[0.7, 0, 0]");
  const auto c = rotation("{axis: [0, 1, 0], angle: -0.4}"), d = rotation("[0, -0.4, 0]");
  const auto e = rotation("{axis: [1, 0, 0], angle: 1.1}"), f = rotation("[0, 0, 1.1]");
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(a[i][k], b[i][k], 1e-15);
      EXPECT_NEAR(c[i][k], d[i][k], 1e-15);
      EXPECT_NEAR(e[i][k], f[i][k], 1e-15);
    }
  expect_orthonormal(rotation("{axis: [0.6, 0, 0.8], angle: 2}"));
}

TEST(SpecV2, SummaryShowsLoopsContactsActuators) {
  const std::string s = summarize(parse_mechanism(kFourBarSpec, "four_bar.yaml"));
  for (const char* needle :
       {"model four_bar: planar, 3 coordinates (2 actuated), 4 bodies", "1 loop, 2 contacts",
        "q[0] q_crank (rad)  joint of crank  reference 1.5707963267948966  [actuated]",
        "loops:\n  knee  coupler_tip = rocker_tip  (2 equations)",
        "contacts:\n  toe  foot\n  heel  coupler [0, -h_foot]\n"})
    EXPECT_NE(s.find(needle), std::string::npos) << needle << "\n" << s;
  const std::string h = summarize(parse_mechanism(kHopper3dSpec, "hopper3d.yaml"));
  for (const char* needle :
       {"torso  joint torso (free: torso_x, torso_y, torso_z, torso_yaw, torso_pitch, torso_roll)",
        "leg  joint hip (revolute) at [0, 0, -0.1] axis [0, 1, 0] rotation [[1, 0, 0], [0, ",
        "contacts:\n  foot  sole\n"})
    EXPECT_NE(h.find(needle), std::string::npos) << needle << "\n" << h;
  const std::string f = summarize(parse_mechanism(kFloatingSpec, "sled.yaml"));
  EXPECT_NE(f.find("hold  mount [0, 0] = pole [0, 0.2]  orientation offset 1/4*Pi  (3 equations)"),
            std::string::npos)
      << f;
  const std::string l = summarize(parse_mechanism(kSpatialLoopSpec, "arm_loop.yaml"));
  EXPECT_NE(l.find("(6 equations)"), std::string::npos) << l;
}

// v1 specs are v2 specs: everything in specs/ still parses; the static (v1) ones have
// nothing v2-only in them, the dynamic ones are the v2 models of the papers.
TEST(SpecV2, EveryCommittedSpecStillParses) {
  namespace fs = std::filesystem;
  const std::set<std::string> v2 = {"four_bar_biped", "revolute_knee_biped", "human_leg",
                                    "vukobratovic_6dof_biped"};
  int n = 0;
  for (const auto& entry : fs::directory_iterator(SINEW_SOURCE_DIR "/specs")) {
    if (entry.path().extension() != ".yaml") continue;
    const Mechanism m = load_mechanism(entry.path().string());
    ++n;
    if (v2.count(entry.path().stem().string())) continue;
    EXPECT_TRUE(m.loops.empty() && m.contacts.empty()) << entry.path();
    for (const Body& b : m.bodies) EXPECT_LE(joint_dofs(b.joint.type), 1) << entry.path();
  }
  EXPECT_GE(n, 7);
}

// Like the fuzz tests of test_spec_errors.cpp, for the v2 sections: deleting any one line
// of a sample gives a spec that parses or a UserError, never another exception.
TEST(SpecV2, EveryLineDeletionParsesOrThrowsUserError) {
  for (const char* spec : {kFourBarSpec, kHopper3dSpec, kFloatingSpec, kSpatialLoopSpec}) {
    std::vector<std::string> lines;
    std::istringstream in(spec);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    for (size_t skip = 0; skip < lines.size(); ++skip) {
      std::string text;
      for (size_t i = 0; i < lines.size(); ++i)
        if (i != skip) text += lines[i] + "\n";
      try {
        parse_mechanism(text, "fuzz.yaml");
      } catch (const UserError&) {
      } catch (const std::exception& e) {
        ADD_FAILURE() << lines[0] << " without line " << skip + 1 << ": " << e.what();
      }
    }
  }
}

}  // namespace
}  // namespace sinew
