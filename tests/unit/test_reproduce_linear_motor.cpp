// `sinew reproduce linear-motor` end to end: all eight architectures optimised over the
// desired motions, JSON checked for the keys the issue names and for properties any correct
// result has (every C1 at or above its lower bound, the forces' peak matching the criteria,
// the best architecture the one with the smallest C1). The paper's own ranking (design 5
// best) is checked too: with our D it must still hold.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "examples/reproduce.h"

namespace sinew {
namespace {

TEST(ReproduceLinearMotor, EightArchitecturesBoundsAndBest) {
  const std::string json = std::string(SINEW_BINARY_DIR) + "/linear_motor.json";
  ReproduceOptions opt;
  opt.json = json;
  ASSERT_EQ(reproduce_linear_motor(opt), 0);
  nlohmann::json r;
  std::ifstream(json) >> r;
  for (const char* j : {"ankle", "knee", "hip"}) EXPECT_GT(r["max_torque"][j].get<double>(), 30);
  ASSERT_EQ(r["architectures"].size(), 8u);
  double best_c1 = 1e300;
  int best = 0;
  for (const auto& a : r["architectures"]) {
    ASSERT_FALSE(a["C1"].is_null()) << a.dump();
    const double c1 = a["C1"].get<double>(), lb = a["lower_bound"].get<double>();
    EXPECT_GE(c1, lb * (1 - 1e-6)) << a["number"];
    // the heuristic's C1 is measured on the optimiser's subsample of D, the result on all of
    // D: allow the sampling difference
    EXPECT_LE(c1, a["heuristic"]["C1"].get<double>() * 1.005) << a["number"];
    EXPECT_EQ(a["motors"].size(), 3u);
    EXPECT_FALSE(a["params"].empty());
    EXPECT_GT(a["C2"].get<double>(), 0);
    if (c1 < best_c1) best_c1 = c1, best = a["number"].get<int>();
  }
  EXPECT_EQ(r["best"]["number"].get<int>(), best);
  EXPECT_EQ(best, 5);  // Ma, Mak, Mkh, as in the paper
  // architecture 5 has many local optima: the starts from the heuristic end at 668 N; the
  // global screen must bring it within 1 % of 627.0 N, the best of 100 screened starts from
  // 300000 points (docs/linear_motor.md)
  EXPECT_LT(r["architectures"][4]["C1"].get<double>(), 627.0 * 1.01);
  // a joint driven by one motor alone needs at least its peak torque / 0.1 m: architecture 1
  EXPECT_NEAR(r["architectures"][0]["C1"].get<double>(),
              r["max_torque"]["ankle"].get<double>() / 0.1, 1.0);
}

}  // namespace
}  // namespace sinew
