// The paper's analytic heuristic on its own stated inputs (examples/linear_motor/
// paper_heuristic.h): Table 2's angles from eq 21, and the bi-articular formulas of sec 5
// (eqs 25, 28, 29) against eqs 22-23, which tests/unit/test_motors.cpp checks against the
// generated motor kernels to 1e-14.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "examples/linear_motor/paper_heuristic.h"
#include "tests/unit/doc_quotes.h"

namespace sinew::linear_motor {
namespace {

constexpr double kDeg = M_PI / 180;

TEST(LinearMotorHeuristic, Table2AnglesFollowFromEq21) {
  const nlohmann::json h = paper_heuristic_json();
  ASSERT_EQ(h["table2"].size(), 3u);
  for (const auto& j : h["table2"]) {
    // the printed angles have one decimal
    EXPECT_NEAR(j["qAB_deg"].get<double>(), j["paper_qAB_deg"].get<double>(), 0.05) << j.dump();
    // q_AB + q_max, the largest lever arm, lies on the joint's stated branch
    const double at_peak = j["qAB_plus_q_max_deg"].get<double>();
    if (j["branch"] == "10-170 deg") {
      EXPECT_GT(at_peak, 10);
      EXPECT_LT(at_peak, 170);
    } else {
      EXPECT_GT(at_peak, 190);
      EXPECT_LT(at_peak, 350);
    }
  }
  // closed forms: acos(1/2) = 60 deg (ankle), acos(1/1.1) (knee)
  EXPECT_NEAR(h["table2"][0]["qAB_deg"].get<double>(), 60 + 13.3, 1e-12);
  EXPECT_NEAR(h["table2"][1]["qAB_deg"].get<double>(), -std::acos(1 / 1.1) / kDeg - 66, 1e-12);
  // the hip's q_max is not printed; the value -21.6 deg implies on its branch
  EXPECT_NEAR(h["hip_q_max_implied_deg"].get<double>(), 21.6 - std::acos(0.1 / 0.13) / kDeg, 1e-12);
}

TEST(LinearMotorHeuristic, Eq25IsTheRatioOfEqs22And23) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> a(-3, 3), d(0.02, 0.12);
  for (int t = 0; t < 50; ++t) {
    const double dA = d(rng), dB = d(rng), l = 0.426, qA = a(rng), qB = a(rng), qa = a(rng) / 3,
                 qk = a(rng) / 3;
    const double X = qA - qa - qB - qk;
    const double J22 = (dA * dB * std::sin(X) + l * dA * std::sin(qA - qa)),
                 J23 = (dA * dB * std::sin(X) - l * dB * std::sin(qB + qk));
    EXPECT_NEAR(eq25_ratio(dA, dB, l, qA, qB, qa, qk), J22 / J23,
                1e-9 * (1 + std::fabs(J22 / J23)));
  }
}

TEST(LinearMotorHeuristic, Eq29HasTheWrongSign) {
  // l >> d_A, d_B: eq 25 tends to +(d_A/d_B) sin(q_a - q_A) / sin(q_k + q_B), the negative
  // of the printed eq 29
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> a(-3, 3);
  for (int t = 0; t < 50; ++t) {
    const double qA = a(rng), qB = a(rng), qa = a(rng), qk = a(rng);
    if (std::fabs(std::sin(qk + qB)) < 0.2) continue;
    const double limit = eq25_ratio(0.05, 0.1, 1e6, qA, qB, qa, qk);
    EXPECT_NEAR(limit, -eq29_printed(0.05, 0.1, qA, qB, qa, qk), 1e-5);
  }
  // the case study of sec 5.3 wants r_ak ~ +1 (Fig. 14); the exact eq 25 gives it at the
  // paper's heuristic design, the printed eq 29 gives about -1
  const nlohmann::json heuristic = paper_heuristic_json();  // a range-for over a member of
                                                           // a temporary would dangle
  for (const auto& r : heuristic["table3_case_study"]["ratios"]) {
    EXPECT_GT(r["eq25_exact"].get<double>(), 0.9) << r.dump();
    EXPECT_LT(r["eq29_printed"].get<double>(), -0.9) << r.dump();
  }
}

TEST(LinearMotorHeuristic, Eq28IsEq23WithTheOppositeQB) {
  // eq 23 with d_A = 0 against eq 28: equal once q_B is turned by pi, not as printed
  double as_printed = 0;
  for (double qB : {0.5, 2.0, 4.07}) {
    for (double qk : {0.1, 0.6, 1.2}) {
      const double exact = eq23_lever(0, 0.1, 0.426, 0, qB, 0, qk);
      EXPECT_NEAR(eq28_printed(0.1, 0.426, qB + M_PI, qk), exact, 1e-15);
      as_printed = std::max(as_printed, std::fabs(eq28_printed(0.1, 0.426, qB, qk) - exact));
    }
  }
  EXPECT_GT(as_printed, 0.01);
}

// the numbers docs/paper-errata.md quotes from these evaluations
TEST(LinearMotorHeuristic, ErrataQuoteTheEvaluation) {
  namespace dq = doc_quotes;
  const std::string doc = dq::read_doc("docs/paper-errata.md");
  const nlohmann::json h = paper_heuristic_json();
  dq::expect_quotes(doc, "13.3° = " + dq::fixed(h["table2"][0]["qAB_deg"], 2) + "°");
  dq::expect_quotes(doc, "66° = " + dq::fixed(h["table2"][1]["qAB_deg"], 2) + "°");
  dq::expect_quotes(doc, "q_hmax = " + dq::fixed(h["hip_q_max_implied_deg"], 1) + "°");
  dq::expect_quotes(doc, "would need " + dq::fixed(h["hip_q_max_other_sign_deg"], 1) + "°");
  double e_lo = 1e9, e_hi = -1e9, p_lo = 1e9, p_hi = -1e9;
  for (const auto& r : h["table3_case_study"]["ratios"]) {
    e_lo = std::min(e_lo, r["eq25_exact"].get<double>());
    e_hi = std::max(e_hi, r["eq25_exact"].get<double>());
    p_lo = std::min(p_lo, r["eq29_printed"].get<double>());
    p_hi = std::max(p_hi, r["eq29_printed"].get<double>());
  }
  dq::expect_quotes(doc, "the exact eq 25 gives +" + dq::fixed(e_lo, 2) + " to +" + dq::fixed(e_hi, 2) +
                             " over knee angles 10–70°, the printed eq 29 " + dq::fixed(p_lo, 2) +
                             " to " + dq::fixed(p_hi, 2));
}

}  // namespace
}  // namespace sinew::linear_motor
