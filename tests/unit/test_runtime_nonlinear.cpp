// solve_nonlinear: both methods find a known root; failures are reported, never hidden.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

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

// F = A x - b: one Newton step from the LU (6 unknowns: the fixed-capacity storage; 30: the
// dynamic one) lands on A^-1 b.
TEST(Nonlinear, NewtonSolvesALinearSystemInOneStep) {
  for (int n : {6, 30}) {
    std::srand(7);
    const Eigen::MatrixXd A =
        Eigen::MatrixXd::Random(n, n) + n * Eigen::MatrixXd::Identity(n, n);
    const Eigen::VectorXd b = Eigen::VectorXd::Random(n);
    NonlinearSystem s;
    s.n = n;
    s.residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F) { F = A * x - b; };
    s.jacobian = [&](const Eigen::VectorXd&, Eigen::MatrixXd& J) { J = A; };
    NonlinearOptions opt;
    opt.method = NonlinearMethod::DampedNewton;
    opt.tol = 1e-12;
    const NonlinearResult r = solve_nonlinear(s, Eigen::VectorXd::Zero(n), opt);
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_EQ(r.iterations, 1) << n;
    EXPECT_LT((r.x - A.partialPivLu().solve(b)).norm(), 1e-14) << n;
  }
}

// J = [1 1; 1 1] is singular everywhere: the LU has a zero pivot, the step comes from the
// column-pivoting QR, whose least-squares step still reaches the line of roots x0 + x1 = 2.
TEST(Nonlinear, NewtonStepsThroughASingularJacobianByTheQR) {
  NonlinearSystem s;
  s.n = 2;
  s.residual = [](const Eigen::VectorXd& x, Eigen::VectorXd& F) {
    F << x[0] + x[1] - 2, x[0] + x[1] - 2;
  };
  s.jacobian = [](const Eigen::VectorXd&, Eigen::MatrixXd& J) { J << 1, 1, 1, 1; };
  NonlinearOptions opt;
  opt.method = NonlinearMethod::DampedNewton;
  const NonlinearResult r = solve_nonlinear(s, Eigen::Vector2d(5, -1), opt);
  ASSERT_TRUE(r.converged) << r.message;
  EXPECT_EQ(r.iterations, 1);
  EXPECT_NEAR(r.x[0] + r.x[1], 2, 1e-14);
}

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
