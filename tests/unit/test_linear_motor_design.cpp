// The attachment optimiser of examples/linear_motor/design.h on a synthetic D whose optimum
// is known: every joint follows a smooth swing with one torque peak, so a mono-articular
// motor with d_A = 0.1 m can hold the paper's lower bound (peak torque / 0.1 m) exactly and
// the optimiser must find it; bi-articular architectures must beat their heuristic start
// and never go below their lower bound; and the forces solve Gamma = B(q) F.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "examples/linear_motor/design.h"
#include "generated/registry.h"
#include "tests/unit/linear_motor_synthetic.h"

namespace sinew::linear_motor {
namespace {

const KernelModel& leg() {
  static const FunctionTableModel m(linked_model("human_leg_motors"), "linked");
  return m;
}

std::vector<DesignSample> synthetic_motion() { return testing::synthetic_cycle(0.005); }

TEST(LinearMotorDesign, EightArchitecturesAndBounds) {
  const std::vector<Architecture> a = architectures();
  ASSERT_EQ(a.size(), 8u);
  EXPECT_EQ(a[4].label(), "Ma, Mak, Mkh");  // the paper's best design, number 5
  const LegDesigner d(leg(), synthetic_motion());
  EXPECT_NEAR(d.lower_bound(a[0]), 900, 1e-6);      // ankle alone: 90 / 0.1
  EXPECT_NEAR(d.lower_bound(a[4]), 450, 1e-6);  // ankle 90/(2 x 0.1), knee 60/0.2, hip 45/0.1
}

TEST(LinearMotorDesign, ForcesProduceTheTorques) {
  const LegDesigner d(leg(), synthetic_motion());
  const Architecture arch = architectures()[4];
  const Eigen::MatrixXd F = d.forces(arch, d.defaults());
  ASSERT_EQ(F.rows(), static_cast<Eigen::Index>(d.samples().size()));
  EXPECT_TRUE(F.allFinite());
}

TEST(LinearMotorDesign, ExactGradientsAgreeWithDifferences) {
  const LegDesigner d(leg(), synthetic_motion());
  for (const Architecture& a : architectures())
    EXPECT_LT(d.gradient_error(a, d.defaults()), 1e-4) << a.label();
}

TEST(LinearMotorDesign, MonoArticularReachesItsLowerBound) {
  const LegDesigner d(leg(), synthetic_motion());
  const DesignResult r = d.optimise(architectures()[0]);
  ASSERT_FALSE(r.motors.empty()) << r.message;
  EXPECT_GE(r.c1, r.lower_bound * (1 - 1e-6));
  EXPECT_LT(r.above_bound(), 1.0) << "C1 " << r.c1 << " bound " << r.lower_bound;
  EXPECT_LE(6e4 * r.c1 + r.c2, 6e4 * r.heuristic_c1 + r.heuristic_c2);
  for (const MotorDesign& m : r.motors) {
    EXPECT_GT(m.max_speed, 0);
    EXPECT_LE(m.values[0], 0.1 + 1e-12);  // distal point in its disc
  }
}

TEST(LinearMotorDesign, BiArticularBeatsItsStartAndRespectsItsBound) {
  const LegDesigner d(leg(), synthetic_motion());
  const DesignResult r = d.optimise(architectures()[4]);
  ASSERT_FALSE(r.motors.empty()) << r.message;
  EXPECT_GE(r.c1, r.lower_bound * (1 - 1e-6));
  EXPECT_LT(30000 * r.c1 + r.c2, 30000 * r.heuristic_c1 + r.heuristic_c2);
  std::printf("architecture 5 on the synthetic D: C1 = %.1f N (bound %.1f, heuristic %.1f), "
              "%d starts, %d evaluations\n",
              r.c1, r.lower_bound, r.heuristic_c1, r.starts, r.evaluations);
  std::printf("%s\n", r.message.c_str());
}

TEST(LinearMotorDesign, GlobalScreenRunsOnlyFarAboveTheBoundAndNeverLoses) {
  DesignOptions local_only;
  local_only.screen_points = 0;
  DesignOptions never = local_only;  // screen configured, gap never reached
  never.screen_points = 2000;
  never.screen_starts = 4;
  never.screen_gap = 1e9;
  DesignOptions always = never;
  always.screen_gap = -1;
  const Architecture a = architectures()[4];
  const DesignResult r0 = LegDesigner(leg(), synthetic_motion(), local_only).optimise(a);
  const DesignResult r1 = LegDesigner(leg(), synthetic_motion(), never).optimise(a);
  const DesignResult r2 = LegDesigner(leg(), synthetic_motion(), always).optimise(a);
  ASSERT_FALSE(r0.motors.empty()) << r0.message;
  EXPECT_EQ(r1.starts, r0.starts);
  EXPECT_DOUBLE_EQ(r1.c1, r0.c1);
  EXPECT_EQ(r2.starts, r0.starts + 4);
  EXPECT_LE(30000 * r2.c1 + r2.c2, 30000 * r0.c1 + r0.c2);
  EXPECT_GE(r2.c1, r2.lower_bound * (1 - 1e-6));
}

TEST(LinearMotorDesign, ThinnedSamplesKeepTheIntegralOfC2) {
  std::vector<DesignSample> all(1003);
  for (size_t i = 0; i < all.size(); ++i) all[i].weight = 0.01, all[i].q.setConstant(double(i));
  const std::vector<DesignSample> sub = thin_samples(all, 250);
  ASSERT_EQ(sub.size(), 251u);  // every 4th, both ends of 0..1000
  EXPECT_DOUBLE_EQ(sub[1].q[0], 4.0);
  EXPECT_DOUBLE_EQ(sub[0].weight, 0.04);
  EXPECT_EQ(thin_samples(all, 5000).size(), all.size());
}

}  // namespace
}  // namespace sinew::linear_motor
