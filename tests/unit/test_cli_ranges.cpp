// Joint ranges, wrapped angles and lift-off warnings as a user meets them: `sinew
// equilibrium`, `stability`, `sweep` and `eval` on the finger of tests/specs/finger.yaml
// (with ranges added in a scratch copy) and on the quail leg with a 5 m cable, started as
// real programs (SINEW_SINEW_EXE); the expected numbers come from the finger's geometry in
// closed form, not from the program. Also wrap_for_report and the range checks directly.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/unit/cli_process.h"
#include "compiler/mechanism/resolve.h"
#include "runtime/analysis/joint_ranges.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sinew;

const fs::path& g_tmp = sinew::testing::cli_scratch();  // scratch and JIT cache

using sinew::testing::Outcome;
using sinew::testing::quote;
using sinew::testing::read_file;
inline Outcome sinew(const std::string& args) { return sinew::testing::run_sinew(args); }

json run_json(const std::string& args, int status) {
  const Outcome r = sinew(args);
  EXPECT_EQ(r.status, status) << args << "\n" << r.err;
  try {
    return json::parse(r.out);
  } catch (const json::exception& e) {
    ADD_FAILURE() << args << ": stdout is not JSON: " << r.out << "\n" << r.err;
    return json();
  }
}

// the finger with range [0, 1.6] rad on both joints and K symbolic (for a sweep)
std::string finger_with_ranges() { return "tests/specs/finger_ranges.yaml"; }

constexpr const char* kFinger = "tests/specs/finger.yaml";
// the finger at q = 0: l = 0.03 + l1 + l2 = 0.12 m, rest length 0.118 m, K = 200 N/m, r = 8 mm
constexpr double kTensionAtZero = 200 * (0.12 - 0.118), kR = 0.008;

// (one test per spec: each test process JIT-compiles its spec once, in its own cache)
TEST(CliRanges, FingerEquilibriumIsTheBowstringAndEvalWarnsOnASwitch) {
  const json j = run_json(std::string("equilibrium ") + kFinger + " --json", 0);
  EXPECT_TRUE(j.at("valid").get<bool>());
  EXPECT_FALSE(j.contains("outside_range"));
  EXPECT_LT(j.at("q")[1].get<double>(), -0.1);  // the stretched flexor bends the distal link
  const std::string at = std::to_string(j.at("q")[0].get<double>()) + "," +
                         std::to_string(j.at("q")[1].get<double>());
  const double q1 = std::stod(at), q2 = std::stod(at.substr(at.find(',') + 1));
  const json w = run_json(std::string("eval ") + kFinger + " cable_wrap_angles --json --q " + at, 0);
  EXPECT_LT(w.at("value")[0].get<double>(), 0);  // it has left both pulleys:
  EXPECT_LT(w.at("value")[1].get<double>(), 0);
  // its length is the straight line from the anchor (r, -0.03) to the tip
  const double a = q1 + q2;
  const double tx = -0.05 * std::sin(q1) + kR * std::cos(a) - 0.04 * std::sin(a);
  const double ty = 0.05 * std::cos(q1) + kR * std::sin(a) + 0.04 * std::cos(a);
  const json l = run_json(std::string("eval ") + kFinger + " cable_lengths --json --q " + at, 0);
  EXPECT_NEAR(l.at("value")[0].get<double>(), std::hypot(tx - kR, ty + 0.03), 1e-12);

  // eval warns on a switch (q1 = 0: the wrap angle on p0), not off it
  const json e = run_json(std::string("eval ") + kFinger + " cable_lengths --q 0,0.3 --json", 0);
  ASSERT_TRUE(e.contains("warnings"));
  EXPECT_NE(e.at("warnings")[0].get<std::string>().find("'p0'"), std::string::npos);
  EXPECT_FALSE(
      run_json(std::string("eval ") + kFinger + " cable_lengths --q 0.2,0.3 --json", 0)
          .contains("warnings"));
}

TEST(CliRanges, OutsideARangeIsNotValidAndRespectRangesHoldsTheJointsOnTheirStops) {
  const std::string spec = finger_with_ranges();
  const Outcome r = sinew("equilibrium " + spec + " --json");
  EXPECT_EQ(r.status, 3) << r.err;
  const json j = json::parse(r.out);
  EXPECT_TRUE(j.at("converged").get<bool>());
  EXPECT_FALSE(j.at("valid").get<bool>());
  ASSERT_EQ(j.at("outside_range").size(), 1u);
  EXPECT_EQ(j.at("outside_range")[0].get<std::string>().rfind("q2 = ", 0), 0u) << j.dump();
  EXPECT_NE(r.err.find("outside its range [0, 1.6]"), std::string::npos) << r.err;

  // the same configuration through stability
  const json s = run_json("stability " + spec + " --json --q " +
                              std::to_string(j.at("q")[0].get<double>()) + "," +
                              std::to_string(j.at("q")[1].get<double>()),
                          0);
  EXPECT_FALSE(s.at("valid").get<bool>());
  EXPECT_EQ(s.at("outside_range").size(), 1u);

  // --respect-ranges: both joints on their stops, carrying the cable's torque
  const json b = run_json("equilibrium " + finger_with_ranges() + " --respect-ranges --json", 0);
  EXPECT_TRUE(b.at("valid").get<bool>()) << b.dump();
  EXPECT_NEAR(b.at("q")[0].get<double>(), 0, 1e-9);
  EXPECT_NEAR(b.at("q")[1].get<double>(), 0, 1e-9);
  EXPECT_NEAR(b.at("tensions").at("flexor").get<double>(), kTensionAtZero, 1e-9);
  ASSERT_EQ(b.at("active_bounds").size(), 2u) << b.dump();
  for (const json& a : b.at("active_bounds")) {
    EXPECT_EQ(a.at("side"), "lower");
    // at q = 0 both wraps are 0 and the moment arms are r: the stop carries T r
    EXPECT_NEAR(a.at("reaction").get<double>(), kTensionAtZero * kR, 1e-9) << a.dump();
  }
  // on both lift-off switches: said
  const std::string warnings = b.at("warnings").dump();
  EXPECT_NE(warnings.find("pulley 'p0' is on its lift-off switch"), std::string::npos);
  EXPECT_NE(warnings.find("pulley 'p1' is on its lift-off switch"), std::string::npos);

  // a sweep reports every point outside the range
  const Outcome sw = sinew("sweep " + finger_with_ranges() +
                          " --vary K=100:300:3 --method natural --json -");
  const json sj = json::parse(sw.out);
  ASSERT_EQ(sj.at("points").size(), 4u) << sw.err;
  for (const json& p : sj.at("points")) {
    EXPECT_FALSE(p.at("valid").get<bool>());
    ASSERT_TRUE(p.contains("outside_range")) << p.dump();
    EXPECT_EQ(p.at("outside_range")[0].get<std::string>().rfind("q2 = ", 0), 0u);
  }
  EXPECT_NE(sw.err.find("4 point(s) lie outside the joint ranges"), std::string::npos) << sw.err;
}

TEST(CliRanges, ALongCableOnTheQuailLegIsReportedWrappedAndTheTurnsAreSaid) {
  const json j = run_json("equilibrium specs/quail_leg.yaml --cable long=5 --json", 0);
  ASSERT_TRUE(j.contains("q_solver")) << j.dump();
  const std::vector<double> ref = {0.0493, -0.5055, 1.1088, -1.4057};  // the spec's reference_q
  for (size_t i = 0; i < 4; ++i) {
    const double q = j.at("q")[i], raw = j.at("q_solver")[i];
    EXPECT_GT(q, ref[i] - M_PI - 1e-3);  // (reference - pi, reference + pi]
    EXPECT_LE(q, ref[i] + M_PI + 1e-3);
    const double turns = (raw - q) / (2 * M_PI);
    EXPECT_NEAR(turns, std::round(turns), 1e-9);
  }
  EXPECT_NE(j.at("warnings").dump().find("more than a full turn"), std::string::npos);
}

TEST(JointRanges, WrapForReportMovesAnglesByWholeTurnsOnly) {
  const double inf = std::numeric_limits<double>::infinity();
  JointRanges r;
  r.lo = Eigen::Vector4d(-0.5, 3.0, -inf, -inf);
  r.hi = Eigen::Vector4d(1.5, 4.0, inf, inf);
  r.angle = {true, true, true, false};
  r.names = {"a", "b", "c", "x"};
  const Eigen::Vector4d ref(0, 0, 1.0, 0);
  const Eigen::Vector4d q(1.0 + 4 * M_PI, 3.5 - 4 * M_PI, 1.0 + M_PI + 0.1, 100.0);
  const Eigen::VectorXd w = wrap_for_report(r, q, ref);
  EXPECT_NEAR(w[0], 1.0, 1e-12);             // into its range
  EXPECT_NEAR(w[1], 3.5, 1e-12);             // into a range away from 0
  EXPECT_NEAR(w[2], 1.0 - M_PI + 0.1, 1e-12);  // (reference - pi, reference + pi]
  EXPECT_EQ(w[3], 100.0);                     // a length is never wrapped
  EXPECT_TRUE(outside_ranges(r, w).empty());
  const Eigen::Vector4d off(2.0, 3.5, 0, 0);
  const auto out = outside_ranges(r, wrap_for_report(r, off, ref));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0], "a = 2 rad is outside its range [-0.5, 1.5]");
  EXPECT_EQ(full_turn_warnings(r, ref, q).size(), 2u);  // a and b, by about two turns
}

TEST(JointRanges, AFloatingJointTakesRangesPerCoordinateByRoleOrName) {
  const Mechanism m = parse_mechanism(R"(model: m
planar: true
parameters:
  h: 0.3
bodies:
  - name: torso
    parent: ground
    joint: {name: base, type: planar_floating, names: [bx, by, bth],
            range: {theta: [-1, 1], by: [0, 2 * h]}}
)",
                                      "floating.yaml");
  ASSERT_EQ(m.coords.size(), 3u);
  EXPECT_FALSE(m.coords[0].has_range);
  EXPECT_TRUE(m.coords[1].has_range);
  EXPECT_DOUBLE_EQ(m.coords[1].range_hi, 0.6);  // an expression of a parameter
  EXPECT_TRUE(m.coords[2].has_range);
  EXPECT_DOUBLE_EQ(m.coords[2].range_lo, -1.0);
}

}  // namespace
