// Runtime dynamics: CVODE simulation of passive chains and a closed four-bar (energy and
// constraint drift), and the hybrid events (impact of a falling mass, lift-off).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "runtime/dynamics/assembly.h"
#include "runtime/dynamics/simulate.h"
#include "tests/support/toy_dynamics.h"

namespace sinew {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> v) {
  VectorXd x(static_cast<int>(v.size()));
  int i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

std::vector<double> grid(double t1, int n) {
  std::vector<double> t;
  for (int i = 0; i <= n; ++i) t.push_back(t1 * i / n);
  return t;
}

double max_energy_drift(const Trajectory& tr) {
  double drift = 0;
  const double e0 = tr.samples.front().energy, scale = std::abs(e0) + tr.samples.front().kinetic;
  for (const auto& s : tr.samples) drift = std::max(drift, std::abs(s.energy - e0) / scale);
  return drift;
}

TEST(DynamicsRuntimeSimulate, FiveLinkChainConservesEnergyOverTenSeconds) {
  toy::PlanarTree tree(toy::chain({0.5, 0.4, 0.45, 0.3, 0.35}, {1.0, 0.8, 1.2, 0.6, 0.7}));
  DynamicModel m(tree);
  SimulationOptions opt;
  opt.integrator = Integrator::Adams;
  opt.stabilisation = Stabilisation::None;
  opt.rtol = opt.atol = 1e-12;
  const Trajectory tr = simulate(m, vec({-0.3, 0.5, -0.4, 0.8, 0.2}), vec({1, 0, -1, 0.5, 0}),
                                 m.default_params(), {}, grid(10, 100), opt);
  ASSERT_TRUE(tr.completed) << tr.message;
  ASSERT_EQ(tr.samples.size(), 101u);
  EXPECT_DOUBLE_EQ(tr.samples.back().t, 10);
  const double drift = max_energy_drift(tr);
  std::cout << "5-link chain, Adams rtol 1e-12: max relative energy drift " << drift << ", "
            << tr.steps << " steps\n";
  EXPECT_LT(drift, 1e-8);
}

TEST(DynamicsRuntimeSimulate, ClosedFourBarConservesEnergyAndStaysOnTheLoop) {
  toy::PlanarTree tree(toy::four_bar(1.0, 2.5, 2.0, 2.5));
  DynamicModel m(tree);
  const VectorXd p = m.default_params();
  const AssemblyResult as = assemble(m, vec({0.3, 0.7, -1.5}), p, {0});
  ASSERT_TRUE(as.converged) << as.message;
  const MatrixXd J = m.constraint_jacobian(as.q, p);
  const VectorXd qd = Eigen::FullPivLU<MatrixXd>(J).kernel().normalized() * 3.0;
  SimulationOptions opt;  // BDF + projection
  opt.rtol = opt.atol = 1e-12;
  int calls = 0;
  opt.progress = [&](double, const VectorXd&, const VectorXd&) { return ++calls > 0; };
  const Trajectory tr = simulate(m, as.q, qd, p, {}, grid(10, 200), opt);
  ASSERT_TRUE(tr.completed) << tr.message;
  EXPECT_EQ(calls, 201);
  double phi = 0, vel = 0;
  for (const auto& s : tr.samples) {
    phi = std::max(phi, s.constraint_residual);
    vel = std::max(vel, s.velocity_residual);
  }
  const double drift = max_energy_drift(tr);
  std::cout << "four-bar, BDF + projection rtol 1e-12: max relative energy drift " << drift
            << ", max |Phi| " << phi << ", max |J qd| " << vel << ", " << tr.steps << " steps\n";
  EXPECT_LT(drift, 1e-8);
  EXPECT_LT(phi, 1e-9);
  EXPECT_LT(vel, 1e-9);
  // the crank turns over: a Grashof crank-rocker
  EXPECT_GT(std::abs(tr.samples.back().q[0] - as.q[0]), 1.0);
}

TEST(DynamicsRuntimeSimulate, FallingMassHitsTheGroundAtTheKnownTime) {
  toy::PlanarTree tree(toy::point_mass(1.5));
  DynamicModel m(tree);
  const double h = 1.2, g = 9.81, t_hit = std::sqrt(2 * h / g);
  SimulationOptions opt;
  opt.rtol = opt.atol = 1e-12;
  const Trajectory tr =
      simulate(m, vec({0.1, h}), vec({0.4, 0}), m.default_params(), {}, grid(1.0, 10), opt);
  ASSERT_TRUE(tr.completed) << tr.message;
  ASSERT_EQ(tr.events.size(), 1u);
  const SimulationEvent& e = tr.events[0];
  EXPECT_EQ(e.kind, SimulationEvent::Kind::Impact);
  EXPECT_EQ(e.contact, 0);
  EXPECT_NEAR(e.t, t_hit, 1e-9);
  EXPECT_NEAR(e.kinetic_before, 0.5 * 1.5 * (0.16 + 2 * g * h), 1e-8);
  EXPECT_NEAR(e.kinetic_after, 0, 1e-20);
  EXPECT_EQ(e.after, std::vector<int>{0});
  EXPECT_EQ(e.message.rfind(
                "impact of 'contact 0' at t = 0.495: contacts now 'contact 0' (outcome 1 of 1)", 0),
            0u)
      << e.message;
  // it rests where it landed
  const TrajectorySample& last = tr.samples.back();
  EXPECT_NEAR(last.q[0], 0.1 + 0.4 * t_hit, 1e-9);
  EXPECT_NEAR(last.q[1], 0, 1e-12);
  EXPECT_LT(last.qd.norm(), 1e-12);
  EXPECT_EQ(last.contacts, std::vector<int>{0});
}

TEST(DynamicsRuntimeSimulate, LiftOffWhenThePushExceedsTheWeight) {
  toy::PlanarTree tree(toy::point_mass(2.0));
  DynamicModel m(tree);
  const double g = 9.81;
  // upward force 2 m g t: the normal force m g (1 - 2 t) crosses zero at t = 0.5
  const Controller push = [&](double t, const VectorXd&, const VectorXd&) {
    return vec({0, 2 * 2.0 * g * t});
  };
  SimulationOptions opt;
  opt.rtol = opt.atol = 1e-12;
  const Trajectory tr = simulate(m, vec({0, 0}), vec({0, 0}), m.default_params(), ContactSet{{0}},
                                 grid(0.8, 8), opt, push);
  ASSERT_TRUE(tr.completed) << tr.message;
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(tr.events[0].kind, SimulationEvent::Kind::LiftOff);
  EXPECT_NEAR(tr.events[0].t, 0.5, 1e-9);
  EXPECT_TRUE(tr.events[0].after.empty());
  // after lift-off: y'' = g (2 t - 1), so y(0.8) = g (0.8^3 - 0.5^3) / 3 - g (0.8 - 0.5)^2 / 2 ...
  const double T = 0.8, t0 = 0.5;
  const double y =
      g * ((T * T * T - t0 * t0 * t0) / 3 - t0 * t0 * (T - t0)) - g * (T - t0) * (T - t0) / 2;
  EXPECT_NEAR(tr.samples.back().q[1], y, 1e-9);
  EXPECT_TRUE(tr.samples.back().contacts.empty());
}

TEST(DynamicsRuntimeSimulate, CancelsAndRejectsBadOptions) {
  toy::PlanarTree tree(toy::point_mass(1.0));
  DynamicModel m(tree);
  SimulationOptions opt;
  opt.progress = [](double t, const VectorXd&, const VectorXd&) { return t < 0.25; };
  const Trajectory tr =
      simulate(m, vec({0, 5}), vec({0, 0}), m.default_params(), {}, grid(1, 10), opt);
  EXPECT_FALSE(tr.completed);
  EXPECT_EQ(tr.samples.size(), 4u);
  EXPECT_EQ(tr.message, "cancelled by the progress callback at t = 0.3");
  opt.integrator = Integrator::Adams;
  try {
    simulate(m, vec({0, 5}), vec({0, 0}), m.default_params(), {}, grid(1, 10), opt);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "simulate: CVODE projects onto the constraint manifold only with BDF; use "
                 "Integrator::Bdf or Stabilisation::Baumgarte");
  }
  EXPECT_THROW(simulate(m, vec({0, 5}), vec({0, 0}), m.default_params(), {}, {1.0, 0.5}),
               std::invalid_argument);
}

}  // namespace
}  // namespace sinew
