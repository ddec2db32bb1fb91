// `sinew reproduce bird-leg` checked against independent results, not against its own output:
//  - Sinew's equilibrium solves the paper's closed-form equations (eq 13, 18) once eq 6 is
//    corrected: the derived model and the hand derivation agree;
//  - the paper's printed equations, solved here, give the paper's printed numbers (to the
//    precision of its printed parameters): the differences are the erratum, not the solver;
//  - K_min is eq 29-30's max(y1 / r_d^2, y2 / r_c^2) at Sinew's equilibrium;
//  - the three special cases of sec 2.5 hold exactly;
//  - physics the paper states: one cable is never stable (det K(1:2, 1:2) < 0), three and
//    four ligaments are, and a single bi-articular ligament cannot stabilise the double
//    pendulum on either route (closed form: docs/paper-errata.md, section 5).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "examples/bird_leg/paper_equations.h"
#include "examples/reproduce.h"
#include "tests/unit/doc_quotes.h"

namespace sinew {
namespace {

namespace paper = bird_leg::paper;

class BirdLeg : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string path = ::testing::TempDir() + "bird_leg.json";
    ReproduceOptions opt;
    opt.json = path;
    std::stringstream sink;
    std::streambuf* old = std::cout.rdbuf(sink.rdbuf());
    status_ = reproduce_bird_leg(opt);
    std::cout.rdbuf(old);
    std::ifstream f(path);
    j_ = new nlohmann::json(nlohmann::json::parse(f));
  }
  static void TearDownTestSuite() { delete j_; }
  const nlohmann::json& j() const { return *j_; }
  static inline int status_ = -1;
  static inline nlohmann::json* j_ = nullptr;
};

Eigen::Vector4d vec4(const nlohmann::json& a) {
  return Eigen::Vector4d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>(),
                         a[3].get<double>());
}

TEST_F(BirdLeg, RunsCleanly) {
  EXPECT_EQ(status_, 0);
  EXPECT_TRUE(j()["failures"].empty()) << j()["failures"].dump(1);
  for (const char* key : {"l_meas", "qe", "Fe", "fig6", "K_min", "minors_K20000", "sec2_4_1",
                          "sec3", "sec4", "sec5"})
    EXPECT_TRUE(j().contains(key)) << key;
}

TEST_F(BirdLeg, EquilibriumSolvesThePapersCorrectedClosedForm) {
  const Eigen::Vector4d qe = vec4(j()["qe"]);
  const double Fe = j()["Fe"];
  const paper::Equilibrium hand =
      paper::solve_eq18(j()["l_meas"].get<double>(), qe + Eigen::Vector4d::Constant(0.02), 0.5,
                        paper::r_d, /*printed_eq6=*/false);
  ASSERT_TRUE(hand.converged);
  EXPECT_LT((hand.q - qe).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(hand.F, Fe, 1e-6);
  // Fig. 6 lengths too: `length` is the l - l0 solved, the paper's offset from its measured
  // length applied to ours; `paper_length` is the paper's label
  for (const auto& c : j()["fig6"]) {
    const double len = c["length"].get<double>();
    EXPECT_NEAR(len, c["paper_length"].get<double>() - 0.0523 + j()["l_meas"].get<double>(),
                1e-15);
    const paper::Equilibrium h = paper::solve_eq18(len, vec4(c["qe"]), c["Fe"].get<double>(),
                                                   paper::r_d, false);
    ASSERT_TRUE(h.converged);
    EXPECT_LT((h.q - vec4(c["qe"])).cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST_F(BirdLeg, PrintedEquationsGiveThePapersNumbers) {
  // sec 2.4: qe = [0.1288, -0.2779, 0.5749, -1.6494], Fe = 0.6268 mg for l - l0 = 0.0523;
  // the printed parameters have 3-4 digits, so agreement to a few 1e-3 is all they allow
  const paper::Equilibrium e = paper::solve_eq18(0.0523, Eigen::Vector4d(0.1, -0.3, 0.6, -1.6));
  ASSERT_TRUE(e.converged);
  const Eigen::Vector4d printed(0.1288, -0.2779, 0.5749, -1.6494);
  EXPECT_LT((e.q - printed).cwiseAbs().maxCoeff(), 4e-3);
  EXPECT_NEAR(e.F, 0.6268, 5e-3);
  // Fig. 6 forces
  const double len[4] = {0.0443, 0.0503, 0.0563, 0.0623}, F[4] = {0.0852, 0.4933, 0.8854, 1.2474};
  for (int c = 0; c < 4; ++c) {
    const paper::Equilibrium f = paper::solve_eq18(len[c], e.q, e.F);
    ASSERT_TRUE(f.converged);
    EXPECT_NEAR(f.F, F[c], 6e-3) << "case " << c;
  }
  // and the measured configuration's length with the printed eq 6 is the paper's 0.0523
  EXPECT_NEAR(paper::variable_length(Eigen::Vector4d(0.0493, -0.5055, 1.1088, -1.4057)), 0.0523,
              1e-4);
}

TEST_F(BirdLeg, Eq17DifferentiatesTheCorrectedEq6) {
  // eq 14-17 as printed against central differences of eq 9, with eq 6 corrected and printed
  for (double q4 : {-1.9, -1.65, -1.4, -1.0}) {
    const double h = 1e-6;
    const double corrected = (paper::l4(q4 + h, false) - paper::l4(q4 - h, false)) / (2 * h);
    const double printed = (paper::l4(q4 + h, true) - paper::l4(q4 - h, true)) / (2 * h);
    EXPECT_NEAR(paper::dl4_eq14(q4), corrected, 1e-9) << q4;
    EXPECT_GT(std::fabs(paper::dl4_eq14(q4) - printed), 1e-4) << q4;
  }
  // and with eq 17 in the gradient, eq 18 misses the paper's Fe = 0.6268 by far more than the
  // printed digits allow
  const double F17 = j()["printed_eqs"]["Fe_with_eq14_17"].get<double>();
  EXPECT_GT(std::fabs(F17 - 0.6268), 0.03);
  EXPECT_NEAR(j()["printed_eqs"]["Fe"].get<double>(), 0.6268, 5e-3);
}

TEST_F(BirdLeg, KminIsEq29And30AtTheEquilibrium) {
  const Eigen::Vector4d q = vec4(j()["qe"]);
  const double lG = std::hypot(paper::L_CoM - paper::L_at, paper::l_CoM - paper::l_at);
  // eq 3-4: l_G cos(t + theta_G) = (l_CoM - l_at) cos t + (L_CoM - L_at) sin t
  const double thetaG = std::atan2(-(paper::L_CoM - paper::L_at), paper::l_CoM - paper::l_at);
  const double t1 = q[0], t2 = t1 + q[1], t3 = t2 + q[2], t4 = t3 + q[3] + thetaG;
  const double y1 = paper::l_p * std::cos(t1) + paper::l_j * std::cos(t2) +
                    paper::l_c * std::cos(t3) + lG * std::cos(t4);
  const double y2 = paper::l_j * std::cos(t2) + paper::l_c * std::cos(t3) + lG * std::cos(t4);
  const double kmin = std::max(y1 / (paper::r_d * paper::r_d), y2 / (paper::r_c * paper::r_c));
  EXPECT_NEAR(j()["K_min"].get<double>(), kmin, 1e-6 * kmin);
}

TEST_F(BirdLeg, OneCableIsNeverStable) {
  EXPECT_LT(j()["minors_K20000"][1].get<double>(), 0);  // eq 38
  EXPECT_FALSE(j()["sec2_stable_for_some_K"].get<bool>());
}

TEST_F(BirdLeg, SpecialCasesOfSection25) {
  const auto& s = j()["sec2_5"];
  EXPECT_NEAR(s["knee_over_finger_dx"].get<double>(), 0, 1e-12);
  EXPECT_NEAR(s["com_over_finger_dx"].get<double>(), 0, 1e-12);
  EXPECT_NEAR(s["vertical_foot_q1"].get<double>(), 0, 1e-12);
}

TEST_F(BirdLeg, ThreeLigamentsAreStableWithThePapersRadii) {
  const auto& s = j()["sec3"];
  EXPECT_NEAR(s["Rc"].get<double>(), 0.0022, 5e-5);
  EXPECT_NEAR(s["Rd"].get<double>(), 0.0032, 5e-5);
  EXPECT_TRUE(s["stable"].get<bool>());
  // q1, q2 are the measured ones: the two ligaments balance those joints alone
  EXPECT_NEAR(s["qe"][0].get<double>(), 0.0493, 1e-6);
  EXPECT_NEAR(s["qe"][1].get<double>(), -0.5055, 1e-6);
  for (const auto& f : s["forces"]) EXPECT_GE(f.get<double>(), -1e-9);
}

TEST_F(BirdLeg, FourLigamentsRespectTheForceBoundAndStiffen) {
  const auto& s = j()["sec4"];
  for (const auto& f : s["F"]) EXPECT_GE(f.get<double>(), 0.05 - 1e-7);
  ASSERT_FALSE(s["K_min_identical"].is_null());
  EXPECT_GT(s["K_min_identical"].get<double>(), 1e4);
  EXPECT_LT(s["K_min_identical"].get<double>(), 2e5);
}

TEST_F(BirdLeg, HalfKneeHipStiffnessAtThePapersK) {
  // the threshold with K/2 on kh, kh2 lies between the identical-stiffness one and 2x it (the
  // knee-hip pair then has half the stiffness), and the paper's K = 60000 is above it here
  const auto& s = j()["sec4"];
  const double k_half = s["K_min_half_knee_hip"].get<double>(),
               k_all = s["K_min_identical"].get<double>();
  EXPECT_GE(k_half, k_all * (1 - 1e-9));
  EXPECT_LE(k_half, 2 * k_all * (1 + 1e-9));
  EXPECT_EQ(s["half_knee_hip_stable_at_K60000"].get<bool>(), k_half < 60000);
}

TEST_F(BirdLeg, Fig16dEndsWhereALigamentGoesSlack) {
  const auto& s = j()["sec3"];
  ASSERT_TRUE(s.contains("taut_dl_max"));
  // at the bisected end one force is (numerically) zero and the others are positive
  const auto& F = s["taut_dl_max_F"];
  int zero = 0;
  for (const auto& f : F) {
    EXPECT_GE(f.get<double>(), -1e-9);
    zero += f.get<double>() < 1e-5;
  }
  EXPECT_EQ(zero, 1);
  EXPECT_LT(s["taut_dl_max"].get<double>(), 0.001);
  EXPECT_FALSE(s["fig16d_taut"].get<bool>());
}

TEST_F(BirdLeg, S031GivesGreaterVariations) {
  // sec 2.4.1: S031 is closer to the hip (halfway to S032 in specs/bird_leg/quail_leg_s031.yaml); the
  // paper's statements: the CoM a bit below the knee and behind it in both cases, and greater
  // angular and force variations with the cable length for S031
  const auto& s = j()["sec2_4_1"];
  const auto &a = s["S031"], &b = s["S032"];
  EXPECT_NEAR(a["attachment_from_hip_m"].get<double>(), b["attachment_from_hip_m"].get<double>() / 2,
              1e-15);
  for (const auto* c : {&a, &b}) {
    EXPECT_GT((*c)["com_below_knee"].get<double>(), 0);
    EXPECT_LT((*c)["com_below_knee"].get<double>(), 0.02);  // "a bit"
    EXPECT_GT((*c)["com_behind_knee"].get<double>(), 0);
  }
  EXPECT_GT(a["dF_dl"].get<double>(), b["dF_dl"].get<double>());
  for (int i = 0; i < 4; ++i)
    EXPECT_GT(std::fabs(a["dq_dl"][i].get<double>()), std::fabs(b["dq_dl"][i].get<double>())) << i;
  // the S032 entry is sec 2.4's equilibrium
  EXPECT_LT((vec4(b["qe"]) - vec4(j()["qe"])).cwiseAbs().maxCoeff(), 1e-12);
}

// The numbers docs/paper-errata.md quotes from this reproduction, read from its JSON.
TEST_F(BirdLeg, ErrataQuoteTheReproduction) {
  namespace dq = doc_quotes;
  const std::string doc = dq::read_doc("docs/paper-errata.md");
  ASSERT_FALSE(doc.empty());
  const auto& pe = j()["printed_eqs"];
  dq::expect_quotes(doc, "l − l0 = " + dq::fixed(pe["l_meas"], 5) + " at the measured q");
  dq::expect_quotes(doc, "qe = " + dq::vector(pe["qe"], 4) + " with Fe = " +
                             dq::fixed(pe["Fe"], 4) + " mg");
  std::string printed_fig6 = "the Fig. 6 forces ";
  for (int c = 0; c < 4; ++c)
    printed_fig6 += dq::fixed(pe["fig6_Fe"][c], 4) + (c < 2 ? ", " : c == 2 ? " and " : "");
  dq::expect_quotes(doc, printed_fig6);
  dq::expect_quotes(doc, "Fe = " + dq::fixed(pe["Fe_with_eq14_17"], 4) + " mg, against the paper's");
  dq::expect_quotes(doc, "qe = " + dq::vector(j()["qe"], 4) + " with Fe = " +
                             dq::fixed(j()["Fe"], 4) + " mg");
  dq::expect_quotes(doc, "l − l0 = " + dq::fixed(j()["l_meas"], 5) + " at the measured q (l0");
  const double Fe = j()["Fe"].get<double>();
  dq::expect_quotes(doc, "Fe by " + std::to_string(static_cast<int>(std::lround(100 * (Fe / 0.6268 - 1)))) +
                             " % (" + dq::fixed(Fe, 4) + " against 0.6268 mg)");
  double dmin = 1e9, dmax = 0;
  for (const auto& c : j()["fig6"]) {
    const double d = c["Fe"].get<double>() - c["paper_Fe"].get<double>();
    dmin = std::min(dmin, d), dmax = std::max(dmax, d);
  }
  dq::expect_quotes(doc, "the Fig. 6 forces by " + dq::fixed(dmin, 3) + " to " +
                             dq::fixed(dmax, 3) + " mg");
  for (int c = 0; c < 4; ++c) {
    const auto& f = j()["fig6"][c];
    dq::expect_quotes(doc, "| " + f["case"].get<std::string>() + " | " +
                               dq::fixed(f["paper_length"], 4) + " | " + dq::fixed(f["length"], 4) +
                               " | " + dq::fixed(f["paper_Fe"], 4) + " | " +
                               dq::fixed(pe["fig6_Fe"][c], 4) + " | " + dq::fixed(f["Fe"], 4) +
                               " |");
  }
  dq::expect_quotes(doc, "K_min of eq 29–30 (" + dq::fixed(j()["K_min"], 0) + " against 18262 N/m)");
  const auto& s241 = j()["sec2_4_1"];
  dq::expect_quotes(doc, "S031: qe = " + dq::vector(s241["S031"]["qe"], 4) + ", Fe = " +
                             dq::fixed(s241["S031"]["Fe"], 4) + " mg; S032: Fe = " +
                             dq::fixed(s241["S032"]["Fe"], 4) + " mg");
  dq::expect_quotes(doc, "the CoM is " + dq::fixed(1000 * s241["S031"]["com_below_knee"].get<double>(), 1) +
                             " mm (S031) and " +
                             dq::fixed(1000 * s241["S032"]["com_below_knee"].get<double>(), 1) +
                             " mm (S032) below the knee, " +
                             dq::fixed(1000 * s241["S031"]["com_behind_knee"].get<double>(), 1) +
                             " mm and " +
                             dq::fixed(1000 * s241["S032"]["com_behind_knee"].get<double>(), 1) +
                             " mm behind it");
  dq::expect_quotes(doc, "dF/dl is " + dq::fixed(s241["S031"]["dF_dl"], 1) + " (S031) against " +
                             dq::fixed(s241["S032"]["dF_dl"], 1) + " (S032)");
  dq::expect_quotes(doc, dq::fixed(1000 * s241["S031"]["attachment_from_hip_m"].get<double>(), 1) +
                             " mm from the hip instead of " +
                             dq::fixed(1000 * s241["S032"]["attachment_from_hip_m"].get<double>(), 1) +
                             " mm");
  const auto& s4 = j()["sec4"];
  dq::expect_quotes(doc, "qe = " + dq::vector(s4["qe"], 4) + " and");
  dq::expect_quotes(doc, "F = " + dq::vector(s4["F"], 3) + " mg");
  char k[32];
  std::snprintf(k, sizeof k, "%.2fe4 N/m", s4["K_min_identical"].get<double>() / 1e4);
  dq::expect_quotes(doc, "smallest identical stiffness at that point is " + std::string(k));
  std::snprintf(k, sizeof k, "%.2fe4 N/m", s4["K_min_half_knee_hip"].get<double>() / 1e4);
  dq::expect_quotes(doc, "The smallest K with K/2 on the knee–hip pair is " + std::string(k));
  dq::expect_quotes(doc, std::string(s4["half_knee_hip_stable_at_K60000"].get<bool>()
                                         ? "the Hessian is positive definite"
                                         : "the Hessian is not positive definite"));
  const auto& s3 = j()["sec3"];
  dq::expect_quotes(doc, s3["taut_dl_max_slack_cable"].get<std::string>() +
                             " ligament's force falls to zero at dl = +" +
                             dq::fixed(s3["taut_dl_max"], 6) + " m");
  dq::expect_quotes(doc, "Sinew scans " +
                             std::to_string(j()["sec5"]["plus"]["parameter_sets"].get<int>()) +
                             " parameter sets per route");
  for (const char* route : {"plus", "minus"}) {
    const auto& r5 = j()["sec5"][route];
    dq::expect_quotes(doc, "**" + std::to_string(r5["positive_definite"].get<int>()) + " of " +
                               std::to_string(r5["cases"].get<int>()) + "** (s_c = " +
                               (std::string(route) == "plus" ? "+1)" : "−1)"));
  }
}

TEST_F(BirdLeg, SingleBiarticularLigamentNeverStabilisesTheDoublePendulum) {
  for (const char* route : {"plus", "minus"}) {
    const auto& s = j()["sec5"][route];
    EXPECT_GE(s["cases"].get<int>(), 50) << route;
    EXPECT_EQ(s["positive_definite"].get<int>(), 0) << route;
  }
}

}  // namespace
}  // namespace sinew
