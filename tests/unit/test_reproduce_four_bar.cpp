// `sinew reproduce four-bar-kinematics` end to end: the crossed four-bar knee of
// specs/four_bar_biped.yaml swept over its flexion range, JSON checked for the properties a
// crossed knee must have and for the agreement of its two independent ICR computations.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>

#include "examples/reproduce.h"
#include "tests/unit/doc_quotes.h"

namespace sinew {
namespace {

// Table 1's bars and the spec's derived geometry (specs/four_bar_biped.yaml), typed in
// here for closed forms independent of the reproduction's Newton sweep
constexpr double kLa = 0.029, kLb = 0.035, kLc = 0.015, kLd = 0.025;
constexpr double kDeg = 180.0 / M_PI;

TEST(ReproduceFourBar, KneeRangeIcrAndTransmission) {
  const std::string json = std::string(SINEW_BINARY_DIR) + "/four_bar_kinematics.json";
  ReproduceOptions opt;
  opt.json = json;
  ASSERT_EQ(reproduce_four_bar_kinematics(opt), 0);
  nlohmann::json r;
  std::ifstream(json) >> r;
  // s + l = 0.050 < p + q = 0.054 with the femur's bar CD the shortest: a drag-link, which
  // closes at every alpha_1 with a regular loop Jacobian (no dead point over a full turn)
  EXPECT_NE(r["grashof"]["class"].get<std::string>().find("drag-link"), std::string::npos);
  EXPECT_NEAR(r["grashof"]["s_plus_l_m"].get<double>(), kLc + kLb, 1e-15);
  EXPECT_NEAR(r["grashof"]["p_plus_q_m"].get<double>(), kLa + kLd, 1e-15);
  EXPECT_EQ(r["full_turn"]["assembled"], r["full_turn"]["tried"]);
  EXPECT_GT(r["full_turn"]["min_loop_jacobian_singular_value_m"].get<double>(), 1e-3);

  // The crossed configuration ends where the bars' crossing point reaches a femur pivot.
  // Flexion: C on line AD, i.e. bar AD lies along the femur's bar CD (pointing from D past
  // C): alpha_1 = -(180 deg + angle of A - D at extension). At extension A - D =
  // (-l_a/2 - x_C - l_c, -h_k).
  const double xC = ((kLd * kLd - kLb * kLb) / (kLa + kLc) - kLc) / 2;
  const double hk = std::sqrt(kLb * kLb - (kLa / 2 - xC) * (kLa / 2 - xC));
  const double ad0 = std::atan2(-hk, -kLa / 2 - xC - kLc);
  EXPECT_NEAR(r["alpha_range_deg"][0].get<double>(), (-M_PI - ad0) * kDeg, 1e-6);
  {
    // there A = D - (l_d, 0); B is where |B - A| = l_a and |B - C| = l_b meet below CD
    const double Ax = xC + kLc - kLd, d = xC - Ax;
    const double bx = (kLa * kLa - kLb * kLb + d * d) / (2 * d);
    const double knee = std::atan2(-std::sqrt(kLa * kLa - bx * bx), bx);
    EXPECT_NEAR(r["knee_range_deg"][0].get<double>(), knee * kDeg, 1e-6);
  }
  // Extension: D on line BC, i.e. B on the femur's line CD at B = C + (l_b, 0) (femur frame
  // with CD on y = 0); A is then where the circles |A - B| = l_a and |A - D| = l_d meet
  // below CD, and alpha_1 is the turn of A - D from extension.
  {
    const double Bx = xC + kLb, Dx = xC + kLc;
    const double d = Bx - Dx;  // B and D on the same horizontal line
    const double ax = (kLd * kLd - kLa * kLa + d * d) / (2 * d);
    const double Ax = Dx + ax, Ay = -std::sqrt(kLd * kLd - ax * ax);
    const double alpha = std::atan2(Ay, Ax - Dx) - ad0;
    EXPECT_NEAR(r["alpha_range_deg"][1].get<double>(), alpha * kDeg, 1e-6);
    // knee: the angle of B - A
    EXPECT_NEAR(r["knee_range_deg"][1].get<double>(), std::atan2(-Ay, Bx - Ax) * kDeg, 1e-6);
  }
  // the flexion end is past 100 degrees of flexion; the old stopping rule (ICR leaving bar
  // AD, D on line BC) lies further out
  EXPECT_LT(r["knee_range_deg"][0].get<double>(), -100);
  EXPECT_LT(r["icr_on_ad_alpha_deg"][0].get<double>(), r["alpha_range_deg"][0].get<double>());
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

  // the numbers docs/paper-errata.md quotes from this reproduction
  namespace dq = doc_quotes;
  const std::string doc = dq::read_doc("docs/paper-errata.md");
  auto deg = [](const nlohmann::json& v) {  // "+48.00°" / "−52.61°"
    return (v.get<double>() > 0 ? "+" : "") + dq::fixed(v, 2) + "\u00b0";
  };
  dq::expect_quotes(doc, "s + l = " + dq::fixed(1000 * r["grashof"]["s_plus_l_m"].get<double>(), 2) +
                             " mm < p + q = " +
                             dq::fixed(1000 * r["grashof"]["p_plus_q_m"].get<double>(), 2) + " mm");
  dq::expect_quotes(doc, "at all " + std::to_string(r["full_turn"]["assembled"].get<int>()) +
                             " values of");
  dq::expect_quotes(
      doc, "smallest singular value is " +
               dq::fixed(1000 * r["full_turn"]["min_loop_jacobian_singular_value_m"].get<double>(), 2) +
               " mm");
  dq::expect_quotes(doc, "for α₁ from " + deg(r["alpha_range_deg"][0]) + " to " +
                             deg(r["alpha_range_deg"][1]));
  dq::expect_quotes(doc, "knee angle from **" + deg(r["knee_range_deg"][0]) + " (flexion) to " +
                             deg(r["knee_range_deg"][1]) + " (hyperextension)**");
  dq::expect_quotes(doc, "knee within [" + deg(r["knee_range_deg"][0]) + ", " +
                             deg(r["knee_range_deg"][1]) + "]");
  for (const auto& e : r["events"])
    if (std::fabs(e["alpha_deg"].get<double>() - r["icr_on_ad_alpha_deg"][0].get<double>()) < 1e-9)
      dq::expect_quotes(doc, "down to α₁ = " + deg(e["alpha_deg"]) + ", knee " + deg(e["knee_deg"]));
  dq::expect_quotes(doc, "knee −180°, at α₁ = " + deg(r["knee_folded_alpha_deg"]));
}

// the README's main job: every paper, each to OUT/<paper>.json and OUT/<paper>/
TEST(ReproduceAll, WritesEveryPaper) {
  const std::string out = std::string(SINEW_BINARY_DIR) + "/reproduce_all";
  // --quick: the papers' reduced runs (the four-bar biped's gait at 2.2 km/h from the stored
  // steps, the full sweep takes minutes); every JSON and figure description is still written
  const std::string cmd = std::string(SINEW_SINEW_EXE) +
                          " reproduce all --quick --no-plots --out '" + out +
                          "' > '" + out + ".log' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (const char* paper : {"bird-leg", "four-bar-kinematics", "linear-motor", "four-bar-biped"}) {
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
