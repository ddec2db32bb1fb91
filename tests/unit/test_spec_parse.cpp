// The spec front end on valid input: a complete spec round-trips into the expected
// Mechanism (ids, order, expressions, folding map, --set overrides).
#include <gtest/gtest.h>

#include <cmath>

#include "compiler/mechanism/resolve.h"
#include "test_spec_sample.h"

namespace sinew {
namespace {

std::vector<std::string> body_names(const Mechanism& m) {
  std::vector<std::string> names;
  for (const Body& b : m.bodies) names.push_back(b.name);
  return names;
}

GiNaC::ex sym(const Mechanism& m, const std::string& name) {
  const int i = m.find_param(name);
  EXPECT_GE(i, 0) << name;
  return m.params.at(i).sym;
}

TEST(SpecParse, HeaderAndParameters) {
  const Mechanism m = parse_mechanism(kSampleSpec, "sample.yaml");
  EXPECT_EQ(m.name, "quail_leg");
  EXPECT_EQ(m.file, "sample.yaml");
  EXPECT_EQ(m.dim, 2);
  ASSERT_EQ(m.params.size(), 10u);
  const std::vector<std::string> order = {"g", "l_p", "l_j", "r_c", "r_a",
                                          "m", "K",   "l_v", "K2",  "l_toe"};
  for (size_t i = 0; i < order.size(); ++i) EXPECT_EQ(m.params[i].name, order[i]);
  EXPECT_DOUBLE_EQ(m.params[1].value, 0.0329);
  EXPECT_EQ(m.params[2].unit, "m");
  EXPECT_EQ(m.params[2].doc, "tibiotarsus length");
  EXPECT_DOUBLE_EQ(m.params[4].value, 0.75 * 0.0047);
  EXPECT_TRUE(m.params[4].definition.has(sym(m, "r_c")));
  EXPECT_NEAR(m.params[5].value, 1 / 9.81, 1e-15);
  EXPECT_TRUE(m.params[6].symbolic);
  EXPECT_TRUE(m.params[7].symbolic);
  EXPECT_FALSE(m.params[8].symbolic);
  EXPECT_TRUE((m.params[8].definition - 2 * sym(m, "K")).is_zero());
  EXPECT_DOUBLE_EQ(m.params[8].value, 40000);
  EXPECT_EQ(m.params[6].loc.line, 14);
  EXPECT_EQ(m.params[6].loc.col, 3);
  // gravity is an expression of g
  ASSERT_EQ(m.gravity.size(), 2u);
  EXPECT_TRUE((m.gravity[1] + sym(m, "g")).is_zero());
  EXPECT_DOUBLE_EQ(m.value_of(m.gravity[1]), -9.81);
}

TEST(SpecParse, FoldingMapKeepsSymbolicParameters) {
  const Mechanism m = parse_mechanism(kSampleSpec, "sample.yaml");
  const GiNaC::exmap fold = m.folding_map();
  EXPECT_EQ(fold.size(), 8u);  // all but K and l_v
  EXPECT_FALSE(fold.count(sym(m, "K")));
  EXPECT_FALSE(fold.count(sym(m, "l_v")));
  const GiNaC::ex r_a = fold.at(sym(m, "r_a"));
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(r_a));
  EXPECT_DOUBLE_EQ(GiNaC::ex_to<GiNaC::numeric>(r_a).to_double(), 0.75 * 0.0047);
  // m = 1/g folds through g to a number
  EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(fold.at(sym(m, "m"))));
  // K2 = 2*K still holds the symbolic K
  EXPECT_TRUE((fold.at(sym(m, "K2")) - 2 * sym(m, "K")).is_zero());
  EXPECT_DOUBLE_EQ(m.value_of(sym(m, "K2") + sym(m, "l_v")), 40000.1);
  EXPECT_THROW(m.value_of(GiNaC::symbol("stranger")), std::runtime_error);
}

TEST(SpecParse, BodiesSortedParentsFirst) {
  const Mechanism m = parse_mechanism(kSampleSpec, "sample.yaml");
  EXPECT_EQ(body_names(m),
            (std::vector<std::string>{"ground", "tarsus", "tibia", "femur", "trunk", "sensor"}));
  for (size_t i = 0; i < m.bodies.size(); ++i) {
    EXPECT_EQ(m.bodies[i].id, static_cast<int>(i));
    if (i > 0) {
      EXPECT_LT(m.bodies[i].joint.parent, static_cast<int>(i));
    }
  }
  EXPECT_EQ(m.bodies[0].joint.parent, -1);
  const Body& tibia = m.bodies[m.find_body("tibia")];
  EXPECT_EQ(tibia.joint.parent, m.find_body("tarsus"));
  EXPECT_EQ(tibia.joint.axis, (Vec{0, 0, -1}));
  EXPECT_TRUE((tibia.joint.at[1] - sym(m, "l_p")).is_zero());
  EXPECT_EQ(tibia.loc.line, 21);
  EXPECT_EQ(tibia.loc.col, 5);
  const Body& tarsus = m.bodies[m.find_body("tarsus")];
  EXPECT_TRUE((tarsus.joint.offset - GiNaC::Pi / 2).is_zero());
  EXPECT_EQ(tarsus.joint.axis, (Vec{0, 0, 1}));
  const Body& trunk = m.bodies[m.find_body("trunk")];
  EXPECT_TRUE((trunk.mass - sym(m, "m")).is_zero());
  EXPECT_DOUBLE_EQ(m.value_of(trunk.com[1]), 0.02);
  EXPECT_DOUBLE_EQ(m.value_of(trunk.inertia(0, 0)), 1e-5);
  const Body& sensor = m.bodies[m.find_body("sensor")];
  EXPECT_EQ(sensor.joint.type, JointType::Fixed);
  EXPECT_EQ(sensor.joint.coord, -1);
  EXPECT_EQ(m.find_body("nothing"), -1);
}

TEST(SpecParse, CoordinatesInSpecOrder) {
  const Mechanism m = parse_mechanism(kSampleSpec, "sample.yaml");
  ASSERT_EQ(m.coords.size(), 4u);
  const std::vector<std::string> names = {"q2", "q1", "q4", "q3"};
  const std::vector<std::string> bodies = {"tibia", "tarsus", "trunk", "femur"};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(m.coords[i].name, names[i]);
    EXPECT_EQ(m.coords[i].body, m.find_body(bodies[i]));
    EXPECT_EQ(m.coords[i].unit, "rad");
    EXPECT_EQ(m.bodies[m.coords[i].body].joint.coord, static_cast<int>(i));
    EXPECT_EQ(m.bodies[m.coords[i].body].joint.name, names[i]);
  }
  EXPECT_EQ(m.reference_q, (std::vector<double>{0.1, -0.2, M_PI / 4, 0}));
  ASSERT_EQ(m.support_x.size(), 2u);
  EXPECT_DOUBLE_EQ(m.value_of(m.support_x[1]), 0.03);
}

TEST(SpecParse, PointsPulleysCablesSprings) {
  const Mechanism m = parse_mechanism(kSampleSpec, "sample.yaml");
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_EQ(m.points[0].name, "heel");
  EXPECT_EQ(m.points[0].body, 0);
  EXPECT_EQ(m.points[1].name, "knee");
  EXPECT_EQ(m.points[1].body, m.find_body("tibia"));

  ASSERT_EQ(m.pulleys.size(), 2u);
  EXPECT_EQ(m.find_pulley("knee_pulley"), 1);
  EXPECT_EQ(m.pulleys[1].body, m.find_body("tibia"));
  EXPECT_TRUE((m.pulleys[1].radius - sym(m, "r_a")).is_zero());

  ASSERT_EQ(m.cables.size(), 2u);
  const Cable& lng = m.cables[0];
  EXPECT_EQ(lng.name, "long");
  ASSERT_EQ(lng.path.size(), 4u);
  EXPECT_EQ(lng.path[0].kind, PathElement::Kind::Attach);
  EXPECT_EQ(lng.path[0].body, m.find_body("tarsus"));
  EXPECT_DOUBLE_EQ(m.value_of(lng.path[0].at[0]), 0.004);
  EXPECT_EQ(lng.path[1].kind, PathElement::Kind::Wrap);
  EXPECT_EQ(lng.path[1].pulley, 0);
  EXPECT_EQ(lng.path[1].side, Side::Right);
  EXPECT_EQ(lng.path[2].pulley, 1);
  EXPECT_EQ(lng.path[2].side, Side::Left);
  EXPECT_EQ(lng.path[3].body, m.find_body("trunk"));
  EXPECT_TRUE((lng.path[3].at[1] + sym(m, "l_p")).is_zero());
  EXPECT_EQ(lng.model, CableModel::Elastic);
  EXPECT_TRUE((lng.stiffness - sym(m, "K")).is_zero());
  EXPECT_TRUE((lng.rest_length - sym(m, "l_v")).is_zero());
  EXPECT_FALSE(lng.tension_only);
  EXPECT_EQ(lng.loc.line, 45);

  const Cable& shrt = m.cables[1];
  EXPECT_EQ(shrt.model, CableModel::Inextensible);
  EXPECT_EQ(shrt.path[0].point, "heel");
  EXPECT_EQ(shrt.path[0].body, 0);
  EXPECT_EQ(shrt.path[1].point, "knee");
  EXPECT_EQ(shrt.path[1].body, m.find_body("tibia"));
  EXPECT_TRUE((shrt.path[1].at[1] - sym(m, "l_j")).is_zero());

  ASSERT_EQ(m.springs.size(), 1u);
  const Spring& s = m.springs[0];
  EXPECT_EQ(s.from.point, "heel");
  EXPECT_EQ(s.to.body, m.find_body("tibia"));
  EXPECT_TRUE(s.to.point.empty());
  EXPECT_TRUE((s.stiffness - sym(m, "K2")).is_zero());
  EXPECT_DOUBLE_EQ(m.value_of(s.rest_length), 0.02);
}

TEST(SpecParse, OverridesReplaceDefinitionsAndCascade) {
  LoadOptions options;
  options.set["r_c"] = 0.01;
  options.set["K"] = 5;
  const Mechanism m = parse_mechanism(kSampleSpec, "sample.yaml", options);
  const Parameter& r_c = m.params[m.find_param("r_c")];
  EXPECT_TRUE(GiNaC::is_a<GiNaC::numeric>(r_c.definition));
  EXPECT_DOUBLE_EQ(r_c.value, 0.01);
  EXPECT_DOUBLE_EQ(m.params[m.find_param("r_a")].value, 0.0075);  // 0.75*r_c, recomputed
  EXPECT_TRUE(m.params[m.find_param("K")].symbolic);              // still a kernel input
  EXPECT_DOUBLE_EQ(m.params[m.find_param("K2")].value, 10);
}

TEST(SpecParse, UnknownOverrideListsKnownParameters) {
  LoadOptions options;
  options.set["r_x"] = 1;
  try {
    parse_mechanism(kSampleSpec, "sample.yaml", options);
    FAIL() << "expected a UserError";
  } catch (const UserError& e) {
    EXPECT_EQ(e.element(), "parameter 'r_x'");
    EXPECT_NE(e.message().find("unknown parameter"), std::string::npos);
    EXPECT_NE(e.hint().find("did you mean 'r_a'?"), std::string::npos) << e.what();
    EXPECT_NE(e.hint().find("r_c"), std::string::npos);
    EXPECT_FALSE(e.loc().known());
  }
}

TEST(SpecParse, SummaryIsDeterministicAndComplete) {
  const std::string a = summarize(parse_mechanism(kSampleSpec, "sample.yaml"));
  const std::string b = summarize(parse_mechanism(kSampleSpec, "sample.yaml"));
  EXPECT_EQ(a, b);
  for (const char* needle :
       {"model quail_leg: planar, 4 coordinates, 6 bodies", "K = 20000 N/m  [symbolic]",
        "K2 = 40000  (= 2*K)", "r_a = 0.00352", "q[0] q2 (rad)  joint of tibia",
        "      tibia  joint q2", "ankle_pulley  on tarsus",
        "ankle_pulley (right) -> knee_pulley (left)", "heel -> knee",
        "s1  k K2 rest 0.02: heel -> tibia [0, 0.01]"})
    EXPECT_NE(a.find(needle), std::string::npos) << needle << "\n" << a;
}

TEST(SpecParse, SpatialModel) {
  const char* spec = R"(
model: arm3d
planar: false
parameters: {L: 0.3}
bodies:
  - name: link
    parent: ground
    joint: {name: q1, axis: [1, 0, 0], at: [0, 0, L]}
    mass: 2
    com: [0, 0, 0.15]
    inertia: [0.01, 0.02, 0.03]
  - name: slider
    parent: link
    joint: {name: s, type: prismatic, axis: [0, 1, 0]}
    inertia: [[1, 0.1, 0], [0.1, 1, 0], [0, 0, 1]]
)";
  const Mechanism m = parse_mechanism(spec, "arm.yaml");
  EXPECT_EQ(m.dim, 3);
  EXPECT_EQ(m.gravity, (Vec{0, 0, GiNaC::numeric(-981, 100)}));
  EXPECT_EQ(m.bodies[1].joint.axis, (Vec{1, 0, 0}));
  EXPECT_EQ(m.bodies[1].inertia.rows(), 3u);
  EXPECT_DOUBLE_EQ(m.value_of(m.bodies[1].inertia(2, 2)), 0.03);
  EXPECT_TRUE(m.bodies[1].inertia(0, 1).is_zero());
  EXPECT_EQ(m.coords[1].unit, "m");
  EXPECT_EQ(m.bodies[2].joint.type, JointType::Prismatic);
  EXPECT_DOUBLE_EQ(m.value_of(m.bodies[2].inertia(1, 0)), 0.1);
}

TEST(SpecParse, IntegralNumbersAreExact) {
  const Mechanism m = parse_mechanism(kSampleSpec, "sample.yaml");
  const Body& tarsus = m.bodies[m.find_body("tarsus")];
  ASSERT_TRUE(GiNaC::is_a<GiNaC::numeric>(tarsus.mass));
  EXPECT_TRUE(GiNaC::ex_to<GiNaC::numeric>(tarsus.mass).is_integer());
}

TEST(SpecParse, EmptyOptionalSectionsAreAbsent) {
  const Mechanism m = parse_mechanism(
      "model: m\nparameters:\nground:\nbodies:\n  - {name: a, parent: ground, joint: {name: "
      "q}}\npulleys:\ncables:\nsprings:\n",
      "empty.yaml");
  EXPECT_TRUE(m.params.empty());
  EXPECT_TRUE(m.pulleys.empty());
  EXPECT_EQ(m.coords.size(), 1u);
}

TEST(SpecParse, MissingFileIsAUserError) {
  EXPECT_THROW(load_mechanism(SINEW_SOURCE_DIR "/tests/error/does_not_exist.yaml"), UserError);
}

}  // namespace
}  // namespace sinew
