// The paper's bi-articular heuristic (sec 5.3, Table 3) run on our D
// (examples/linear_motor/biarticular_heuristic.h): each step checked against what it claims
// (the scanned q_B is a minimum of the knee force; the approximate ratio equals the chosen
// extreme at the ankle's peak; the closed forms it uses agree with the generated kernels),
// and docs/linear_motor.md's Table 3 against the result.
#include <gtest/gtest.h>

#include <cmath>

#include "examples/linear_motor/biarticular_heuristic.h"
#include "examples/linear_motor/motions.h"
#include "examples/linear_motor/paper_heuristic.h"
#include "generated/registry.h"
#include "tests/unit/doc_quotes.h"

namespace sinew::linear_motor {
namespace {

struct Fixture {
  FunctionTableModel kernels{linked_model("human_leg_motors"), "linked"};
  LegDesigner designer{kernels, design_samples(desired_motions())};
  BiarticularHeuristic h = biarticular_heuristic(designer);
};
const Fixture& fx() {
  static const Fixture f;
  return f;
}

TEST(LinearMotorBiarticular, StepsDoWhatTheyClaim) {
  const Fixture& f = fx();
  const BiarticularHeuristic& h = f.h;
  const auto& d = f.designer.samples();
  // step 1: q_B is a minimum of max |Gamma_k| / |J_k,ak(d_A = 0)| (one grid step either side)
  auto knee_force = [&](double qB) {
    double m = 0;
    for (const auto& s : d)
      m = std::max(m, std::abs(s.tau[1]) / std::abs(eq23_lever(0, h.dB, 0.426, 0, qB, 0, s.q[1])));
    return m;
  };
  EXPECT_NEAR(knee_force(h.qB), h.knee_force, 1e-9 * h.knee_force);
  EXPECT_GE(knee_force(h.qB + 0.002), h.knee_force);
  EXPECT_GE(knee_force(h.qB - 0.002), h.knee_force);
  // no lever arm can beat d_B: the knee force is at least the knee's peak torque / 0.1 m
  double peak_k = 0;
  for (const auto& s : d) peak_k = std::max(peak_k, std::abs(s.tau[1]));
  EXPECT_GE(h.knee_force, peak_k / 0.1);
  // the kernels' M_ak lever arms at d_A = 0 are eq 23's (identity against the generated code)
  Eigen::VectorXd p = h.p;
  p[f.designer.param("dA_ak")] = 0;
  Eigen::Matrix<double, 5, 3, Eigen::RowMajor> J;
  const double qd[3] = {0, 0, 0};
  const int jac = f.kernels.require("motor_length_jacobian");
  for (size_t i = 0; i < d.size(); i += 97) {
    f.kernels.eval(jac, d[i].q.data(), qd, p.data(), J.data());
    EXPECT_NEAR(std::abs(J(kMak, 1)), std::abs(eq23_lever(0, h.dB, 0.426, 0, h.qB, 0, d[i].q[1])),
                1e-12);
  }
  // step 2: the approximate ratio (eq 30, sign corrected) is the chosen extreme at the peak
  EXPECT_NEAR(h.dA / h.dB * std::sin(h.qa_peak - h.qA) / h.sign_knee, h.ratio, 1e-12);
  EXPECT_EQ(h.ratio, h.max_minus <= h.max_plus ? 1.0 : -1.0);
  // step 3 / Table 3: the forces solve the complete model; the heuristic is above the bound
  // and the optimiser (architecture 3, docs/linear_motor.md) must not be worse than it
  EXPECT_GE(h.result.c1, h.result.lower_bound * (1 - 1e-9));
  ASSERT_EQ(h.result.motors.size(), 3u);
  const Eigen::MatrixXd F = f.designer.forces(h.result.arch, h.p);
  EXPECT_NEAR(F.cwiseAbs().maxCoeff(), h.result.c1, 1e-9 * h.result.c1);
}

// a D whose knee sweeps 190 deg: every q_B puts M_ak's knee lever arm through zero, so step 1
// has no singularity-free choice; the heuristic says so instead of throwing
TEST(LinearMotorBiarticular, StepWithoutSingularityFreeChoiceIsReported) {
  std::vector<DesignSample> d;
  for (int i = 0; i <= 40; ++i) {
    DesignSample s;
    s.q = Eigen::Vector3d(0, -0.1 + 190.0 * M_PI / 180 * i / 40, 0);
    s.qd.setZero();
    s.tau = Eigen::Vector3d(10, 20, 10);
    s.weight = 0.01;
    d.push_back(s);
  }
  const FunctionTableModel kernels(linked_model("human_leg_motors"), "linked");
  const LegDesigner designer(kernels, d);
  BiarticularHeuristic h;
  ASSERT_NO_THROW(h = biarticular_heuristic(designer));
  EXPECT_NE(h.failure.find("step 1"), std::string::npos) << h.failure;
  EXPECT_TRUE(biarticular_heuristic_json(h).contains("failure"));
}

TEST(LinearMotorBiarticular, DocQuotesTable3) {
  const nlohmann::json j = biarticular_heuristic_json(fx().h);
  namespace dq = doc_quotes;
  const std::string doc = dq::read_doc("docs/linear_motor.md");
  ASSERT_FALSE(doc.empty());
  for (const auto& m : j["motors"])
    dq::expect_quotes(doc, "| " + m["motor"].get<std::string>() + " | " + dq::fixed(m["C1"], 1) +
                               " | " + dq::fixed(m["paper_C1"], 1) + " | " +
                               dq::fixed(m["C2"].get<double>() / 1e5, 2) + " | " +
                               dq::fixed(m["paper_C2"].get<double>() / 1e5, 2) + " |");
  dq::expect_quotes(doc, "| total | " + dq::fixed(j["C1"], 1) + " | 776.1 | " +
                             dq::fixed(j["C2"].get<double>() / 1e5, 2) + " | 6.40 |");
  dq::expect_quotes(doc, "q_B = " + dq::fixed(j["step1"]["qB_deg"], 1) + "°");
  dq::expect_quotes(doc, "q_A = " + dq::fixed(j["step2"]["qA_deg"], 1) + "°");
  dq::expect_quotes(doc, "|J_hh| = " + dq::fixed(j["step3"]["hip_lever_at_peak_m"], 3) +
                             " m at q_h = " + dq::fixed(j["step3"]["qh_peak_deg"], 1) + "°");
  dq::expect_quotes(doc, "max |Γ_a + Γ_k| = " + dq::fixed(j["step2"]["max_Ga_plus_Gk"], 1) +
                             " N m is smaller than max |Γ_a − Γ_k| = " +
                             dq::fixed(j["step2"]["max_Ga_minus_Gk"], 1) + " N m");
  dq::expect_quotes(doc,
                    "q_a = " + dq::fixed(j["step2"]["qa_peak_deg"], 1) + "° (the paper: −12°)");
  dq::expect_quotes(doc, "q_ABa = " + dq::fixed(j["step3"]["qABa_deg"], 1) + "°");
}

}  // namespace
}  // namespace sinew::linear_motor
