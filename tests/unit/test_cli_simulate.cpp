// `sinew simulate` as a user runs it (SINEW_SINEW_EXE): the bar of tests/specs/bar_stop.yaml
// (1 kg, 0.5 m, released horizontally onto its lower stop -0.5 rad with restitution e = 0.5
// from the spec) gives what the runtime gives for the same bar through the API
// (tests/unit/test_dynamics_joint_stops.cpp): the kinetic energy m g (l/2) sin 0.5 at the
// first impact, qd+ = -e qd-, and the bar at rest held on the stop, carrying gravity's moment
// m g (l/2) cos 0.5; each impact is in the JSON. A range without 'stops' ends the run there.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/unit/cli_process.h"

namespace {

using nlohmann::json;
using sinew::testing::Outcome;

constexpr double kG = 9.81;
const double kKineticAtStop = 1.0 * kG * 0.25 * std::sin(0.5);
const double kMomentAtStop = 1.0 * kG * 0.25 * std::cos(0.5);

TEST(CliSimulate, TheBarBouncesOnItsStopAndRestsThereAndTheJsonReportsEachImpact) {
  const Outcome r =
      sinew::testing::run_sinew("simulate tests/specs/bar_stop.yaml --t 1 --dt 0.25 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j.at("completed").get<bool>()) << j.at("message");
  const json& impacts = j.at("stop_impacts");
  ASSERT_EQ(impacts.size(), 13u) << r.out;  // as through the API: held from t = 0.586 s
  const json& first = impacts[0];
  EXPECT_EQ(first.at("joint"), "q1");
  EXPECT_EQ(first.at("side"), "lower");
  EXPECT_NEAR(first.at("kinetic_before").get<double>(), kKineticAtStop, 1e-8);
  // I qd^2 / 2 with I = m l^2 / 3
  const double v = first.at("velocity_before").get<double>();
  EXPECT_NEAR(0.5 * (0.25 / 3) * v * v, kKineticAtStop, 1e-8);
  EXPECT_NEAR(first.at("velocity_after").get<double>(), -0.5 * v, 1e-9);
  EXPECT_FALSE(first.at("held").get<bool>());
  const json& last = impacts.back();
  EXPECT_TRUE(last.at("held").get<bool>());
  EXPECT_EQ(last.at("velocity_after").get<double>(), 0);
  EXPECT_NEAR(last.at("t").get<double>(), 0.58643, 1e-5);
  // the last sample: on the stop, held, the reaction m g (l/2) cos 0.5
  EXPECT_NEAR(j.at("q").back()[0].get<double>(), -0.5, 1e-12);
  ASSERT_EQ(j.at("held").back().size(), 1u);
  EXPECT_NEAR(j.at("held").back()[0].at("reaction").get<double>(), kMomentAtStop, 1e-9);

  // the same range without 'stops': the run ends at the stop, naming the joint
  const std::filesystem::path copy = sinew::testing::cli_scratch() / "bar_end.yaml";
  std::string text = sinew::testing::read_file(SINEW_SOURCE_DIR "/tests/specs/bar_stop.yaml");
  text.replace(text.find(", stops: {restitution: e}"), 25, "");
  std::ofstream(copy) << text;
  const Outcome end = sinew::testing::run_sinew("simulate " + copy.string() + " --t 1");
  EXPECT_EQ(end.status, 3) << end.err;
  EXPECT_TRUE(end.err_has("'q1' lower stop -0.5 reached")) << end.err;
}

}  // namespace
