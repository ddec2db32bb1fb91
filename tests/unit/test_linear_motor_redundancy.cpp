// Four-motor designs of examples/linear_motor/redundancy.h on a synthetic D: both force
// distributions must produce the joint torques; the minimax one must never need more force
// than the least-squares one or than any three of the four motors alone, and the least-squares
// one never more sum F^2; the exact 1-D minimax must match a brute-force scan; the exact
// gradients must match central differences; and an optimised four-motor design must not be
// worse than the three-motor design it starts from.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "examples/linear_motor/redundancy.h"
#include "generated/registry.h"
#include "tests/unit/linear_motor_synthetic.h"

namespace sinew::linear_motor {
namespace {

const KernelModel& leg() {
  static const FunctionTableModel m(linked_model("human_leg_motors"), "linked");
  return m;
}

std::vector<DesignSample> cycle() { return testing::synthetic_cycle(0.01, 0.6, -0.4); }

// kernel parameters near the defaults, perturbed (fixed seed)
Eigen::VectorXd perturbed(const LegDesigner& d, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  Eigen::VectorXd p = d.defaults();
  for (int m = 0; m < kMotorTypes; ++m)
    for (const std::string& n : d.motor_params(m)) p[d.param(n)] *= 1 + u(rng);
  return p;
}

TEST(LinearMotorRedundancy, FiveFourMotorSets) {
  const std::vector<RedundantArchitecture> r = redundant_architectures();
  ASSERT_EQ(r.size(), 5u);
  EXPECT_EQ(r[0].label(), "Ma, Mak, Mk, Mkh");
  EXPECT_EQ(r[2].label(), "Ma, Mak, Mkh, Mh");
  const LegDesigner base(leg(), cycle());
  const RedundantDesigner d(base);
  // ankle 90 / (2 x 0.1) with Ma and Mak; knee and hip have two motors each
  EXPECT_NEAR(d.lower_bound(r[2]), 450, 1e-9);
  // the hip has Mkh alone: 45 / 0.1
  EXPECT_NEAR(d.lower_bound(r[0]), 450, 1e-9);
  EXPECT_NEAR(d.lower_bound(r[4]), 900, 1e-9);  // Mak alone at the ankle
}

TEST(LinearMotorRedundancy, MinimaxStepMatchesAScan) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Vector4d f0, n;
    for (int i = 0; i < 4; ++i) f0[i] = 100 * g(rng), n[i] = g(rng);
    if (trial % 10 == 0) n[trial % 4] = 0;  // a motor the null space does not move
    const MinimaxStep s = minimax_step(f0, n);
    EXPECT_NEAR(s.value, (f0 + s.t * n).cwiseAbs().maxCoeff(), 1e-9);
    // brute force over a wide interval (the optimum is within reach of the crossings
    // |f0_i + t n_i| = 0), for all four motors and for the moved ones only (n_i != 0)
    auto moved_peak = [&](double t) {
      double g = 0;
      for (int i = 0; i < 4; ++i)
        if (n[i] != 0) g = std::max(g, std::abs(f0[i] + t * n[i]));
      return g;
    };
    double scan = 1e300, scan_moved = 1e300;
    const double T = 4 * f0.cwiseAbs().maxCoeff() / n.cwiseAbs().maxCoeff(), h = T / 2e5;
    for (double t = -T; t <= T; t += h) {
      scan = std::min(scan, (f0 + t * n).cwiseAbs().maxCoeff());
      scan_moved = std::min(scan_moved, moved_peak(t));
    }
    const double slack = n.cwiseAbs().maxCoeff() * h;
    EXPECT_LE(s.value, scan + 1e-9) << trial;
    EXPECT_GE(s.value, scan - slack) << trial;
    EXPECT_LE(moved_peak(s.t), scan_moved + 1e-9) << trial;
    EXPECT_GE(moved_peak(s.t), scan_moved - slack) << trial;
  }
}

TEST(LinearMotorRedundancy, DistributionsProduceTheTorquesAndBeatEveryThreeMotorSplit) {
  const LegDesigner base(leg(), cycle());
  const RedundantDesigner d(base);
  const KernelModel& k = leg();
  const int jac = k.require("motor_length_jacobian");
  Eigen::Matrix<double, kMotorTypes, 3, Eigen::RowMajor> J;
  const double qd0[3] = {0, 0, 0};
  int compared = 0;
  for (unsigned seed : {1u, 2u, 3u}) {
    const Eigen::VectorXd p = perturbed(base, seed);
    for (const RedundantArchitecture& a : redundant_architectures())
      for (const DesignSample& s : base.samples()) {
        k.eval(jac, s.q.data(), qd0, p.data(), J.data());
        LeverArms A;
        for (int i = 0; i < 4; ++i) A.col(i) = J.row(a.motors[static_cast<size_t>(i)]).transpose();
        EXPECT_LT((A * null_vector(A)).norm(), 1e-12);
        const Eigen::Vector4d ls = least_squares_forces(A, s.tau), mm = minimax_forces(A, s.tau);
        ASSERT_LT((A * ls - s.tau).norm(), 1e-9) << a.label();
        ASSERT_LT((A * mm - s.tau).norm(), 1e-9) << a.label();
        EXPECT_LE(mm.cwiseAbs().maxCoeff(), ls.cwiseAbs().maxCoeff() + 1e-9);
        for (int drop = 0; drop < 4; ++drop) {  // the three other motors alone
          Eigen::Matrix3d B;
          for (int i = 0, c = 0; i < 4; ++i)
            if (i != drop) B.col(c++) = A.col(i);
          if (std::abs(B.determinant()) < 1e-8) continue;  // that triple cannot
          const Eigen::Vector3d f3 = B.partialPivLu().solve(s.tau);
          EXPECT_LE(mm.cwiseAbs().maxCoeff(), f3.cwiseAbs().maxCoeff() + 1e-9) << a.label();
          EXPECT_LE(ls.squaredNorm(), f3.squaredNorm() * (1 + 1e-12) + 1e-12) << a.label();
          ++compared;
        }
      }
  }
  EXPECT_GT(compared, 3 * 5 * 100 * 3);
}

TEST(LinearMotorRedundancy, ExactGradientsAgreeWithDifferences) {
  const LegDesigner base(leg(), cycle());
  const RedundantDesigner d(base);
  for (const RedundantArchitecture& a : redundant_architectures()) {
    EXPECT_LT(d.gradient_error(a, perturbed(base, 5), Distribution::kLeastSquares), 1e-5)
        << a.label();
    EXPECT_LT(d.gradient_error(a, perturbed(base, 5), Distribution::kMinimax), 1e-5)
        << a.label();
  }
}

TEST(LinearMotorRedundancy, FourMotorsNeedNoMoreForceThanThree) {
  // architecture 5 (Ma, Mak, Mkh) optimised, then extended by Mh
  DesignOptions o;
  o.starts = 1;
  const LegDesigner base(leg(), cycle(), o);
  const DesignResult three = base.optimise(architectures()[4]);
  ASSERT_FALSE(three.motors.empty()) << three.message;
  const RedundantDesigner d(base);
  const RedundantArchitecture a = redundant_architectures()[2];  // Ma, Mak, Mkh, Mh
  const RedundantResult mm = d.optimise(a, Distribution::kMinimax, {three});
  ASSERT_EQ(mm.motors.size(), 4u) << mm.message;
  EXPECT_EQ(mm.start_from, "5");
  // the start already needs no more than architecture 5 (Mh may stay idle); the optimum is
  // no worse than its start and respects the bound
  EXPECT_LE(mm.start_c1, three.c1 + 1e-6);
  EXPECT_LE(30000 * mm.c1 + mm.c2, 30000 * mm.start_c1 + mm.start_c2 + 1e-6);
  EXPECT_GE(mm.c1, mm.lower_bound * (1 - 1e-9));
  EXPECT_GT(mm.min_rank_margin, 0);
  const RedundantResult ls = d.optimise(a, Distribution::kLeastSquares, {three});
  ASSERT_EQ(ls.motors.size(), 4u) << ls.message;
  EXPECT_LE(30000 * ls.c1 + ls.c2, 30000 * ls.start_c1 + ls.start_c2 + 1e-6);
  // re-evaluation reproduces the result
  const RedundantResult e = d.evaluate(a, d.params(mm), Distribution::kMinimax);
  EXPECT_NEAR(e.c1, mm.c1, 1e-9 * mm.c1);
  std::printf("synthetic D: architecture 5 C1 = %.1f N; + Mh: minimax C1 = %.1f N (start %.1f), "
              "least squares C1 = %.1f N; bound %.1f N\n",
              three.c1, mm.c1, mm.start_c1, ls.c1, mm.lower_bound);
}

}  // namespace
}  // namespace sinew::linear_motor
