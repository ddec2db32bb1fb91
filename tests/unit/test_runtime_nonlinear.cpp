// solve_nonlinear: both methods find a known root; failures are reported, never hidden.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/solvers/nonlinear.h"

namespace sinew {
namespace {

// F = (10 (x1 - x0^2), 1 - x0): root (1, 1), the classic curved valley.
NonlinearSystem rosenbrock() {
  NonlinearSystem s;
  s.n = 2;
  s.residual = [](const Eigen::VectorXd& x, Eigen::VectorXd& F) {
    F << 10 * (x[1] - x[0] * x[0]), 1 - x[0];
  };
  s.jacobian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
    J << -20 * x[0], 10, -1, 0;
  };
  return s;
}

class EachMethod : public ::testing::TestWithParam<NonlinearMethod> {};

TEST_P(EachMethod, FindsTheRoot) {
  NonlinearOptions opt;
  opt.tol = 1e-13;
  opt.method = GetParam();
  NonlinearResult r = solve_nonlinear(rosenbrock(), Eigen::Vector2d(-1.2, 1.0), opt);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_LT(r.residual_norm, 1e-13);
  EXPECT_NEAR(r.x[0], 1.0, 1e-13);
  EXPECT_NEAR(r.x[1], 1.0, 1e-13);
  EXPECT_EQ(r.message.rfind("converged in ", 0), 0u) << r.message;
}

INSTANTIATE_TEST_SUITE_P(Methods, EachMethod,
                         ::testing::Values(NonlinearMethod::PowellHybrid,
                                           NonlinearMethod::DampedNewton, NonlinearMethod::Auto));

// F = x^2 + 1 has no real root: the best either method can do is |F| = 1 at x = 0.
NonlinearSystem no_root() {
  NonlinearSystem s;
  s.n = 1;
  s.residual = [](const Eigen::VectorXd& x, Eigen::VectorXd& F) { F[0] = x[0] * x[0] + 1; };
  s.jacobian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& J) { J(0, 0) = 2 * x[0]; };
  return s;
}

TEST(Nonlinear, NoRootIsReportedWithBothMethodsReasons) {
  NonlinearResult r = solve_nonlinear(no_root(), Eigen::VectorXd::Constant(1, 2.0));
  EXPECT_FALSE(r.converged);
  EXPECT_NEAR(r.residual_norm, 1.0, 1e-6);
  EXPECT_EQ(r.message.rfind("did not converge after " + std::to_string(r.iterations) +
                                " iterations, |F| = 1 (Powell hybrid: ",
                            0),
            0u)
      << r.message;
  EXPECT_NE(r.message.find("; damped Newton: "), std::string::npos) << r.message;
}

TEST(Nonlinear, IterationLimitIsNamed) {
  NonlinearOptions opt;
  opt.method = NonlinearMethod::DampedNewton;
  opt.max_iterations = 3;
  NonlinearResult r = solve_nonlinear(rosenbrock(), Eigen::Vector2d(-1.2, 1.0), opt);
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_NE(r.message.find("(damped Newton: iteration limit reached)"), std::string::npos)
      << r.message;
}

TEST(Nonlinear, NonFiniteResidualStops) {
  NonlinearSystem s;
  s.n = 1;
  s.residual = [](const Eigen::VectorXd& x, Eigen::VectorXd& F) { F[0] = std::log(x[0]) + 5; };
  s.jacobian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& J) { J(0, 0) = 1 / x[0]; };
  NonlinearOptions opt;
  opt.method = NonlinearMethod::PowellHybrid;
  NonlinearResult r = solve_nonlinear(s, Eigen::VectorXd::Constant(1, -1.0), opt);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("Powell hybrid: F or J not finite"), std::string::npos) << r.message;
}

TEST(Nonlinear, WrongInitialGuessSize) {
  NonlinearResult r = solve_nonlinear(rosenbrock(), Eigen::VectorXd::Zero(3));
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.message, "invalid system: initial guess has size 3, system has 2 unknowns");
}

}  // namespace
}  // namespace sinew
