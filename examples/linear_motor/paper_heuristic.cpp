#include "examples/linear_motor/paper_heuristic.h"

#include <algorithm>
#include <cmath>

namespace sinew::linear_motor {

namespace {
constexpr double kDeg = M_PI / 180;
}

double eq21_qab(double dA, double dB, double q_max, int branch) {
  return branch * std::acos(std::min(dA / dB, dB / dA)) - q_max;
}

double eq25_ratio(double dA, double dB, double l, double qA, double qB, double qa, double qk) {
  const double X = qA - qa - qB - qk;
  return dA / dB * (dB * std::sin(X) + l * std::sin(qA - qa)) /
         (dA * std::sin(X) - l * std::sin(qB + qk));
}

double eq29_printed(double dA, double dB, double qA, double qB, double qa, double qk) {
  return -dA / dB * std::sin(qa - qA) / std::sin(qk + qB);
}

double eq23_lever(double dA, double dB, double l, double qA, double qB, double qa, double qk) {
  const double X = qA - qa - qB - qk;
  const double AB = std::sqrt(dA * dA + dB * dB + l * l + 2 * dA * dB * std::cos(X) +
                              2 * l * dA * std::cos(qA - qa) + 2 * l * dB * std::cos(qB + qk));
  return (dA * dB * std::sin(X) - l * dB * std::sin(qB + qk)) / AB;
}

double eq28_printed(double dB, double l, double qB, double qk) {
  return dB * l * std::sin(qB + qk) /
         std::sqrt(dB * dB + l * l - 2 * dB * l * std::cos(qB + qk));
}

nlohmann::json paper_heuristic_json() {
  nlohmann::json out;
  // sec 4.3: d_A = 0.1 m; the stated d_B, q_jmax and branch of each joint. The paper states
  // the ankle's branch (10-170 deg) and the hip's (190-350 deg); the knee's is the one on
  // which eq 21 gives the printed -90.6 deg. The hip's q_max is not printed: the value its
  // -21.6 deg implies on its stated branch is reported instead.
  struct Joint {
    const char* name;
    double dB, q_max_deg;  // q_max_deg: NaN = not printed
    int branch;
    double paper_qab_deg;
  };
  const double hip_q_max = -std::acos(0.1 / 0.13) / kDeg + 21.6;  // eq 21 solved for q_max
  const Joint joints[3] = {{"ankle", 0.2, -13.3, +1, 73.3},
                           {"knee", 0.11, 66.0, -1, -90.6},
                           {"hip", 0.13, hip_q_max, -1, -21.6}};
  nlohmann::json table2 = nlohmann::json::array();
  for (const Joint& j : joints) {
    const double qab = eq21_qab(0.1, j.dB, j.q_max_deg * kDeg, j.branch) / kDeg;
    table2.push_back({{"joint", j.name},
                      {"dA_m", 0.1},
                      {"dB_m", j.dB},
                      {"q_max_deg", j.q_max_deg},
                      {"q_max_printed", std::string(j.name) != "hip"},
                      {"branch", j.branch > 0 ? "10-170 deg" : "190-350 deg"},
                      {"qAB_deg", qab},
                      {"paper_qAB_deg", j.paper_qab_deg},
                      // q_AB + q at the peak, folded into [0, 360): on the stated branch?
                      {"qAB_plus_q_max_deg", std::fmod(qab + j.q_max_deg + 360.0, 360.0)}});
  }
  out["table2"] = table2;
  out["hip_q_max_implied_deg"] = hip_q_max;
  out["hip_q_max_other_sign_deg"] = std::acos(0.1 / 0.13) / kDeg + 21.6;

  // sec 5.3's heuristic M_ak: d_A = d_B = 0.1 m, q_A = 78 deg, q_B = 233 deg, l = 0.426 m, at
  // the ankle's torque peak q_a = -12 deg and knee angles over its flexion. The paper wants
  // r_ak ~ +1 there (Fig. 14); eq 25 (exact) gives it, the printed eq 29/30 gives -1.
  const double dA = 0.1, dB = 0.1, l = 0.426, qA = 78 * kDeg, qB = 233 * kDeg, qa = -12 * kDeg;
  nlohmann::json ratios = nlohmann::json::array();
  double eq28_err = 0;
  for (double qk_deg : {10.0, 30.0, 50.0, 70.0}) {
    const double qk = qk_deg * kDeg;
    const double sgn = std::sin(qk + qB) > 0 ? 1 : -1;
    ratios.push_back({{"qk_deg", qk_deg},
                      {"eq25_exact", eq25_ratio(dA, dB, l, qA, qB, qa, qk)},
                      {"eq29_printed", eq29_printed(dA, dB, qA, qB, qa, qk)},
                      {"eq30_printed", -dA / dB * std::sin(qa - qA) / sgn}});
    // eq 28 against eq 23 as d_A -> 0, at q_B and at q_B + pi
    eq28_err = std::max(eq28_err, std::fabs(eq28_printed(dB, l, qB + M_PI, qk) -
                                            eq23_lever(0, dB, l, qA, qB, qa, qk)));
  }
  out["table3_case_study"] = {{"dA_m", dA}, {"dB_m", dB}, {"l_m", l}, {"qA_deg", 78},
                              {"qB_deg", 233}, {"qa_deg", -12}, {"ratios", ratios}};
  out["eq28_equals_eq23_dA0_with_qB_plus_pi_max_error_m"] = eq28_err;
  out["eq28_and_eq23_dA0_at_qk30deg_m"] = {eq28_printed(dB, l, 233 * kDeg, 30 * kDeg),
                                          eq23_lever(0, dB, l, 0, 233 * kDeg, 0, 30 * kDeg)};
  return out;
}

}  // namespace sinew::linear_motor
