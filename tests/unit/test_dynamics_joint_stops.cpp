// Joint ranges as stops in the simulator (runtime/dynamics/joint_stops.h): a uniform bar
// (m = 1 kg, l = 0.5 m, I about the pivot m l^2 / 3, q = 0 horizontal) released
// horizontally falls onto a stop at q = -0.5 rad, where energy conservation gives its kinetic
// energy m g (l / 2) sin 0.5. The run ends there naming the joint (StopAction::End), or the
// bar rebounds with qd+ = -e qd- (kinetic energy times e^2) until it is slower than
// rest_speed and is held; held, the stop carries gravity's moment m g (l / 2) cos 0.5 less
// any applied torque, and a torque ramp k t releases it at t = m g (l / 2) cos 0.5 / k.
// The impact keeps an active ground contact closed (a three-link chain with its tip pinned).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "runtime/dynamics/joint_stops.h"
#include "runtime/dynamics/simulate.h"
#include "tests/support/toy_dynamics.h"

namespace sinew {
namespace {

using Eigen::VectorXd;

constexpr double kG = 9.81, kStop = -0.5;
const double kKineticAtStop = 1.0 * kG * 0.25 * std::sin(0.5);
const double kGravityMomentAtStop = 1.0 * kG * 0.25 * std::cos(0.5);  // N m, onto the stop

struct Bar {
  toy::PlanarTree tree{toy::chain({0.5}, {1.0})};
  DynamicModel model{tree};
  VectorXd p = model.default_params();

  Trajectory run(StopAction action, double e, const std::vector<double>& times,
                 const Controller& control = {}) {
    SimulationOptions opt;
    opt.rtol = opt.atol = 1e-11;
    opt.stops.lower = VectorXd::Constant(1, kStop);
    opt.stops.upper = VectorXd::Constant(1, std::numeric_limits<double>::infinity());
    opt.stops.names = {"q1"};
    opt.stops.action = {action};
    opt.stops.restitution = {e};
    return simulate(model, VectorXd::Zero(1), VectorXd::Zero(1), p, {}, times, opt, control);
  }
};

const std::vector<double> kTimes = {0, 0.25, 0.5, 0.75, 1.0};

TEST(DynamicsJointStops, LeavingTheRangeEndsTheRunNamingTheJoint) {
  Bar bar;
  const Trajectory tr = bar.run(StopAction::End, 0, kTimes);
  EXPECT_FALSE(tr.completed);
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(tr.events[0].kind, SimulationEvent::Kind::StopEnd);
  EXPECT_NEAR(tr.events[0].kinetic_before, kKineticAtStop, 1e-8);
  EXPECT_NE(tr.message.find("'q1' lower stop -0.5 reached"), std::string::npos) << tr.message;
  EXPECT_NEAR(tr.samples.back().q[0], kStop, 1e-8);  // the last sample is at the stop

  SimulationOptions bad;
  bad.stops.lower = VectorXd::Constant(1, 1.0);
  bad.stops.upper = VectorXd::Constant(1, 0.0);
  bad.stops.names = {"q1"};
  EXPECT_THROW(simulate(bar.model, VectorXd::Zero(1), VectorXd::Zero(1), bar.p, {}, kTimes, bad),
               std::invalid_argument);
  bad.stops.upper[0] = 2;
  bad.stops.action = {StopAction::Restitution};
  bad.stops.restitution = {1.5};
  EXPECT_THROW(simulate(bar.model, VectorXd::Zero(1), VectorXd::Zero(1), bar.p, {}, kTimes, bad),
               std::invalid_argument);
}

TEST(DynamicsJointStops, RestitutionBouncesUntilTheBarRestsHeldOnTheStop) {
  Bar bar;
  const Trajectory tr = bar.run(StopAction::Restitution, 0.5, kTimes);
  ASSERT_TRUE(tr.completed) << tr.message;
  ASSERT_GE(tr.events.size(), 2u) << tr.message;
  const SimulationEvent& first = tr.events[0];
  EXPECT_EQ(first.kind, SimulationEvent::Kind::StopImpact);
  EXPECT_NEAR(first.kinetic_before, kKineticAtStop, 1e-8);
  EXPECT_NEAR(first.kinetic_after, 0.25 * kKineticAtStop, 1e-8);  // e^2
  EXPECT_NEAR(first.velocity_after, -0.5 * first.velocity_before, 1e-9);
  EXPECT_FALSE(first.held);
  // the impulse stops the bar and sends it back: I (qd+ - qd-), I = m l^2 / 3
  EXPECT_NEAR(first.impulse, 0.25 / 3 * (first.velocity_after - first.velocity_before), 1e-9);
  // the flight between two impacts conserves energy: back at the stop at the speed it left
  EXPECT_NEAR(tr.events[1].kinetic_before, first.kinetic_after, 1e-8);
  for (const TrajectorySample& s : tr.samples) EXPECT_GE(s.q[0], kStop - 1e-8);
  // the bounces shrink by e until one is slower than rest_speed: that one is held
  const SimulationEvent& last = tr.events.back();
  EXPECT_EQ(last.kind, SimulationEvent::Kind::StopImpact);
  EXPECT_TRUE(last.held);
  EXPECT_LT(std::fabs(last.velocity_before) * 0.5, 1e-3);
  std::cout << "bar on a stop, e = 0.5: " << tr.events.size() << " impacts, held from t = "
            << last.t << "; " << tr.message << '\n';
  const TrajectorySample& end = tr.samples.back();
  EXPECT_NEAR(end.q[0], kStop, 1e-12);
  EXPECT_NEAR(end.qd[0], 0, 1e-12);
  ASSERT_EQ(end.held.size(), 1u);
  EXPECT_NEAR(end.stop_reactions[0], kGravityMomentAtStop, 1e-9);

  // plastic: one impact, held from there on
  const Trajectory plastic = bar.run(StopAction::Plastic, 0, kTimes);
  ASSERT_TRUE(plastic.completed) << plastic.message;
  ASSERT_EQ(plastic.events.size(), 1u);
  EXPECT_NEAR(plastic.events[0].kinetic_before, kKineticAtStop, 1e-8);
  EXPECT_EQ(plastic.events[0].kinetic_after, 0);
  EXPECT_TRUE(plastic.events[0].held);
  EXPECT_NE(plastic.events[0].message.find("held on the stop"), std::string::npos);
}

TEST(DynamicsJointStops, AHeldStopCarriesGravityLessTheTorqueAndReleasesWhenItWouldPull) {
  Bar bar;
  constexpr double k = 2;  // N m / s: the applied torque k t lifts the bar
  const double release = kGravityMomentAtStop / k;  // 1.076 s
  std::vector<double> times;
  for (int i = 0; i <= 30; ++i) times.push_back(0.05 * i);
  const Trajectory tr = bar.run(StopAction::Plastic, 0, times, [](double t, const VectorXd&,
                                                                  const VectorXd&) {
    return VectorXd::Constant(1, k * t);
  });
  ASSERT_TRUE(tr.completed) << tr.message;
  ASSERT_EQ(tr.events.size(), 2u) << tr.message;
  EXPECT_EQ(tr.events[0].kind, SimulationEvent::Kind::StopImpact);
  EXPECT_TRUE(tr.events[0].held);
  EXPECT_EQ(tr.events[1].kind, SimulationEvent::Kind::StopRelease);
  EXPECT_NEAR(tr.events[1].t, release, 1e-7);
  int held = 0;
  for (const TrajectorySample& s : tr.samples) {
    if (s.t <= tr.events[0].t || s.t >= release) {
      EXPECT_TRUE(s.held.empty()) << s.t;
      continue;
    }
    ++held;
    ASSERT_EQ(s.held.size(), 1u) << s.t;
    EXPECT_NEAR(s.q[0], kStop, 1e-12);
    EXPECT_NEAR(s.stop_reactions[0], kGravityMomentAtStop - k * s.t, 1e-9) << s.t;
  }
  EXPECT_GE(held, 5);
  EXPECT_GT(tr.samples.back().q[0], kStop + 1e-3);  // lifted off the stop
  EXPECT_GT(tr.samples.back().qd[0], 0);
}

// Three bars of 0.5 m from the ground origin with the tip pinned on the ground (height
// 0.5 (sin a1 + sin a2 + sin a3) = 0, a the absolute angles): a one-dof linkage, at the
// configuration q1 = 1.2, q2 = -2.0 where the tip is on the ground.
struct PinnedLinkage {
  toy::PlanarTree tree{[] {
    toy::TreeConfig cfg = toy::chain({0.5, 0.5, 0.5}, {1, 1, 1});
    cfg.contacts = {{"tip", 2, {0.5, 0}}};
    return cfg;
  }()};
  DynamicModel model{tree};
  VectorXd p = model.default_params();
  VectorXd q = [] {
    const double q1 = 1.2, q2 = -2.0, a3 = std::asin(-(std::sin(q1) + std::sin(q1 + q2)));
    return (VectorXd(3) << q1, q2, a3 - (q1 + q2)).finished();
  }();
};

TEST(DynamicsJointStops, TheStopImpactKeepsTheActiveGroundContactClosed) {
  const PinnedLinkage linkage;
  const DynamicModel& model = linkage.model;
  const VectorXd &p = linkage.p, &q = linkage.q;
  ASSERT_NEAR(model.contact_positions(q, p)(0, 1), 0, 1e-12);
  const Eigen::MatrixXd Jc = model.contact_jacobian(q, p);
  // a velocity the pin allows, moving q2 down onto its stop
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jc, Eigen::ComputeFullV);
  VectorXd qd = svd.matrixV().col(2);
  if (qd[1] > 0) qd = -qd;
  ASSERT_LT(qd[1], -0.1);
  const StopSide stop{1, -2, 1};
  const double e = 0.5;
  for (double scale : {1.0, -1.0}) {  // the impulse is linear in qd-: one of them pulls
    const VectorXd qdm = scale * qd;
    const StopImpactResult r = stop_impact(model, q, qdm, p, ContactSet{{0}}, {}, stop, e);
    EXPECT_NEAR(r.qd_plus[1], -e * qdm[1], 1e-12);
    const Eigen::MatrixXd M = model.mass_matrix(q, p);
    if (r.contacts.active.size() == 1) {  // kept: the pin moves neither before nor after
      EXPECT_LT((Jc * r.qd_plus).norm(), 1e-12);
      EXPECT_TRUE(r.released.empty());
      // a one-dof linkage with qd2 given has one velocity: qd+ = -e qd-
      EXPECT_LT((r.qd_plus + e * qdm).norm(), 1e-12);
    } else {  // released: it would have pulled; the free chain's impact then
      ASSERT_EQ(r.released.size(), 1u);
      EXPECT_NE(r.released[0].find("contact '"), std::string::npos);
      // leaves the momentum orthogonal to the stop's row unchanged: M (qd+ - qd-) ~ e_2
      VectorXd dp = M * (r.qd_plus - qdm);
      EXPECT_NEAR(dp[0], 0, 1e-12);
      EXPECT_NEAR(dp[2], 0, 1e-12);
    }
    // plastic (e = 0) never adds kinetic energy, with or without the contact
    const StopImpactResult r0 = stop_impact(model, q, qdm, p, ContactSet{{0}}, {}, stop, 0);
    EXPECT_LE(model.kinetic_energy(q, r0.qd_plus, p), model.kinetic_energy(q, qdm, p) + 1e-15);
  }
}

}  // namespace
}  // namespace sinew

namespace sinew {
namespace {

TEST(DynamicsJointStops, ALinkageWithItsTipOnTheGroundStopsWithThePinKept) {
  // the linkage of the test above, released at rest: it folds under gravity with the tip
  // held (a no-slip contact); a stop on q2 a little ahead of its motion is hit with the
  // contact active, and the plastic impact keeps the pin and holds q2: the linkage stops
  const PinnedLinkage linkage;
  const DynamicModel& model = linkage.model;
  const VectorXd &p = linkage.p, &q0 = linkage.q;
  const double q2 = q0[1];
  SimulationOptions opt;
  const std::vector<double> probe_times = {0, 0.05};
  const Trajectory free = simulate(model, q0, VectorXd::Zero(3), p, ContactSet{{0}}, probe_times, opt);
  ASSERT_TRUE(free.completed) << free.message;
  ASSERT_EQ(free.samples.back().contacts.size(), 1u) << "the tip must stay on the ground";
  const double dq2 = free.samples.back().q[1] - q2;
  ASSERT_GT(std::fabs(dq2), 1e-3);
  const double inf = std::numeric_limits<double>::infinity();
  opt.stops.lower = VectorXd::Constant(3, -inf);
  opt.stops.upper = VectorXd::Constant(3, inf);
  (dq2 < 0 ? opt.stops.lower : opt.stops.upper)[1] = q2 + dq2 / 2;
  opt.stops.names = {"q1", "q2", "q3"};
  opt.stops.action = {StopAction::End, StopAction::Plastic, StopAction::End};
  const std::vector<double> times = {0, 0.05, 0.1};
  const Trajectory tr = simulate(model, q0, VectorXd::Zero(3), p, ContactSet{{0}}, times, opt);
  ASSERT_TRUE(tr.completed) << tr.message;
  ASSERT_GE(tr.events.size(), 1u);
  const SimulationEvent& hit = tr.events[0];
  EXPECT_EQ(hit.kind, SimulationEvent::Kind::StopImpact) << hit.message;
  EXPECT_EQ(hit.before, std::vector<int>{0});
  EXPECT_EQ(hit.after, std::vector<int>{0});  // the pin is kept through the impact
  EXPECT_TRUE(hit.held);
  // a one-dof linkage with q2 held cannot move: at rest from the impact on, the pin closed
  const TrajectorySample& end = tr.samples.back();
  EXPECT_LT(end.qd.norm(), 1e-9);
  EXPECT_LT(end.constraint_residual, 1e-10);
  EXPECT_EQ(end.contacts, std::vector<int>{0});
  EXPECT_EQ(end.held, std::vector<int>{1});
  std::cout << "pinned linkage: " << hit.message << "; " << tr.message << '\n';
}

}  // namespace
}  // namespace sinew
