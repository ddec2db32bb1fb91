// runtime/analysis/periodic_orbit: the variational sensitivity matrix against finite
// differences of the flow, Newton's orbit against a closed form (a forced unstable
// oscillator), and a half-step orbit of the compensating-mass biped: its symmetry residual
// re-measured by an independent integration, and its monodromy eigenvalues.
#include <gtest/gtest.h>

#include <cmath>

#include "examples/vukobratovic/gait.h"
#include "runtime/analysis/periodic_orbit.h"

namespace sinew {
namespace {

// x'' = k^2 x + cos(t): unstable; its only 2 pi-periodic solution is x = -cos(t)/(1 + k^2)
VectorField forced_saddle(double k) {
  VectorField f;
  f.n = 2;
  f.eval = [k](double t, const Eigen::VectorXd& x, Eigen::VectorXd& xd, Eigen::MatrixXd* J) {
    xd.resize(2);
    xd << x[1], k * k * x[0] + std::cos(t);
    if (J) *J = (Eigen::Matrix2d() << 0, 1, k * k, 0).finished();
    return true;
  };
  return f;
}

TEST(PeriodicOrbit, ForcedSaddleClosedForm) {
  const double k = 0.7;
  const Orbit o = find_orbit(forced_saddle(k), 0, 2 * M_PI, Eigen::Matrix2d::Identity(),
                             Eigen::Vector2d(0.3, 0.2));
  ASSERT_TRUE(o.converged) << o.message;
  EXPECT_NEAR(o.x0[0], -1 / (1 + k * k), 1e-9);
  EXPECT_NEAR(o.x0[1], 0, 1e-9);
  // monodromy of a linear saddle: e^{+-2 pi k}
  EXPECT_NEAR(std::abs(o.eigenvalues[0]), std::exp(2 * M_PI * k), 1e-6 * std::exp(2 * M_PI * k));
  EXPECT_NEAR(std::abs(o.eigenvalues[1]), std::exp(-2 * M_PI * k), 1e-8);
}

class BipedOrbit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    biped_ = new vukobratovic::Biped(vukobratovic::biped_spec_path());
  }
  static void TearDownTestSuite() { delete biped_; }
  static vukobratovic::Biped* biped_;
};
vukobratovic::Biped* BipedOrbit::biped_ = nullptr;

TEST_F(BipedOrbit, SensitivityMatrixMatchesFiniteDifferences) {
  const double T = 0.7, am = 0.3;
  const VectorField f = biped_->half_step(T, am);
  const Eigen::VectorXd x0 = vukobratovic::forcing_guess(*biped_, T, am) * 0.5;
  const Flow flow = integrate_flow(f, 0, T, x0, true);
  ASSERT_TRUE(flow.ok) << flow.message;
  Eigen::MatrixXd fd(4, 4);
  // central differences: 1e-6 is below the flow tolerances' noise (error 1.8e-3), 1e-3
  // has truncation error 2.5e-3; 1e-5 and 1e-4 agree with S to 3e-4 of |S|
  const double h = 1e-5;
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(4);
    e[k] = h;
    const Flow a = integrate_flow(f, 0, T, x0 + e, false), b = integrate_flow(f, 0, T, x0 - e, false);
    fd.col(k) = (a.x - b.x) / (2 * h);
  }
  // the flow with sensitivities and without agree on x(T)
  const Flow plain = integrate_flow(f, 0, T, x0, false);
  EXPECT_LT((plain.x - flow.x).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_GT(flow.S.norm(), 2.0);  // unstable: S is far from the identity
  EXPECT_LT((flow.S - fd).lpNorm<Eigen::Infinity>(), 1e-5 * flow.S.lpNorm<Eigen::Infinity>()) << flow.S << "\n\n" << fd;
}

TEST_F(BipedOrbit, HalfStepSymmetryAndUnstableMonodromy) {
  const double T = 0.7, am = 0.3;
  const Eigen::MatrixXd D = vukobratovic::Biped::mirror();
  const Orbit o = find_orbit(biped_->half_step(T, am), 0, T, D,
                             vukobratovic::forcing_guess(*biped_, T, am));
  ASSERT_TRUE(o.converged) << o.message;
  EXPECT_LT(o.residual, 1e-8);
  // independent re-integration (no sensitivities, tighter tolerances)
  FlowOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-13;
  const Flow again = integrate_flow(biped_->half_step(T, am), 0, T, o.x0, false, tight);
  ASSERT_TRUE(again.ok);
  EXPECT_LT((again.x - D * o.x0).lpNorm<Eigen::Infinity>(), 1e-7);
  // psi and theta' start at zero on the symmetric orbit (time-reversal symmetry)
  EXPECT_LT(std::abs(o.x0[0]), 1e-6);
  EXPECT_LT(std::abs(o.x0[3]), 1e-6);
  // the repeatable step is unstable: a real eigenvalue beyond 1, and the half-step map is
  // volume preserving (the reduced system is Lagrangian): det(D S) = det(D) det(S) = 1
  EXPECT_GT(std::abs(o.eigenvalues[0]), 1.5);
  EXPECT_NEAR(std::abs(o.monodromy.determinant()), 1.0, 1e-6);
  // the gait keeps the foot loaded and needs some friction
  const vukobratovic::GaitMeasures g = vukobratovic::measure(*biped_, T, am, o.x0, 41);
  EXPECT_GT(g.min_normal, 0);
  EXPECT_GT(g.friction, 0.01);
  EXPECT_LT(g.friction, 2);
  EXPECT_NEAR(g.speed, 2 * 0.8 * std::sin(am / 2) / T, 1e-12);
}

}  // namespace
}  // namespace sinew
