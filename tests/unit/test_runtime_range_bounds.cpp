// The joints' ranges as bounds of the NLPs over q: closest_equilibrium on the toy pendulum
// with a generator cable (closed form F = g sin q / r), whose unconstrained answer q_ref =
// 0.3 rad lies outside a range [-0.5, 0.2]; and the spec's `range:` reaching
// StaticModelInfo (static_model_info) in the order of the coordinates.
#include <gtest/gtest.h>

#include <cmath>

#include "compiler/mechanism/resolve.h"
#include "compiler/open_model.h"
#include "examples/common/loaded_model.h"
#include "runtime/analysis/closest_equilibrium.h"
#include "tests/support/toy_models.h"

namespace sinew {
namespace {

TEST(RangeBounds, ClosestEquilibriumStopsAtTheJointRange) {
  toy::Chain chain{toy::pendulum({toy::moment_arm("b", true, 0.3, {0.05}, 5000, 0.2)})};
  StaticModelInfo info = chain.info();
  info.q_lower = Eigen::VectorXd::Constant(1, -0.5);
  info.q_upper = Eigen::VectorXd::Constant(1, 0.2);
  const StaticModel ranged{chain, info};
  ClosestEquilibriumProblem pr;
  pr.p = chain.defaults();
  pr.generators = {"b"};
  pr.q_ref = Eigen::VectorXd::Constant(1, 0.3);
  pr.F_min = Eigen::VectorXd::Constant(1, 0.5);

  const ClosestEquilibriumResult r = closest_equilibrium(ranged, pr);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.q[0], 0.2, 1e-9);  // on the bound, still an equilibrium of the generator
  EXPECT_NEAR(r.forces[0], 9.81 * std::sin(0.2) / 0.05, 1e-5);
  EXPECT_LT(r.residual, 1e-8);
  ASSERT_EQ(r.on_range_bounds.size(), 1u);
  EXPECT_NE(r.on_range_bounds[0].find("at the upper end of its range (0.2)"), std::string::npos)
      << r.on_range_bounds[0];
  EXPECT_NE(r.message.find("upper end of its range"), std::string::npos);

  // the problem's own bound is tighter: it wins; joint_ranges = false: the ranges are off
  pr.q_upper = Eigen::VectorXd::Constant(1, 0.1);
  EXPECT_NEAR(closest_equilibrium(ranged, pr).q[0], 0.1, 1e-9);
  pr.q_upper.resize(0);
  pr.joint_ranges = false;
  EXPECT_NEAR(closest_equilibrium(ranged, pr).q[0], 0.3, 1e-7);
}

TEST(RangeBounds, TheSpecRangesReachTheStaticModelInfo) {
  const Mechanism m = parse_mechanism(R"(model: m
planar: true
bodies:
  - {name: a, parent: ground, joint: {name: q1, range: [-0.5, 1.5]}, mass: 1, com: [0, 0.1], inertia: 0.01}
  - {name: b, parent: a, joint: {name: q2, at: [0, 0.2]}, mass: 1, com: [0, 0.1], inertia: 0.01}
)",
                                      "ranged.yaml");
  const StaticModelInfo info = add_joint_ranges(StaticModelInfo{}, m);
  ASSERT_EQ(info.q_lower.size(), 2);
  EXPECT_EQ(info.q_lower[0], -0.5);
  EXPECT_EQ(info.q_upper[0], 1.5);
  EXPECT_EQ(info.q_lower[1], -HUGE_VAL);
  EXPECT_EQ(info.q_upper[1], HUGE_VAL);
}

}  // namespace
}  // namespace sinew
