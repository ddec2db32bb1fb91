// Stability verdicts on known matrices, the smallest k making A + k B positive definite,
// and the inverted pendulum's known threshold k > m g L.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/analysis/stability.h"
#include "tests/support/toy_models.h"

namespace sinew {
namespace {

TEST(Stability, TridiagonalMinorsAndEigenvalues) {
  Eigen::Matrix3d H;
  H << 2, -1, 0, -1, 2, -1, 0, -1, 2;
  StabilityResult r = analyse_stability(H);
  ASSERT_EQ(r.minors.size(), 3u);
  EXPECT_NEAR(r.minors[0], 2, 1e-14);
  EXPECT_NEAR(r.minors[1], 3, 1e-14);
  EXPECT_NEAR(r.minors[2], 4, 1e-13);
  EXPECT_NEAR(r.eigenvalues[0], 2 - std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(r.eigenvalues[2], 2 + std::sqrt(2.0), 1e-14);
  EXPECT_TRUE(r.symmetric);
  EXPECT_TRUE(r.stable);
  EXPECT_EQ(r.order, (std::vector<int>{0, 1, 2}));
}

TEST(Stability, MinorsFollowTheChosenOrder) {
  Eigen::Matrix3d H;
  H << 1, 2, 0, 2, 5, 1, 0, 1, 3;
  StabilityOptions opt;
  opt.order = {2, 0, 1};
  StabilityResult r = analyse_stability(H, opt);
  EXPECT_NEAR(r.minors[0], 3, 1e-14);           // H(2,2)
  EXPECT_NEAR(r.minors[1], 3 * 1 - 0, 1e-14);   // rows/cols {2, 0}
  EXPECT_NEAR(r.minors[2], H.determinant(), 1e-12);
}

TEST(Stability, IndefiniteAndAsymmetricVerdicts) {
  StabilityResult r = analyse_stability(Eigen::Vector2d(1, -1).asDiagonal().toDenseMatrix());
  EXPECT_FALSE(r.stable);
  EXPECT_EQ(r.message, "not positive definite: lambda_min = -1; leading minor 2 in order (0, 1) is -1");
  Eigen::Matrix2d A;
  A << 2, 1, 0, 2;
  StabilityResult s = analyse_stability(A);
  EXPECT_FALSE(s.symmetric);
  EXPECT_FALSE(s.stable);
  EXPECT_EQ(s.message, "not symmetric: max |H - H^T| = 1 (max |H| = 2)");
  // a relative tolerance: a tiny positive eigenvalue next to a large one is not definite
  EXPECT_FALSE(analyse_stability(Eigen::Vector2d(1e6, 1e-6).asDiagonal().toDenseMatrix()).stable);
}

TEST(Stability, BadOrderThrows) {
  StabilityOptions opt;
  opt.order = {0, 0};
  EXPECT_THROW(analyse_stability(Eigen::Matrix2d::Identity(), opt), std::invalid_argument);
}

TEST(MinStiffness, IdentityBGivesMinusLambdaMin) {
  Eigen::Matrix3d A;
  A << -2, 1, 0, 1, 1, 0.5, 0, 0.5, -0.5;
  const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(A).eigenvalues()[0];
  MinStiffnessResult r = min_stiffness_for_definiteness(A, Eigen::Matrix3d::Identity());
  ASSERT_TRUE(r.exists);
  EXPECT_NEAR(r.k, -lmin, 1e-10);
}

TEST(MinStiffness, PositiveDefiniteBMatchesGeneralizedEigenvalue) {
  Eigen::Matrix3d A, B;
  A << -1, 0.3, 0.2, 0.3, 0.5, 0.1, 0.2, 0.1, -0.2;
  B << 2, 0.5, 0, 0.5, 1, 0.2, 0, 0.2, 3;
  const double mu = Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix3d>(A, B).eigenvalues()[0];
  MinStiffnessResult r = min_stiffness_for_definiteness(A, B);
  ASSERT_TRUE(r.exists);
  EXPECT_NEAR(r.k, -mu, 1e-10);
}

TEST(MinStiffness, SingularBNeedsDefinitenessOnItsNullSpace) {
  Eigen::Matrix2d B = Eigen::Vector2d(0, 1).asDiagonal();
  MinStiffnessResult ok = min_stiffness_for_definiteness(Eigen::Vector2d(1, -3).asDiagonal().toDenseMatrix(), B);
  ASSERT_TRUE(ok.exists);
  EXPECT_NEAR(ok.k, 3, 1e-10);
  MinStiffnessResult no = min_stiffness_for_definiteness(Eigen::Vector2d(-1, 1).asDiagonal().toDenseMatrix(), B);
  EXPECT_FALSE(no.exists);
  EXPECT_EQ(no.message, "no k: A is not positive definite on the null space of B (lambda_min there = -1)");
  MinStiffnessResult zero = min_stiffness_for_definiteness(Eigen::Matrix2d::Identity(), B);
  EXPECT_TRUE(zero.exists);
  EXPECT_EQ(zero.k, 0);
}

TEST(Stability, ReducedHessianKeepsConstraintTangentMotions) {
  Eigen::Matrix2d H = Eigen::Vector2d(-1, 2).asDiagonal();
  Eigen::MatrixXd C(1, 2);
  C << 1, 0;
  const Eigen::MatrixXd R = reduced_hessian(H, C);
  ASSERT_EQ(R.rows(), 1);
  EXPECT_NEAR(R(0, 0), 2, 1e-14);
}

TEST(Stability, InvertedPendulumNeedsSpringAboveMgL) {
  // U = g m L cos q + k q^2 / 2: at q = 0 the stiffness is k - g (m = L = 1)
  toy::Chain chain{toy::pendulum({})};
  StaticModel model(chain, chain.info());
  Eigen::VectorXd p = chain.defaults();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(1);
  const Eigen::MatrixXd A = equilibrium_stiffness(model, q, p);
  MinStiffnessResult k = min_stiffness_for_definiteness(A, Eigen::MatrixXd::Identity(1, 1));
  EXPECT_NEAR(k.k, 9.81, 1e-10);
  p[model.param("k_joint")] = 9.81 * (1 + 1e-6);
  EXPECT_TRUE(analyse_stability(equilibrium_stiffness(model, q, p)).stable);
  p[model.param("k_joint")] = 9.81 * (1 - 1e-6);
  EXPECT_FALSE(analyse_stability(equilibrium_stiffness(model, q, p)).stable);
}

TEST(Stability, SmallestIdenticalStiffnessOfTwoLinkChain) {
  toy::Config c;
  c.length = {0.5, 0.4};
  c.link_mass = {1.0, 0.5};
  c.m = 2;
  toy::Chain chain(c);
  StaticModel model(chain, chain.info());
  Eigen::VectorXd p = chain.defaults();
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(2);
  const Eigen::MatrixXd A = equilibrium_stiffness(model, q, p);  // k_joint = 0: gravity only
  MinStiffnessResult k = min_stiffness_for_definiteness(A, Eigen::Matrix2d::Identity());
  ASSERT_TRUE(k.exists);
  p[model.param("k_joint")] = k.k * (1 + 1e-6);
  EXPECT_TRUE(analyse_stability(equilibrium_stiffness(model, q, p)).stable);
  p[model.param("k_joint")] = k.k * (1 - 1e-6);
  EXPECT_FALSE(analyse_stability(equilibrium_stiffness(model, q, p)).stable);
}

}  // namespace
}  // namespace sinew
