// solve_nlp on problems with known optima and honest failures; the closest equilibrium with
// force generators on the toy pendulum (closed form) and a two-link chain (grid search).
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/analysis/closest_equilibrium.h"
#include "tests/support/toy_models.h"

namespace sinew {
namespace {

// min (x - 2)^2 + (y - 1)^2 s.t. x + y = 1
NlpProblem projection() {
  NlpProblem pr;
  pr.n = 2;
  pr.objective = [](const Eigen::VectorXd& x, Eigen::VectorXd* g) {
    if (g) *g << 2 * (x[0] - 2), 2 * (x[1] - 1);
    return (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1);
  };
  pr.n_eq = 1;
  pr.equality = [](const Eigen::VectorXd& x, Eigen::VectorXd& c, Eigen::MatrixXd* J) {
    c[0] = x[0] + x[1] - 1;
    if (J) *J << 1, 1;
  };
  return pr;
}

TEST(Nlp, KnownOptimumAndActiveBound) {
  NlpResult r = solve_nlp(projection(), Eigen::Vector2d(0, 0));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.x[0], 1, 1e-8);
  EXPECT_NEAR(r.x[1], 0, 1e-8);
  NlpProblem b = projection();
  b.lower = Eigen::Vector2d(-HUGE_VAL, 0.5);
  r = solve_nlp(b, Eigen::Vector2d(0, 0));
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.x[0], 0.5, 1e-8);
  EXPECT_GE(r.x[1], 0.5);
  EXPECT_EQ(r.message.rfind("SLSQP: converged", 0), 0u) << r.message;
}

TEST(Nlp, InfeasibleProblemIsNotASuccess) {
  NlpProblem b = projection();
  b.lower = Eigen::Vector2d(1, 1);  // x + y >= 2 > 1
  NlpResult r = solve_nlp(b, Eigen::Vector2d(1, 1));
  EXPECT_FALSE(r.success);
  EXPECT_GT(r.constraint_violation, 0.5);
  EXPECT_GE(r.x[0], 1);
  EXPECT_GE(r.x[1], 1);
}

TEST(Nlp, EvaluationLimitIsReported) {
  NlpOptions opt;
  opt.max_evaluations = 1;
  NlpResult r = solve_nlp(projection(), Eigen::Vector2d(-5, 7), opt);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.nlopt_code, 5);
  EXPECT_NE(r.message.find("stopped: evaluation limit reached"), std::string::npos) << r.message;
}

// Pendulum with tip mass, a generator cable of moment arm r: -g sin q + F r = 0, so
// F = g sin q / r >= F_min means q >= asin(F_min r / g) near 0.
class GeneratorPendulum : public ::testing::TestWithParam<bool> {
 protected:
  toy::Chain chain{toy::pendulum({toy::moment_arm("b", GetParam(), 0.3, {0.05}, 5000, 0.2)})};
  StaticModel model{chain, chain.info()};
  ClosestEquilibriumProblem pr;
  void SetUp() override {
    pr.p = chain.defaults();
    pr.generators = {"b"};
    pr.q_ref = Eigen::VectorXd::Zero(1);
    pr.F_min = Eigen::VectorXd::Constant(1, 5.0);
  }
};

TEST_P(GeneratorPendulum, BoundActive) {
  ClosestEquilibriumResult r = closest_equilibrium(model, pr);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.q[0], std::asin(5.0 * 0.05 / 9.81), 1e-7);
  EXPECT_NEAR(r.forces[0], 5.0, 1e-6);
  EXPECT_LT(r.residual, 1e-8);
}

TEST_P(GeneratorPendulum, BoundInactive) {
  pr.q_ref[0] = 0.3;
  pr.F_min[0] = 0.5;
  ClosestEquilibriumResult r = closest_equilibrium(model, pr);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_NEAR(r.q[0], 0.3, 1e-7);
  EXPECT_NEAR(r.forces[0], 9.81 * std::sin(0.3) / 0.05, 1e-5);
}

// elastic generators lose their own spring (active = 0): the answer is the same
INSTANTIATE_TEST_SUITE_P(InextensibleOrElastic, GeneratorPendulum, ::testing::Values(true, false));

TEST(ClosestEquilibrium, TwoLinkAgreesWithGridSearch) {
  toy::Config c;
  c.length = {0.5, 0.4};
  c.link_mass = {1.0, 0.5};
  c.m = 2;
  c.cables = {toy::moment_arm("hip", true, 0.2, {0.04, 0.0}),
              toy::moment_arm("knee", true, 0.25, {0.0, -0.03})};
  toy::Chain chain(c);
  StaticModel model(chain, chain.info());
  ClosestEquilibriumProblem pr;
  pr.p = chain.defaults();
  pr.generators = {"hip", "knee"};
  pr.q_ref = Eigen::Vector2d(0.0, 0.0);
  pr.W = Eigen::Matrix2d::Ones().triangularView<Eigen::Lower>();  // absolute angles
  pr.F_min = Eigen::Vector2d(20, 10);
  ClosestEquilibriumOptions opt;
  opt.random_starts = 3;
  ClosestEquilibriumResult r = closest_equilibrium(model, pr, opt);
  ASSERT_TRUE(r.success) << r.message;
  EXPECT_EQ(r.starts, 4);
  EXPECT_GE(r.forces[0], 20 - 1e-7);
  EXPECT_GE(r.forces[1], 10 - 1e-7);
  EXPECT_LT(r.residual, 1e-8);
  // grid search: F = -(dU/dq) / r per joint is feasible where both forces clear their bounds
  double best = HUGE_VAL;
  for (double q1 = -1; q1 <= 1; q1 += 0.002)
    for (double q2 = -1; q2 <= 1; q2 += 0.002) {
      const Eigen::Vector2d q(q1, q2);
      const Eigen::VectorXd gU = model.potential_gradient(q, pr.p);
      if (-gU[0] / 0.04 >= 20 && gU[1] / 0.03 >= 10)
        best = std::min(best, (pr.W * q).squaredNorm());
    }
  EXPECT_LE(r.objective, best + 1e-9);
  EXPECT_GT(r.objective, best - 5e-3);  // the grid is 0.002 rad coarse
}

TEST(ClosestEquilibrium, InextensibleCableMustBeAGenerator) {
  toy::Chain chain{toy::three_link()};
  StaticModel model(chain, chain.info());
  ClosestEquilibriumProblem pr;
  pr.p = chain.defaults();
  pr.generators = {"b"};
  pr.q_ref = Eigen::VectorXd::Zero(3);
  pr.F_min = Eigen::VectorXd::Zero(1);
  try {
    closest_equilibrium(model, pr);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "closest equilibrium: inextensible cable 'd' must be listed as a force "
                           "generator (its length constraint is not part of this problem)");
  }
}

}  // namespace
}  // namespace sinew
