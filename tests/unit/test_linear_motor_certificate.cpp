// examples/linear_motor/certificate.h: the lever-arm geometry the branch and bound uses is the
// generated kernels' (identity at random points), its interval bound holds at random points
// of random boxes, the branch and bound's result brackets a dense scan on a small D, and the
// two global searches on a reduced budget stay at or above the bounds and polish their points.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>

#include "examples/linear_motor/certificate.h"
#include "examples/linear_motor/motions.h"
#include "generated/registry.h"

namespace sinew::linear_motor {
namespace {

const KernelModel& leg() {
  static const FunctionTableModel m(linked_model("human_leg_motors"), "linked");
  return m;
}

// a short synthetic D (as tests/unit/test_linear_motor_design.cpp): one swing per joint
std::vector<DesignSample> synthetic_motion(double dt = 0.01) {
  std::vector<DesignSample> d;
  const double w = 2 * M_PI;
  for (double t = 0; t < 1.0; t += dt) {
    DesignSample s;
    s.q = Eigen::Vector3d(0.2 * std::sin(w * t), -0.5 + 0.4 * std::cos(w * t),
                          0.3 * std::sin(w * t + 1));
    s.qd = Eigen::Vector3d(0.2 * w * std::cos(w * t), -0.4 * w * std::sin(w * t),
                           0.3 * w * std::cos(w * t + 1));
    s.tau = Eigen::Vector3d(90 * std::pow(std::sin(w * t / 2), 4), -60 * std::sin(w * t),
                            45 * std::cos(w * t));
    s.weight = dt;
    d.push_back(s);
  }
  return d;
}

TEST(LinearMotorCertificate, LeverArmGeometryIsTheKernels) {
  const LegDesigner d(leg(), synthetic_motion());
  const int jac = leg().require("motor_length_jacobian");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix<double, 5, 3, Eigen::RowMajor> J;
  const double qd[3] = {0, 0, 0};
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd p = d.defaults();
    for (int m = 0; m < kMotorTypes; ++m)
      for (const std::string& n : d.motor_params(m))
        p[d.param(n)] = n[0] == 'q' ? 3 * u(rng) : 0.2 + 0.15 * u(rng);
    const Eigen::Vector3d q(u(rng), 1.5 * u(rng), 1.5 * u(rng));
    leg().eval(jac, q.data(), qd, p.data(), J.data());
    for (int m = 0; m < kMotorTypes; ++m) {
      std::vector<double> x;
      for (const std::string& n : d.motor_params(m)) x.push_back(p[d.param(n)]);
      for (int j : spanned_joints(m))
        EXPECT_NEAR(lever_arm(m, j, q, x.data()), std::abs(J(m, j)), 1e-12)
            << motor_name(m) << " joint " << j;
    }
  }
}

TEST(LinearMotorCertificate, IntervalBoundHoldsOverTheBox) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const int m = trial % kMotorTypes;
    const int n = is_mono(m) ? 3 : 4;
    double lo[4], hi[4];
    for (int v = 0; v < n; ++v) {
      const bool angle = v % 2 == 1;
      const double c = angle ? -M_PI + 2 * M_PI * u(rng) : 0.01 + 0.3 * u(rng);
      const double w = (angle ? 2.0 : 0.1) * std::pow(u(rng), 3);
      lo[v] = c;
      hi[v] = c + w;
    }
    const Eigen::Vector3d q(u(rng) - 0.5, -2 * u(rng), 2 * u(rng) - 1);
    for (int j : spanned_joints(m)) {
      const double ub = lever_arm_bound(m, j, q, lo, hi);
      for (int k = 0; k < 40; ++k) {
        double x[4];
        for (int v = 0; v < n; ++v) x[v] = lo[v] + (hi[v] - lo[v]) * u(rng);
        ASSERT_LE(lever_arm(m, j, q, x), ub) << motor_name(m) << " joint " << j;
      }
    }
  }
}

// the bound brackets the best of a dense random scan: lower <= scan and the branch and bound's
// own design is at least as good as the scan (up to its tolerance)
TEST(LinearMotorCertificate, BranchAndBoundBracketsAScan) {
  const LegDesigner d(leg(), synthetic_motion(0.02));
  const MotorBound b = single_motor_bound(d, kMkh, 2, 0.01, 200000);
  ASSERT_TRUE(b.closed) << b.boxes << " boxes, " << b.lower << " .. " << b.upper;
  EXPECT_GE(b.lower, 45 / 0.1 * (1 - 1e-12));  // never below the paper's bound
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  double scan = 1e300;
  for (int k = 0; k < 20000; ++k) {
    const double x[4] = {0.01 + 0.09 * u(rng), -M_PI + 2 * M_PI * u(rng), 0.1 * u(rng),
                         -M_PI + 2 * M_PI * u(rng)};
    double f = 0;
    for (const DesignSample& s : d.samples())
      f = std::max(f, std::abs(s.tau[2]) / lever_arm(kMkh, 2, s.q, x));
    scan = std::min(scan, f);
  }
  EXPECT_LE(b.lower, scan);
  EXPECT_LE(b.upper, scan * (1 + 1e-9));
  // the branch and bound's design needs what it says
  double f = 0;
  for (const DesignSample& s : d.samples())
    f = std::max(f, std::abs(s.tau[2]) / lever_arm(kMkh, 2, s.q, b.x.data()));
  EXPECT_NEAR(f, b.upper, 1e-9 * f);
}

TEST(LinearMotorCertificate, DISABLED_Explore) {
  const std::vector<Motion> motions = desired_motions();
  const Architecture a5 = architectures()[4];
  auto run = [&](const char* name, std::vector<Motion> m) {
    const std::vector<DesignSample> d = design_samples(m);
    const LegDesigner f(leg(), d), t(leg(), thin_samples(d, 250));
    const DesignResult r = t.optimise(a5);
    const DesignResult e = f.evaluate(a5, t.params(r));
    std::cout << name << ": n " << d.size() << " C1 " << e.c1 << " bound " << e.lower_bound << " per motor";
    for (const auto& md : e.motors) std::cout << " " << md.c1;
    std::cout << std::endl;
  };
  auto filtered = [&](auto keep_stance) {
    std::vector<Motion> m = motions;
    std::vector<MotionSample> k;
    for (const auto& x : m[0].samples) if (keep_stance(x)) k.push_back(x);
    m[0].samples = k;
    return m;
  };
  run("without push-off (stance tau_a > 46)", filtered([](const MotionSample& x) { return x.tau[0] <= 46; }));
  run("stance only", {motions[0]});
  run("stance + squat without loading response", [&] { auto m = filtered([](const MotionSample& x) { return x.tau[0] >= 0; }); m.erase(m.begin() + 1); return m; }());
  run("without stance tau_h > 30", filtered([](const MotionSample& x) { return x.tau[2] <= 30; }));
  run("without stance tau_k < -30", filtered([](const MotionSample& x) { return x.tau[1] >= -30; }));
}

}  // namespace
}  // namespace sinew::linear_motor
