// Joint ranges as stops in the simulator (runtime/dynamics/joint_stops.h): a uniform bar
// (m = 1 kg, l = 0.5 m, I about the pivot m l^2 / 3) released horizontally falls onto a stop
// at q = -0.5 rad, where energy conservation gives its kinetic energy m g (l / 2) sin 0.5.
// The run ends there naming the joint, or the bar rebounds with qd+ = -e qd- (kinetic energy
// times e^2) and returns to the stop at the speed it left it; a plastic stop ends the run at
// rest on the stop.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>

#include "runtime/dynamics/joint_stops.h"
#include "tests/support/toy_dynamics.h"

namespace sinew {
namespace {

using Eigen::VectorXd;

constexpr double kG = 9.81, kStop = -0.5;
const double kKineticAtStop = 1.0 * kG * 0.25 * std::sin(0.5);

struct Bar {
  toy::PlanarTree tree{toy::chain({0.5}, {1.0})};
  DynamicModel model{tree};
  VectorXd p = model.default_params();
  std::vector<double> times = {0, 0.25, 0.5, 0.75, 1.0};

  Trajectory run(StopAction action, double e) {
    JointStops stops;
    stops.lower = VectorXd::Constant(1, kStop);
    stops.upper = VectorXd::Constant(1, std::numeric_limits<double>::infinity());
    stops.names = {"q1"};
    stops.action = action;
    stops.restitution = e;
    SimulationOptions opt;
    opt.rtol = opt.atol = 1e-11;
    opt.hooks = joint_stop_hooks(model, p, stops);
    return simulate(model, VectorXd::Zero(1), VectorXd::Zero(1), p, {}, times, opt);
  }
};

TEST(DynamicsJointStops, LeavingTheRangeEndsTheRunNamingTheJoint) {
  Bar bar;
  const Trajectory tr = bar.run(StopAction::End, 0);
  EXPECT_FALSE(tr.completed);
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_NEAR(tr.events[0].kinetic_before, kKineticAtStop, 1e-8);
  EXPECT_NE(tr.message.find("stopped by event 'q1 reached its lower stop -0.5'"), std::string::npos)
      << tr.message;
  EXPECT_NEAR(tr.samples.back().q[0], kStop, 1e-8);  // the last sample is at the stop
}

TEST(DynamicsJointStops, RestitutionReversesTheVelocityAndAPlasticStopEndsAtRest) {
  Bar bar;
  const Trajectory tr = bar.run(StopAction::Restitution, 0.5);
  ASSERT_GE(tr.events.size(), 2u) << tr.message;
  EXPECT_NEAR(tr.events[0].kinetic_before, kKineticAtStop, 1e-8);
  EXPECT_NEAR(tr.events[0].kinetic_after, 0.25 * kKineticAtStop, 1e-8);  // e^2
  // the flight between two impacts conserves energy: back at the stop at the speed it left
  EXPECT_NEAR(tr.events[1].kinetic_before, tr.events[0].kinetic_after, 1e-8);
  for (const TrajectorySample& s : tr.samples) EXPECT_GE(s.q[0], kStop - 1e-8);
  // the bounces shrink by e each time until the bar rests on the stop: the run says so
  std::cout << "bar on a stop, e = 0.5: " << tr.events.size() << " impacts; " << tr.message << '\n';
  EXPECT_FALSE(tr.completed);
  EXPECT_NE(tr.message.find("stopped by event 'q1 reached its lower stop -0.5'"), std::string::npos);
  EXPECT_GE(tr.samples.back().q[0], kStop - 1e-8);

  const Trajectory plastic = bar.run(StopAction::Restitution, 0);
  EXPECT_FALSE(plastic.completed);
  ASSERT_EQ(plastic.events.size(), 1u);
  EXPECT_NEAR(plastic.events[0].kinetic_after, 0, 1e-20);
  EXPECT_NE(plastic.message.find("q1 reached its lower stop"), std::string::npos);
  EXPECT_NEAR(plastic.samples.back().qd[0], 0, 1e-12);

  JointStops bad;
  bad.lower = VectorXd::Constant(1, 1.0);
  bad.upper = VectorXd::Constant(1, 0.0);
  bad.names = {"q1"};
  EXPECT_THROW(joint_stop_hooks(bar.model, bar.p, bad), std::invalid_argument);
  bad.upper[0] = 2;
  bad.restitution = 1.5;
  EXPECT_THROW(joint_stop_hooks(bar.model, bar.p, bad), std::invalid_argument);
}

}  // namespace
}  // namespace sinew
