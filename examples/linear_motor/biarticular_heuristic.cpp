#include "examples/linear_motor/biarticular_heuristic.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "examples/linear_motor/paper_heuristic.h"

namespace sinew::linear_motor {

namespace {

constexpr double kDeg = M_PI / 180;
constexpr double kCalf = 0.426;  // l of eqs 22-23: L_calf of specs/human_leg_motors.yaml
constexpr double kRadius = 0.1;  // r_A = r_B = r_Aj (sec 5.3 and 4.3)
constexpr double kMargin = 10 * kDeg;

// eqs 16-17: the signed lever arm of a mono-articular motor
double mono_lever(double dA, double dB, double qab_plus_q) {
  return dA * dB * std::sin(qab_plus_q) /
         std::sqrt(dA * dA + dB * dB - 2 * dA * dB * std::cos(qab_plus_q));
}

// the force a lever arm lever(q) needs to give |tau| at every sample: max |tau| / |lever|;
// infinite if the lever arm changes sign or passes within the margin of a singularity
template <class Lever>
double needed_force(const std::vector<DesignSample>& d, const std::vector<double>& tau,
                    Lever lever) {
  double f = 0, sign = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    const double h = lever(d[i].q);
    if (h == 0 || (sign != 0 && (h > 0) != (sign > 0)))
      return std::numeric_limits<double>::infinity();
    sign = h;
    f = std::max(f, std::abs(tau[i]) / std::abs(h));
  }
  return f;
}

// eq 21 on one branch (+1: 10 < q_AB + q < 170 deg, -1: 190-350 deg), moved into the interval
// that keeps q_AB + q on that branch with the 10 deg margin over D (sec 4.1), as
// LegDesigner::heuristic does; NaN where the joint's range leaves the branch no such interval
double eq21_on_branch(double dA, double dB, double q_peak, int branch, double qmin, double qmax) {
  const double lo = branch > 0 ? kMargin - qmin : -M_PI + kMargin - qmin;
  const double hi = branch > 0 ? M_PI - kMargin - qmax : -kMargin - qmax;
  if (lo > hi) return std::nan("");
  return std::clamp(eq21_qab(dA, dB, q_peak, branch), lo, hi);
}

// the sec 4.3 mono-articular design on the branch that needs the smaller force for tau; NaN
// where neither branch keeps the motor off its singularity over D
double mono_design(const std::vector<DesignSample>& d, int joint, const std::vector<double>& tau,
                   double dB, double q_peak, double qmin, double qmax) {
  double best = std::numeric_limits<double>::infinity(), qab_best = std::nan("");
  for (int branch : {+1, -1}) {
    const double qab = eq21_on_branch(kRadius, dB, q_peak, branch, qmin, qmax);
    if (std::isnan(qab)) continue;
    const double f = needed_force(
        d, tau, [&](const Eigen::Vector3d& q) { return mono_lever(kRadius, dB, qab + q[joint]); });
    if (f < best) best = f, qab_best = qab;
  }
  return std::isfinite(best) ? qab_best : std::nan("");
}

}  // namespace

BiarticularHeuristic biarticular_heuristic(const LegDesigner& designer) {
  const std::vector<DesignSample>& d = designer.samples();
  BiarticularHeuristic h;
  std::vector<double> ga(d.size()), gk(d.size()), gh(d.size());
  Eigen::Vector3d qmin = Eigen::Vector3d::Constant(1e9), qmax = -qmin;
  double peak_a = 0, peak_h = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    ga[i] = d[i].tau[0];
    gk[i] = d[i].tau[1];
    gh[i] = d[i].tau[2];
    qmin = qmin.cwiseMin(d[i].q);
    qmax = qmax.cwiseMax(d[i].q);
    if (std::abs(ga[i]) > peak_a) peak_a = std::abs(ga[i]), h.qa_peak = d[i].q[0];
    if (std::abs(gh[i]) > peak_h) peak_h = std::abs(gh[i]), h.qh_peak = d[i].q[2];
  }

  // step 1: d_B = r_B; q_B over a 0.1 deg grid, the smallest knee force with A at O_a
  h.dB = kRadius;
  h.knee_force = std::numeric_limits<double>::infinity();
  for (int k = -1800; k < 1800; ++k) {
    const double qB = k * 0.1 * kDeg;
    const double f = needed_force(d, gk, [&](const Eigen::Vector3d& q) {
      return eq23_lever(0, h.dB, kCalf, 0, qB, 0, q[1]);
    });
    if (f < h.knee_force) h.knee_force = f, h.qB = qB;
  }
  if (!std::isfinite(h.knee_force)) {
    h.failure =
        "step 1: no q_B keeps M_ak's knee lever arm off its singularity over D (the knee's "
        "range is 180 deg or more)";
    return h;
  }
  h.sign_knee = std::sin(qmin[1] + h.qB) > 0 ? 1 : -1;

  // step 2: the extreme ratios +-r_A/r_B = +-1 (Fig. 14); the one with the smaller maximum
  for (size_t i = 0; i < d.size(); ++i) {
    h.max_minus = std::max(h.max_minus, std::abs(ga[i] - gk[i]));
    h.max_plus = std::max(h.max_plus, std::abs(ga[i] + gk[i]));
    h.max_alone = std::max(h.max_alone, std::abs(ga[i]));
  }
  h.ratio = h.max_minus <= h.max_plus ? 1 : -1;
  // eq 30 with its sign corrected: r~ = (d_A/d_B) sin(q_a - q_A) / sgn sin(q_k + q_B); d_A = r_A
  // and sin(q_a* - q_A) = r~ sgn at the ankle's peak q_a*
  h.dA = kRadius;
  h.qA = h.qa_peak - std::asin(h.ratio * h.sign_knee);

  // step 3: the exact ratio (eq 25) at every sample, then the sec 4.3 mono-articular ankle
  std::vector<double> gam(d.size());
  double peak_am = 0;
  for (size_t i = 0; i < d.size(); ++i) {
    const Eigen::Vector3d& q = d[i].q;
    gam[i] = ga[i] - eq25_ratio(h.dA, h.dB, kCalf, h.qA, h.qB, q[0], q[1]) * gk[i];
    if (std::abs(gam[i]) > peak_am) peak_am = std::abs(gam[i]), h.qa_peak_am = q[0];
  }
  h.dBa = 0.11;  // the paper's choice (sec 5.3: a small range and an off-centre peak)
  h.qABa = mono_design(d, 0, gam, h.dBa, h.qa_peak_am, qmin[0], qmax[0]);
  if (std::isnan(h.qABa)) {
    h.failure = "step 3: eq 21 leaves M_a no singularity-free branch over D";
    return h;
  }
  // the hip as in sec 4.3: d_Bh = 0.13 m
  h.dBh = 0.13;
  h.qABh = mono_design(d, 2, gh, h.dBh, h.qh_peak, qmin[2], qmax[2]);
  if (std::isnan(h.qABh)) {
    h.failure = "step 3: eq 21 leaves M_h no singularity-free branch over D";
    return h;
  }
  h.hip_lever_at_peak = std::abs(mono_lever(kRadius, h.dBh, h.qABh + h.qh_peak));

  h.p = designer.defaults();
  auto set = [&](const char* name, double v) { h.p[designer.param(name)] = v; };
  set("dA_a", kRadius);
  set("dB_a", h.dBa);
  set("qAB_a", h.qABa);
  set("dA_ak", h.dA);
  set("qA_ak", h.qA);
  set("dB_ak", h.dB);
  set("qB_ak", h.qB);
  set("dA_h", kRadius);
  set("dB_h", h.dBh);
  set("qAB_h", h.qABh);
  h.result = designer.evaluate(architectures()[2], h.p);
  return h;
}

nlohmann::json biarticular_heuristic_json(const BiarticularHeuristic& h) {
  if (!h.failure.empty()) return {{"architecture", 3}, {"failure", h.failure}};
  // the paper's Table 3, heuristic rows: C1 N, C2 1e5 N^2 s
  struct Row {
    const char* motor;
    double c1, c2;
  };
  const Row paper[3] = {{"Ma", 741, 3.06}, {"Mak", 776.1, 2.02}, {"Mh", 467.3, 1.32}};
  nlohmann::json motors = nlohmann::json::array();
  for (size_t i = 0; i < h.result.motors.size(); ++i) {
    const MotorDesign& m = h.result.motors[i];
    nlohmann::json params;
    for (size_t k = 0; k < m.names.size(); ++k) params[m.names[k]] = m.values[k];
    motors.push_back({{"motor", motor_name(m.motor)},
                      {"params", params},
                      {"C1", m.c1},
                      {"C2", m.c2},
                      {"paper_C1", paper[i].c1},
                      {"paper_C2", paper[i].c2 * 1e5}});
  }
  return {{"architecture", 3},
          {"step1",
           {{"dB_m", h.dB},
            {"qB_deg", h.qB / kDeg},
            {"knee_force_N", h.knee_force},
            {"sign_sin_qk_qB", h.sign_knee},
            {"paper_qB_deg", -127}}},
          {"step2",
           {{"max_Ga_minus_Gk", h.max_minus},
            {"max_Ga_plus_Gk", h.max_plus},
            {"max_Ga", h.max_alone},
            {"ratio", h.ratio},
            {"qa_peak_deg", h.qa_peak / kDeg},
            {"dA_m", h.dA},
            {"qA_deg", h.qA / kDeg},
            {"paper_qA_deg", 78},
            {"paper_qa_peak_deg", -12}}},
          {"step3",
           {{"dBa_m", h.dBa},
            {"qa_peak_am_deg", h.qa_peak_am / kDeg},
            {"qABa_deg", h.qABa / kDeg},
            {"paper_qABa_deg", 53.3},
            {"dBh_m", h.dBh},
            {"qABh_deg", h.qABh / kDeg},
            {"qh_peak_deg", h.qh_peak / kDeg},
            {"hip_lever_at_peak_m", h.hip_lever_at_peak},
            {"paper_qABh_deg", -21.6}}},
          {"motors", motors},
          {"C1", h.result.c1},
          {"C2", h.result.c2},
          {"paper_C1", 776.1},
          {"paper_C2", 6.4e5}};
}

namespace {

nlohmann::json curve(const std::vector<double>& x, const std::vector<double>& y,
                     const std::string& label, const std::string& style = "line") {
  return {{"x", x}, {"y", y}, {"label", label}, {"style", style}};
}

}  // namespace

nlohmann::json biarticular_heuristic_figures(const BiarticularHeuristic& h,
                                             const LegDesigner& designer) {
  const std::vector<DesignSample>& d = designer.samples();
  nlohmann::json figs = nlohmann::json::array();
  // Fig 5: |J_jj| against q_AB + q, d_A = 0.1 m; the line breaks at the singularities
  {
    nlohmann::json ss = nlohmann::json::array();
    for (double dB : {0.11, 0.13, 0.15, 0.2, 0.4, 1.0}) {
      std::vector<double> x, y;
      for (int k = 0; k <= 720; ++k) {
        x.push_back(k * 0.5);
        y.push_back(k % 360 == 0 ? 0.0 : std::abs(mono_lever(0.1, dB, k * 0.5 * kDeg)));
      }
      char label[32];
      std::snprintf(label, sizeof label, "d_B = %.2f m", dB);
      ss.push_back(curve(x, y, label));
    }
    figs.push_back(
        {{"id", "fig05_mono_lever_arm"},
         {"kind", "curves"},
         {"title", "|J_jj| against q_AB + q_j for d_A = 0.1 m (eqs 16-17)"},
         {"xlabel", "q_AB + q_j (deg)"},
         {"panels",
          {{{"ylabel", "|J_jj| (m)"}, {"series", ss}, {"legend", "outside"}, {"hlines", {0.1}}}}}});
  }
  // Fig 12: |J_k,ak| (eq 23) against q_k + q_B for several q_a - q_A; l = 0.43, d_A = 0.05,
  // d_B = 0.1 (the paper's values): it varies little with q_a - q_A
  {
    nlohmann::json ss = nlohmann::json::array();
    for (double y_deg : {-180.0, -90.0, 0.0, 90.0}) {
      std::vector<double> x, y;
      for (int k = 0; k <= 720; ++k) {
        x.push_back(k * 0.5);
        y.push_back(std::abs(eq23_lever(0.05, 0.1, 0.43, 0, 0, -y_deg * kDeg, k * 0.5 * kDeg)));
      }
      ss.push_back(curve(x, y, "q_a - q_A = " + std::to_string(static_cast<int>(y_deg)) + " deg",
                         y_deg == 0 ? "line" : "dashed"));
    }
    figs.push_back({{"id", "fig12_biarticular_knee_lever"},
                    {"kind", "curves"},
                    {"title", "|J_k,ak| (eq 23), l = 0.43 m, d_A = 0.05 m, d_B = 0.1 m"},
                    {"xlabel", "q_k + q_B (deg)"},
                    {"panels",
                     {{{"ylabel", "|J_k,ak| (m)"},
                       {"series", ss},
                       {"legend", "outside"},
                       {"hlines", {0.1}}}}}});
  }
  const double deg = 180 / M_PI;
  std::vector<double> qa, qk, abs_gk, gm, gp, g0, approx, exact;
  double qk_lo = 1e9, qk_hi = -1e9, qa_lo = 1e9, qa_hi = -1e9;
  for (const DesignSample& s : d) {
    qa.push_back(s.q[0] * deg);
    qk.push_back(s.q[1] * deg);
    qk_lo = std::min(qk_lo, s.q[1]), qk_hi = std::max(qk_hi, s.q[1]);
    qa_lo = std::min(qa_lo, s.q[0]), qa_hi = std::max(qa_hi, s.q[0]);
    abs_gk.push_back(std::abs(s.tau[1]));
    gm.push_back(std::abs(s.tau[0] - s.tau[1]));
    gp.push_back(std::abs(s.tau[0] + s.tau[1]));
    g0.push_back(std::abs(s.tau[0]));
    const double r_approx = h.dA / h.dB * std::sin(s.q[0] - h.qA) / h.sign_knee;
    approx.push_back(s.tau[0] - r_approx * s.tau[1]);
    exact.push_back(s.tau[0] -
                    eq25_ratio(h.dA, h.dB, kCalf, h.qA, h.qB, s.q[0], s.q[1]) * s.tau[1]);
  }
  // Fig 13: step 1, F |J_k,ak(d_A = 0)| over the knee's range against |Gamma_k| over D
  {
    std::vector<double> x, y;
    for (int k = 0; k <= 200; ++k) {
      const double q = qk_lo + (qk_hi - qk_lo) * k / 200.0;
      x.push_back(q * deg);
      y.push_back(h.knee_force * std::abs(eq23_lever(0, h.dB, kCalf, 0, h.qB, 0, q)));
    }
    char title[96];
    std::snprintf(title, sizeof title,
                  "Step 1: M_ak as a knee motor, A at the ankle (q_B = %.1f deg, F = %.0f N)",
                  h.qB * deg, h.knee_force);
    figs.push_back(
        {{"id", "fig13_biarticular_knee_qB"},
         {"kind", "curves"},
         {"title", title},
         {"xlabel", "q_k (deg)"},
         {"panels",
          {{{"ylabel", "knee torque (N m)"},
            {"legend", "outside"},
            {"series",
             {curve(qk, abs_gk, "|torque| over D", "points"), curve(x, y, "F |J_k,ak|")}}}}}});
  }
  // Fig 14: |Ga - Gk|, |Ga + Gk|, |Ga| against q_a
  figs.push_back({{"id", "fig14_ankle_ratio_choice"},
                  {"kind", "curves"},
                  {"title", "Step 2: the extreme ratios r_ak = +1 and -1"},
                  {"xlabel", "q_a (deg)"},
                  {"panels",
                   {{{"ylabel", "ankle torque (N m)"},
                     {"series",
                      {curve(qa, gm, "|Ga - Gk|", "points"), curve(qa, gp, "|Ga + Gk|", "points"),
                       curve(qa, g0, "|Ga|", "points")}}}}}});
  // Fig 15: approximate (eq 30, sign corrected) and exact (eq 25) Gamma_a - r_ak Gamma_k
  figs.push_back({{"id", "fig15_ankle_mono_torque"},
                  {"kind", "curves"},
                  {"title", "Torque left to the mono-articular ankle motor"},
                  {"xlabel", "q_a (deg)"},
                  {"panels",
                   {{{"ylabel", "torque (N m)"},
                     {"series",
                      {curve(qa, approx, "Ga - r~ Gk (eq 30)", "points"),
                       curve(qa, exact, "Ga - r_ak Gk (eq 25)", "points")}}}}}});
  // Fig 16: step 3, the ankle motor's F |J_aa| against |Gamma_am| over D
  {
    std::vector<double> abs_am, x, y;
    for (double v : exact) abs_am.push_back(std::abs(v));
    double f = 0;
    for (size_t i = 0; i < d.size(); ++i)
      f = std::max(f, abs_am[i] / std::abs(mono_lever(kRadius, h.dBa, h.qABa + d[i].q[0])));
    for (int k = 0; k <= 200; ++k) {
      const double q = qa_lo + (qa_hi - qa_lo) * k / 200.0;
      x.push_back(q * deg);
      y.push_back(f * std::abs(mono_lever(kRadius, h.dBa, h.qABa + q)));
    }
    char title[96];
    std::snprintf(title, sizeof title,
                  "Step 3: M_a for Ga - r_ak Gk (d_Ba = %.2f m, q_ABa = %.1f deg, F = %.0f N)",
                  h.dBa, h.qABa * deg, f);
    figs.push_back(
        {{"id", "fig16_ankle_mono_design"},
         {"kind", "curves"},
         {"title", title},
         {"xlabel", "q_a (deg)"},
         {"panels",
          {{{"ylabel", "ankle torque (N m)"},
            {"legend", "outside"},
            {"series",
             {curve(qa, abs_am, "|Ga - r_ak Gk| over D", "points"), curve(x, y, "F |J_aa|")}}}}}});
  }
  return figs;
}

}  // namespace sinew::linear_motor
