// Stability of an equilibrium some of whose coordinates rest on stops (joint_ranges.h): the
// verdict on the free block of H, the minors' order carried over, and which coordinates a
// stop holds at a configuration (the reaction must push into the range).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "runtime/analysis/joint_ranges.h"

namespace sinew {
namespace {

TEST(StopsStability, TheVerdictIsOnTheFreeBlock) {
  Eigen::Matrix3d H;
  H << -1, 0.5, 0, 0.5, 2, 1, 0, 1, 3;  // indefinite, but positive on {q2, q3}
  EXPECT_FALSE(analyse_stability(H).stable);
  const std::vector<std::string> names = {"q1", "q2", "q3"};
  StabilityOptions opt;
  opt.order = {2, 0, 1};
  const StabilityResult r = analyse_stability_on_stops(H, {true, false, false}, names, opt);
  EXPECT_TRUE(r.stable) << r.message;
  ASSERT_EQ(r.eigenvalues.size(), 2);
  EXPECT_NEAR(r.eigenvalues[0], 2.5 - std::sqrt(1.25), 1e-14);  // of [[2, 1], [1, 3]]
  EXPECT_EQ(r.order, (std::vector<int>{2, 1}));                // coordinate indices, q1 dropped
  ASSERT_EQ(r.minors.size(), 2u);
  EXPECT_NEAR(r.minors[0], 3, 1e-14);  // H(q3, q3) first
  EXPECT_NEAR(r.minors[1], 5, 1e-13);
  EXPECT_NE(r.message.find("q1 held by the stops"), std::string::npos) << r.message;
  EXPECT_EQ(free_block(H, {true, false, true}), Eigen::MatrixXd::Constant(1, 1, 2.0));

  const StabilityResult all = analyse_stability_on_stops(H, {true, true, true}, names);
  EXPECT_TRUE(all.stable);
  EXPECT_EQ(all.eigenvalues.size(), 0);
  EXPECT_EQ(all.min_eigenvalue, std::numeric_limits<double>::infinity());
}

TEST(StopsStability, AStopHoldsOnlyWhenItPushesIntoTheRange) {
  const double inf = std::numeric_limits<double>::infinity();
  JointRanges rg;
  rg.lo = Eigen::Vector3d(0, 0, -inf);
  rg.hi = Eigen::Vector3d(1, 1, inf);
  rg.angle = {true, true, false};
  rg.names = {"a", "b", "x"};
  // a on its lower bound pushed up (residual > 0), b on its upper bound pulled down
  // (residual > 0 too: the stop would have to pull), x unbounded
  const StopsAtQ s = stops_at(rg, Eigen::Vector3d(0, 1, 5), Eigen::Vector3d(0.3, 0.2, 1));
  EXPECT_EQ(s.mask, (std::vector<bool>{true, false, false}));
  ASSERT_EQ(s.held.size(), 1u);
  EXPECT_EQ(s.held[0].coordinate, "a");
  EXPECT_EQ(s.held[0].side, "lower");
  EXPECT_DOUBLE_EQ(s.held[0].reaction, 0.3);
  ASSERT_EQ(s.pulling.size(), 1u);
  EXPECT_EQ(s.pulling[0].rfind("b is on its upper bound 1 but the stop would have to pull", 0), 0u);
  // held_coordinates reads a bounded solve's active bounds the same way
  EXPECT_EQ(held_coordinates(rg, {{"a", "lower", 0, 0.3}, {"b", "upper", 1, 0.2}}),
            (std::vector<bool>{true, false, false}));
}

}  // namespace
}  // namespace sinew
