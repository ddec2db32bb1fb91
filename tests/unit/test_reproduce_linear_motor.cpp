// `sinew reproduce linear-motor` end to end: all eight architectures optimised over the
// desired motions, JSON checked for the keys the issue names and for properties any correct
// result has (every C1 at or above its lower bound, the forces' peak matching the criteria,
// the best architecture the one with the smallest C1). The paper's own ranking (design 5
// best) is checked too: with our D it must still hold.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "examples/reproduce.h"
#include "tests/unit/doc_quotes.h"
#include "tests/unit/sanitizer_build.h"

namespace sinew {
namespace {

std::string printf_string(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

std::string joined(const nlohmann::json& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n.get<std::string>();
  return s;
}

void expect_doc_quotes_the_reproduction(const nlohmann::json& r);

// one test: the reproduction takes several seconds, and ctest runs each test in its own process
TEST(ReproduceLinearMotor, EightArchitecturesBoundsAndBest) {
#ifdef SINEW_UNDER_ASAN
  // The sanitizer pass runs this same reproduction (--quick) once already, in
  // ReproduceAll.WritesEveryPaper; the numbers checked here do not depend on the build
  GTEST_SKIP() << "the reproduction runs under the sanitizers in ReproduceAll.WritesEveryPaper";
#endif
  const std::string json = std::string(SINEW_BINARY_DIR) + "/linear_motor.json";
  ReproduceOptions opt;
  opt.json = json;
  // --quick leaves out only the certificate (lone-motor bounds, global searches, changed D:
  // about 30 s); tests/unit/test_linear_motor_certificate.cpp checks its stored result
  opt.quick = true;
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
  // global screen must bring it within 1 % of 627.0 N, where DIRECT-L and a Halton multistart
  // agree (the certificate, docs/linear_motor.md)
  EXPECT_LT(r["architectures"][4]["C1"].get<double>(), 627.0 * 1.01);
  // a joint driven by one motor alone needs at least its peak torque / 0.1 m: architecture 1
  EXPECT_NEAR(r["architectures"][0]["C1"].get<double>(),
              r["max_torque"]["ankle"].get<double>() / 0.1, 1.0);
  expect_doc_quotes_the_reproduction(r);
}

// docs/linear_motor.md's two result tables and the numbers its text quotes with them, formatted
// from the JSON as the doc prints them (bold marks in the doc are ignored)
void expect_doc_quotes_the_reproduction(const nlohmann::json& r) {
  SCOPED_TRACE("docs/linear_motor.md");
  namespace dq = doc_quotes;
  std::string doc = dq::read_doc("docs/linear_motor.md");
  ASSERT_FALSE(doc.empty());
  for (size_t i = doc.find("**"); i != std::string::npos; i = doc.find("**", i)) doc.erase(i, 2);
  double max_speed3 = 0, max_speed4 = 0, sigma_lo = 1e9, sigma_hi = 0;
  for (const auto& a : r["architectures"]) {
    dq::expect_quotes(doc, "| " + std::to_string(a["number"].get<int>()) + " | " + joined(a["motors"]) +
                               " | " + dq::fixed(a["C1"], 1) + " | " + dq::fixed(a["lower_bound"], 0) +
                               " | " + dq::fixed(a["above_bound_percent"], 0) + "% | " +
                               dq::fixed(a["C2"].get<double>() / 1e5, 2) + " | " +
                               printf_string("%g", a["paper"]["C1"]) + " | " +
                               printf_string("%g", a["paper"]["C2"].get<double>() / 1e5) + " |");
    for (const auto& m : a["per_motor"]) max_speed3 = std::max(max_speed3, m["max_speed"].get<double>());
  }
  for (const auto& a : r["redundant"]["architectures"]) {
    const bool ls = a["distribution"] == "least squares";
    std::string per_c1, per_c2;
    for (const auto& m : a["per_motor"]) {
      per_c1 += (per_c1.empty() ? "" : " / ") + dq::fixed(m["C1"], 0);
      per_c2 += (per_c2.empty() ? "" : " / ") + dq::fixed(m["C2"].get<double>() / 1e5, 2);
      max_speed4 = std::max(max_speed4, m["max_speed"].get<double>());
    }
    sigma_lo = std::min(sigma_lo, a["min_sigma3"].get<double>());
    sigma_hi = std::max(sigma_hi, a["min_sigma3"].get<double>());
    dq::expect_quotes(
        doc, "| R" + std::to_string(a["number"].get<int>()) + " | " + joined(a["motors"]) + " | " +
                 (ls ? "LS" : "MM") + " | " + dq::fixed(a["C1"], 1) +
                 (ls ? " (" + dq::fixed(a["minimax_C1_same_design"], 1) + ")" : "") + " | " + per_c1 +
                 " | " + dq::fixed(a["lower_bound"], 0) + " | " +
                 dq::fixed(a["above_bound_percent"], 0) + "% | " +
                 dq::fixed(a["C2"].get<double>() / 1e5, 2) + " | " + per_c2 + " | " +
                 a["start"]["from_architecture"].get<std::string>() + " |");
  }
  const auto& t = r["max_torque"];
  dq::expect_quotes(doc, "Peak torques: ankle " + dq::fixed(t["ankle"], 1) + " N m, knee " +
                             dq::fixed(t["knee"], 1) + " N m, hip " + dq::fixed(t["hip"], 1) + " N m");
  dq::expect_quotes(doc, "checks): at most " + dq::fixed(max_speed3, 2) + " m/s");
  dq::expect_quotes(doc, "Motor speeds are at most " + dq::fixed(max_speed4, 2) + " m/s in every row");
  dq::expect_quotes(doc, "`min_sigma3`: " + dq::fixed(sigma_lo, 3) + "–" + dq::fixed(sigma_hi, 3) + " m");
  const auto& best = r["redundant"]["best"];
  dq::expect_quotes(doc, "reaches its lower bound, " + dq::fixed(best["C1"], 1) + " N");
  dq::expect_quotes(doc, "That is " + dq::fixed(-best["C1_change_percent"].get<double>(), 0) +
                             "% below the best three-motor design (architecture " +
                             std::to_string(best["three_motor"]["number"].get<int>()) + ", " +
                             dq::fixed(best["three_motor"]["C1"], 1) + " N)");
  dq::expect_quotes(doc, "M_h needs " + dq::fixed(r["architectures"][0]["per_motor"][2]["C1"], 1) +
                             " N alone");
}

}  // namespace
}  // namespace sinew
