// `sinew reproduce four-bar-kinematics` end to end: the crossed four-bar knee of
// specs/four_bar_biped.yaml swept over its flexion range, JSON checked for the properties a
// crossed knee must have and for the agreement of its two independent ICR computations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "examples/reproduce.h"

namespace sinew {
namespace {

TEST(ReproduceFourBar, KneeRangeIcrAndTransmission) {
  const std::string json = std::string(SINEW_BINARY_DIR) + "/four_bar_kinematics.json";
  ReproduceOptions opt;
  opt.json = json;
  ASSERT_EQ(reproduce_four_bar_kinematics(opt), 0);
  nlohmann::json r;
  std::ifstream(json) >> r;
  // a crossed four-bar flexes far: beyond 120 degrees before its dead point, both ways
  EXPECT_LT(r["knee_range_deg"][0].get<double>(), -120);
  EXPECT_GT(r["knee_range_deg"][1].get<double>(), 0);
  EXPECT_EQ(r["ends"].size(), 2u);
  // the bar-line intersection and the zero-velocity point of the tibia agree
  EXPECT_LT(r["icr_check_max_m"].get<double>(), 1e-8);
  // the knee angle rises monotonically with alpha_1 (one knee angle per motor angle), and
  // at full extension the ICR lies between the tibia's line AB and the femur's line CD
  // (thigh L_t = 392 mm below the hip, AB h_k = 19.86 mm lower)
  for (const auto& s : r["samples"]) EXPECT_GT(s["ratio"].get<double>(), 0) << s.dump();
  const double y = r["icr_extended_mm"][1].get<double>();
  EXPECT_LT(y, -392.0);
  EXPECT_GT(y, -392.0 - 19.87);
  EXPECT_GT(r["samples"].size(), 100u);
}

// the README's main job: every paper, each to OUT/<paper>.json and OUT/<paper>/
TEST(ReproduceAll, WritesEveryPaper) {
  const std::string out = std::string(SINEW_BINARY_DIR) + "/reproduce_all";
  const std::string cmd = std::string(SINEW_SINEW_EXE) + " reproduce all --no-plots --out '" + out +
                          "' > '" + out + ".log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* paper : {"bird-leg", "four-bar-kinematics", "linear-motor"}) {
    nlohmann::json j;
    std::ifstream f(out + "/" + paper + ".json");
    ASSERT_TRUE(f.good()) << paper;
    f >> j;
    EXPECT_EQ(j["paper"], paper);
    EXPECT_TRUE(std::ifstream(out + "/" + paper + "/figures.json").good()) << paper;
  }
}

}  // namespace
}  // namespace sinew
