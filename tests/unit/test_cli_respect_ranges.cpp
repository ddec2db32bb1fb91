// `sinew sweep --respect-ranges` and `sinew stability --respect-ranges` on the finger of
// tests/specs/finger_ranges.yaml (ranges [0, 1.6] rad on both joints; its free equilibrium
// bends q2 below 0), started as real programs (SINEW_SINEW_EXE). The expected numbers come
// from the finger's geometry in closed form: at q = 0 both wrap angles are 0, the flexor is
// l = 0.12 m long against a rest length of 0.118 m, and each stop carries T r.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/unit/cli_process.h"

namespace {

using nlohmann::json;
using sinew::testing::Outcome;

constexpr const char* kSpec = "tests/specs/finger_ranges.yaml";
constexpr double kStretch = 0.12 - 0.118, kR = 0.008;

Outcome sinew(const std::string& args) { return sinew::testing::run_sinew(args); }

json parse(const Outcome& r) {
  try {
    return json::parse(r.out);
  } catch (const json::exception&) {
    ADD_FAILURE() << "stdout is not JSON: " << r.out << "\n" << r.err;
    return json::object();
  }
}

TEST(CliRespectRanges, SweepHoldsTheFingerOnItsStopsAtEveryPoint) {
  const Outcome r = sinew(std::string("sweep ") + kSpec + " --vary K=100:300:2 --respect-ranges --json -");
  ASSERT_EQ(r.status, 0) << r.err;
  const json j = parse(r);
  EXPECT_TRUE(j.at("respect_ranges").get<bool>());
  EXPECT_EQ(j.at("method"), "natural");  // auto picks the natural sweep: the trace has no bounds
  ASSERT_EQ(j.at("points").size(), 3u);
  for (const json& p : j.at("points")) {
    const double K = p.at("value");
    EXPECT_TRUE(p.at("valid").get<bool>()) << p.dump();
    EXPECT_FALSE(p.contains("outside_range"));
    EXPECT_NEAR(p.at("q")[0].get<double>(), 0, 1e-9);
    EXPECT_NEAR(p.at("q")[1].get<double>(), 0, 1e-9);
    EXPECT_NEAR(p.at("tensions").at("flexor").get<double>(), K * kStretch, 1e-9);
    ASSERT_EQ(p.at("active_bounds").size(), 2u) << p.dump();
    for (const json& a : p.at("active_bounds")) {
      EXPECT_EQ(a.at("side"), "lower");
      EXPECT_NEAR(a.at("reaction").get<double>(), K * kStretch * kR, 1e-9);
    }
    // both coordinates held: the stops alone make it stable
    EXPECT_TRUE(p.at("stable").get<bool>()) << p.dump();
  }
  EXPECT_EQ(r.err.find("outside the joint ranges"), std::string::npos) << r.err;

  // the arclength trace cannot take bounds: said, with what to do
  const Outcome a = sinew(std::string("sweep ") + kSpec +
                          " --vary K=100:300:2 --respect-ranges --method arclength");
  EXPECT_EQ(a.status, 1);
  EXPECT_NE(a.err.find("use --method natural"), std::string::npos) << a.err;
}

TEST(CliRespectRanges, StabilityHoldsOnlyTheStopsThatPush) {
  // q = 0: both joints on their lower stops, each carrying T r (K = 200 N/m)
  const Outcome z = sinew(std::string("stability ") + kSpec + " --q 0,0 --respect-ranges --json");
  ASSERT_EQ(z.status, 0) << z.err;
  const json jz = parse(z);
  ASSERT_EQ(jz.at("active_bounds").size(), 2u) << jz.dump();
  for (const json& a : jz.at("active_bounds"))
    EXPECT_NEAR(a.at("reaction").get<double>(), 200 * kStretch * kR, 1e-9);
  EXPECT_TRUE(jz.at("stable").get<bool>());
  EXPECT_EQ(jz.at("eigenvalues").size(), 0u);
  EXPECT_NEAR(jz.at("static_residual").get<double>(), 0, 1e-12);  // the stops carry it all
  EXPECT_EQ(z.err.find("not a static equilibrium"), std::string::npos) << z.err;
  // without the flag the same q is off balance by the two reactions
  const json free = parse(sinew(std::string("stability ") + kSpec + " --q 0,0 --json"));
  EXPECT_NEAR(free.at("static_residual").get<double>(), std::sqrt(2.0) * 200 * kStretch * kR, 1e-9);
  EXPECT_FALSE(free.contains("active_bounds"));

  // q2 on its upper stop, where the flexor and gravity pull it back: that stop would have
  // to pull, so q2 is free and the verdict is H22 alone; q1 is held at 0
  const Outcome u =
      sinew(std::string("stability ") + kSpec + " --q 0,1.6 --respect-ranges --json");
  ASSERT_EQ(u.status, 0) << u.err;
  const json ju = parse(u);
  ASSERT_EQ(ju.at("active_bounds").size(), 1u) << ju.dump();
  EXPECT_EQ(ju.at("active_bounds")[0].at("coordinate"), "q1");
  ASSERT_EQ(ju.at("eigenvalues").size(), 1u);
  EXPECT_NEAR(ju.at("eigenvalues")[0].get<double>(), ju.at("hessian")[1][1].get<double>(), 1e-12);
  EXPECT_NE(ju.at("warnings").dump().find("q2 is on its upper bound 1.6 but the stop would have to pull"),
            std::string::npos)
      << ju.dump();
  EXPECT_NE(ju.at("message").get<std::string>().find("q1 held by the stops"), std::string::npos);
}

}  // namespace
