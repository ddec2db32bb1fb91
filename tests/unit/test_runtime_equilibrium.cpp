// Static equilibrium on the toy chain: closed-form answers, slack and compressed cables,
// impossible targets, the critical-point variant and the centre of mass over the support.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/analysis/equilibrium.h"
#include "tests/support/toy_models.h"

namespace sinew {
namespace {

const double g = 9.81;

EquilibriumOptions tight() {
  EquilibriumOptions opt;
  opt.solver.tol = 1e-12;
  return opt;
}

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

// Inverted pendulum (U = g cos q) held by an inextensible cable of moment arm r = 0.05 m:
// the length fixes q = (L - l0) / r and the moment balance gives F = g sin q / r.
class HeldPendulum : public ::testing::Test {
 protected:
  toy::Chain chain{toy::pendulum({toy::moment_arm("b", true, 0.3, {0.05})})};
  StaticModel model{chain, chain.info()};
  EquilibriumInput in{chain.defaults(), Eigen::VectorXd::Constant(1, 0.31),
                      Eigen::VectorXd::Zero(1), {}};
};

TEST_F(HeldPendulum, MatchesClosedForm) {
  EquilibriumResult r = solve_equilibrium(model, in, tight());
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_TRUE(r.valid);
  EXPECT_LT(r.residual, 1e-12);
  EXPECT_NEAR(r.q[0], 0.2, 1e-14);
  EXPECT_NEAR(r.tensions[0].tension, g * std::sin(0.2) / 0.05, 1e-10);
  EXPECT_EQ(r.tensions[0].name, "b");
  EXPECT_NEAR(r.com.x(), -std::sin(0.2), 1e-14);
  EXPECT_FALSE(r.com_over_support.has_value());
  EXPECT_EQ(r.message.rfind("static equilibrium: converged in ", 0), 0u) << r.message;
}

TEST_F(HeldPendulum, CompressedCableIsConvergedButInvalid) {
  in.target_lengths[0] = 0.29;  // q = -0.2: the cable would have to push
  EquilibriumResult r = solve_equilibrium(model, in, tight());
  EXPECT_TRUE(r.converged);
  EXPECT_FALSE(r.valid);
  EXPECT_NEAR(r.q[0], -0.2, 1e-14);
  EXPECT_NE(r.message.find("; cable 'b' in compression (F = -39 N): no equilibrium with this "
                           "cable taut"),
            std::string::npos)
      << r.message;
}

TEST(Equilibrium, TwoLinkWithTwoCablesMatchesClosedForm) {
  // monoarticular cables fix each joint; the moment balance is diagonal: F_i = -dU/dq_i / r_i
  toy::Config c;
  c.length = {0.5, 0.4};
  c.link_mass = {1.0, 0.5};
  c.m = 2;
  c.k_joint = 4;
  c.cables = {toy::moment_arm("hip", true, 0.2, {0.04, 0.0}),
              toy::moment_arm("knee", true, 0.25, {0.0, -0.03})};
  toy::Chain chain(c);
  StaticModel model(chain, chain.info());
  const Eigen::Vector2d q(0.15, -0.1);
  EquilibriumInput in{chain.defaults(), Eigen::Vector2d(0.2 + 0.04 * q[0], 0.25 - 0.03 * q[1]),
                      Eigen::Vector2d(0.3, 0.3), {}};
  EquilibriumResult r = solve_equilibrium(model, in, tight());
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.residual, 1e-12);
  EXPECT_LT((r.q - q).norm(), 1e-14);
  // dU/dq by hand: heights y1 = 0.25 cos q1 (link 1 centre), y2 = 0.5 cos q1 + 0.2 cos(q1+q2),
  // tip 0.5 cos q1 + 0.4 cos(q1+q2)
  const double s1 = std::sin(q[0]), s12 = std::sin(q[0] + q[1]);
  const double dU1 = -g * (1.0 * 0.25 * s1 + 0.5 * (0.5 * s1 + 0.2 * s12) + 2 * (0.5 * s1 + 0.4 * s12)) + 4 * q[0];
  const double dU2 = -g * (0.5 * 0.2 * s12 + 2 * 0.4 * s12) + 4 * q[1];
  EXPECT_NEAR(r.tensions[0].tension, -dU1 / 0.04, 1e-10);
  EXPECT_NEAR(r.tensions[1].tension, dU2 / 0.03, 1e-10);
}

TEST(Equilibrium, ImpossibleTargetLengthDoesNotConverge) {
  // a cable from the ground point (0.5, 0) to the tip spans 0.5 .. 1.5 m: 3 m is out of reach
  toy::Chain chain{toy::pendulum({toy::point_to_point("d", true, -1, {0.5, 0}, 0, {1, 0})})};
  StaticModel model(chain, chain.info());
  EquilibriumInput in{chain.defaults(), Eigen::VectorXd::Constant(1, 3.0),
                      Eigen::VectorXd::Constant(1, 0.1), {}};
  EquilibriumResult r = solve_equilibrium(model, in, tight());
  EXPECT_FALSE(r.converged);
  EXPECT_FALSE(r.valid);
  EXPECT_GT(r.residual, 0.1);
  EXPECT_EQ(r.message.rfind("static equilibrium: did not converge after ", 0), 0u) << r.message;
}

// Pendulum without gravity, joint spring k = 1, elastic cable l = 0.3 + 0.02 q, K = 1000:
// q = -K r (l0 - lv) / (K r^2 + k).
class SpringPendulum : public ::testing::Test {
 protected:
  toy::Chain chain{toy::pendulum({toy::moment_arm("a", false, 0.3, {0.02}, 1000, 0.28)}, 1.0)};
  StaticModel model{chain, chain.info()};
  EquilibriumInput in{chain.defaults(), Eigen::VectorXd(0), Eigen::VectorXd::Constant(1, 0.1), {}};
  void SetUp() override { in.p[model.param("g")] = 0; }
};

TEST_F(SpringPendulum, TautElasticCableMatchesClosedForm) {
  EquilibriumResult r = solve_equilibrium(model, in, tight());
  ASSERT_TRUE(r.valid) << r.message;
  EXPECT_LT(r.residual, 1e-12);
  EXPECT_NEAR(r.q[0], -2.0 / 7.0, 1e-14);
  EXPECT_NEAR(r.tensions[0].tension, 100.0 / 7.0, 1e-10);
  EXPECT_TRUE(r.slack_cables.empty());
}

TEST_F(SpringPendulum, SlackTensionOnlyCableIsRemovedAndReported) {
  in.p[model.param("lv_a")] = 0.32;  // taut, the cable would push with -14.3 N
  EquilibriumResult r = solve_equilibrium(model, in, tight());
  ASSERT_TRUE(r.valid) << r.message;
  EXPECT_NEAR(r.q[0], 0.0, 1e-14);
  EXPECT_EQ(r.slack_cables, std::vector<std::string>{"a"});
  EXPECT_TRUE(r.tensions[0].slack);
  EXPECT_EQ(r.tensions[0].tension, 0.0);
  EXPECT_EQ(r.p[model.param("active_a")], 0.0);
  EXPECT_TRUE(contains(r.warnings, "cable 'a' went slack (it would carry -14.3 N); removed and re-solved"));

  EquilibriumOptions keep = tight();
  keep.release_slack = false;
  EquilibriumResult pushing = solve_equilibrium(model, in, keep);
  EXPECT_NEAR(pushing.q[0], 2.0 / 7.0, 1e-14);
  EXPECT_NEAR(pushing.tensions[0].tension, -100.0 / 7.0, 1e-10);
}

TEST_F(SpringPendulum, CriticalPointMatchesAndIgnoresInextensibleCables) {
  toy::Chain both{toy::pendulum({toy::moment_arm("a", false, 0.3, {0.02}, 1000, 0.28),
                                 toy::moment_arm("b", true, 0.3, {0.05})},
                                1.0)};
  StaticModel m2(both, both.info());
  Eigen::VectorXd p = both.defaults();
  p[m2.param("g")] = 0;
  p[m2.param("F_b")] = 50;  // ignored: b is not part of U
  EquilibriumResult r = solve_critical_point(m2, p, Eigen::VectorXd::Constant(1, 0.1), tight());
  ASSERT_TRUE(r.valid) << r.message;
  EXPECT_NEAR(r.q[0], -2.0 / 7.0, 1e-14);
  EXPECT_EQ(r.tensions[1].tension, 0.0);
  EXPECT_EQ(r.message.rfind("critical point: converged", 0), 0u) << r.message;
  EXPECT_TRUE(contains(r.warnings, "inextensible cables 'b' ignored (not part of the potential)"));
}

TEST(Equilibrium, ComOverSupport) {
  toy::Config c = toy::pendulum({toy::moment_arm("b", true, 0.3, {0.05})});
  c.support_x = std::array<double, 2>{-0.1, 0.1};
  toy::Chain chain(c);
  StaticModel model(chain, chain.info());
  EquilibriumInput in{chain.defaults(), Eigen::VectorXd::Constant(1, 0.31),
                      Eigen::VectorXd::Zero(1), {}};
  EquilibriumResult out = solve_equilibrium(model, in, tight());
  ASSERT_TRUE(out.com_over_support.has_value());
  EXPECT_FALSE(*out.com_over_support);
  EXPECT_TRUE(contains(out.warnings, "centre of mass x = -0.199 m is outside the support [-0.1, 0.1] m"));
  in.target_lengths[0] = 0.3 + 0.05 * 0.05;  // q = 0.05, x = -0.05
  EXPECT_TRUE(*solve_equilibrium(model, in, tight()).com_over_support);
}

TEST(Equilibrium, ThreeLinkAllCableKindsSatisfiesStationarity) {
  toy::Chain chain{toy::three_link()};
  StaticModel model(chain, chain.info());
  const Eigen::Vector3d qs(0.1, -0.2, 0.15);
  const Eigen::VectorXd l = model.cable_lengths(qs, chain.defaults());
  EquilibriumInput in{chain.defaults(), Eigen::Vector2d(l[1], l[3]), qs, {}};
  EquilibriumResult r = solve_equilibrium(model, in, tight());
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.residual, 1e-12);
  const Eigen::VectorXd lr = model.cable_lengths(r.q, r.p);
  EXPECT_NEAR(lr[1], l[1], 1e-13);
  EXPECT_NEAR(lr[3], l[3], 1e-13);
  // independent of the residual kernels: dU/dq + F_b dl_b/dq + F_d dl_d/dq = 0 by central
  // differences of the potential and length kernels
  const double Fb = r.tensions[1].tension, Fd = r.tensions[3].tension, h = 1e-6;
  for (int j = 0; j < 3; ++j) {
    Eigen::VectorXd qp = r.q, qm = r.q;
    qp[j] += h;
    qm[j] -= h;
    const Eigen::VectorXd dl = (model.cable_lengths(qp, r.p) - model.cable_lengths(qm, r.p)) / (2 * h);
    const double dU = (model.potential(qp, r.p) - model.potential(qm, r.p)) / (2 * h);
    EXPECT_NEAR(dU + Fb * dl[1] + Fd * dl[3], 0.0, 1e-6) << "coordinate " << j;
  }
}

TEST(Equilibrium, WrongSizesThrow) {
  toy::Chain chain{toy::three_link()};
  StaticModel model(chain, chain.info());
  EquilibriumInput in{chain.defaults(), Eigen::VectorXd::Zero(1), Eigen::VectorXd::Zero(3), {}};
  try {
    solve_equilibrium(model, in);
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "equilibrium: 1 target lengths given for 2 inextensible cables");
  }
}

}  // namespace
}  // namespace sinew
