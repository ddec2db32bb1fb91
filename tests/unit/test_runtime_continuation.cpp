// Continuation: known curves, a fold (x^2 + lambda = 0), a pitchfork branch point, the
// toy pendulum's cable-length sweep and its imperfect-buckling fold in the tip mass.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/analysis/continuation.h"
#include "tests/support/toy_models.h"

namespace sinew {
namespace {

// G(x, lambda) = f(x, lambda) for scalar x, with its derivatives.
ParametricSystem scalar(std::function<double(double, double)> G, std::function<double(double, double)> Gx,
                        std::function<double(double, double)> Gl) {
  ParametricSystem s;
  s.n = 1;
  s.residual = [G](const Eigen::VectorXd& x, double l, Eigen::VectorXd& F) { F[0] = G(x[0], l); };
  s.jacobian = [Gx](const Eigen::VectorXd& x, double l, Eigen::MatrixXd& J) { J(0, 0) = Gx(x[0], l); };
  s.dlambda = [Gl](const Eigen::VectorXd& x, double l, Eigen::VectorXd& d) { d[0] = Gl(x[0], l); };
  return s;
}

ParametricSystem fold() {  // x^2 + lambda = 0: limit point at (0, 0)
  return scalar([](double x, double l) { return x * x + l; }, [](double x, double) { return 2 * x; },
                [](double, double) { return 1.0; });
}

TEST(Continuation, NaturalSweepReproducesSqrt) {
  ParametricSystem s = scalar([](double x, double l) { return x * x - l; },
                              [](double x, double) { return 2 * x; }, [](double, double) { return -1.0; });
  int calls = 0;
  Curve c = sweep_natural(s, Eigen::VectorXd::Constant(1, 1.3), 1.0, 4.0, 12, {},
                          [&](int, double) { return ++calls > 0; });
  ASSERT_TRUE(c.completed) << c.message;
  ASSERT_EQ(c.points.size(), 13u);
  EXPECT_EQ(calls, 13);
  for (const auto& pt : c.points) EXPECT_NEAR(pt.x[0], std::sqrt(pt.lambda), 1e-12);
  EXPECT_EQ(c.points.back().lambda, 4.0);
}

TEST(Continuation, NaturalSweepStopsAtAFoldAndSaysSo) {
  Curve c = sweep_natural(fold(), Eigen::VectorXd::Constant(1, 1.0), -1.0, 1.0, 10);
  EXPECT_FALSE(c.completed);
  EXPECT_LE(c.points.back().lambda, 0.0);
  EXPECT_EQ(c.message.rfind("stopped at ", 0), 0u) << c.message;
  EXPECT_NE(c.message.find("a limit point may lie in between"), std::string::npos);
}

TEST(Continuation, ArclengthPassesAndLocatesTheFold) {
  Curve c = trace_arclength(fold(), Eigen::VectorXd::Constant(1, 1.0), -1.0, 1.0);
  ASSERT_EQ(c.limit_points.size(), 1u) << c.message;
  EXPECT_NEAR(c.limit_points[0].lambda, 0.0, 1e-10);
  EXPECT_NEAR(c.limit_points[0].x[0], 0.0, 1e-5);
  EXPECT_TRUE(c.branch_points.empty());
  EXPECT_FALSE(c.completed);
  EXPECT_EQ(c.message, "the curve turned back past the start value -1 after 1 limit point(s)");
  for (const auto& pt : c.points) EXPECT_NEAR(pt.x[0] * pt.x[0] + pt.lambda, 0.0, 1e-9);
  EXPECT_LT(c.points.back().x[0], 0.0);  // came back on the other branch
}

TEST(Continuation, ArclengthDetectsPitchforkBranchPoint) {
  // lambda x - x^3 = 0 along the trivial branch x = 0: G_x = lambda changes sign at 0
  ParametricSystem s = scalar([](double x, double l) { return l * x - x * x * x; },
                              [](double x, double l) { return l - 3 * x * x; },
                              [](double x, double) { return x; });
  Curve c = trace_arclength(s, Eigen::VectorXd::Zero(1), -1.0, 1.1);
  ASSERT_TRUE(c.completed) << c.message;
  ASSERT_EQ(c.branch_points.size(), 1u);
  EXPECT_NEAR(c.branch_points[0].lambda, 0.0, 1e-10);
  EXPECT_TRUE(c.limit_points.empty());
  EXPECT_EQ(c.points.back().lambda, 1.1);
}

TEST(Continuation, ProgressCanCancel) {
  Curve c = trace_arclength(fold(), Eigen::VectorXd::Constant(1, 1.0), -1.0, 1.0, {},
                            [](int point, double) { return point < 3; });
  EXPECT_EQ(c.points.size(), 4u);
  EXPECT_EQ(c.message, "cancelled");
}

// Pendulum held by an inextensible cable l = 0.3 + 0.05 q: q = (L - 0.3) / 0.05,
// F = g sin q / 0.05, for any sweep of L.
class LengthSweep : public ::testing::Test {
 protected:
  toy::Chain chain{toy::pendulum({toy::moment_arm("b", true, 0.3, {0.05})})};
  StaticModel model{chain, chain.info()};
  EquilibriumInput base{chain.defaults(), Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Zero(1), {}};
  void check(const SweepResult& r) {
    ASSERT_TRUE(r.completed) << r.message;
    EXPECT_EQ(r.quantity, "length of cable 'b'");
    for (const auto& pt : r.points) {
      const double q = (pt.value - 0.3) / 0.05;
      EXPECT_NEAR(pt.equilibrium.q[0], q, 1e-12);
      EXPECT_NEAR(pt.equilibrium.tensions[0].tension, 9.81 * std::sin(q) / 0.05, 1e-9);
      EXPECT_TRUE(pt.equilibrium.valid) << pt.equilibrium.message;
    }
    EXPECT_NEAR(r.points.back().value, 0.34, 1e-15);
  }
};

TEST_F(LengthSweep, NaturalMatchesClosedForm) {
  SweepResult r = sweep_equilibrium(model, base, SweepQuantity::cable_length(model, "b"), 0.301, 0.34, 8);
  EXPECT_EQ(r.points.size(), 9u);
  check(r);
}

TEST_F(LengthSweep, ArclengthMatchesClosedForm) {
  check(trace_equilibrium(model, base, SweepQuantity::cable_length(model, "b"), 0.301, 0.34));
}

TEST_F(LengthSweep, SweepingACableForceIsRefused) {
  try {
    SweepQuantity::parameter(model, "F_b");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "parameter 'F_b' is the tension of inextensible cable 'b', an unknown "
                           "of the equilibrium: sweep its length instead");
  }
}

TEST(EquilibriumFold, ImperfectBucklingInTipMass) {
  // U = g m cos q + K/2 (l0 + r q - lv)^2: equilibria m(q) = K r (r q - d) / (g sin q),
  // d = lv - l0, have a minimum m* on q in (-pi, 0) where r sin q = (r q - d) cos q.
  const double K = 1000, r = 0.05, d = 0.01, g = 9.81;
  toy::Cable a = toy::moment_arm("a", false, 0.3, {r}, K, 0.3 + d);
  a.tension_only = false;
  toy::Chain chain{toy::pendulum({a})};
  StaticModel model(chain, chain.info());
  double lo = -3.0, hi = -0.05;  // bisection for q*: h(q) = r sin q - (r q - d) cos q
  auto h = [&](double q) { return r * std::sin(q) - (r * q - d) * std::cos(q); };
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (h(mid) * h(lo) > 0 ? lo : hi) = mid;
  }
  const double qs = 0.5 * (lo + hi), ms = K * r * (r * qs - d) / (g * std::sin(qs));

  EquilibriumInput base{chain.defaults(), Eigen::VectorXd(0), Eigen::VectorXd::Constant(1, -0.1), {}};
  SweepOptions opt;
  opt.stability = true;
  SweepResult res = trace_equilibrium(model, base, SweepQuantity::parameter(model, "m"), 0.8, 0.1, opt);
  ASSERT_EQ(res.limit_points.size(), 1u) << res.message;
  EXPECT_NEAR(res.limit_points[0].lambda, ms, 1e-9 * ms);
  EXPECT_NEAR(res.limit_points[0].x[0], qs, 1e-4);
  EXPECT_EQ(res.message, "the curve turned back past the start value 0.8 after 1 limit point(s)");
  // the stiffness K r^2 - g m cos q vanishes at the fold: stability flips across it
  const int k = res.limit_points[0].after_point;
  ASSERT_TRUE(res.points[k].stability && res.points[k + 1].stability);
  EXPECT_NE(res.points[0].stability->stable, res.points.back().stability->stable);
  for (const auto& pt : res.points) {
    const double q = pt.equilibrium.q[0];
    EXPECT_NEAR(pt.value, K * r * (r * q - d) / (g * std::sin(q)), 1e-9);
  }
}

}  // namespace
}  // namespace sinew
