// The closed-loop check of the optimised step (examples/four_bar_biped/closed_loop.h): one
// simulated step from an optimised step's start ends with the planned impacts where the plan
// put them; the JSON fields say what they hold; the step-to-step map's linearisation on a
// reduced case (two of its ten coordinates) is a converged derivative.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "examples/four_bar_biped/closed_loop.h"
#include "examples/four_bar_biped/stored_steps.h"
#include "runtime/gait/walking.h"

namespace sinew::biped {
namespace {

const BipedKernels& four_bar() {
  static const BipedKernels b(std::string(SINEW_SOURCE_DIR) + "/specs/four_bar_biped.yaml");
  return b;
}

// A four-bar step at 2.2 km/h that walks in closed loop with the touchdown imposed: the stored
// step of examples/four_bar_biped/stored_steps.cpp when these tests were written (IPOPT at its
// iteration limit, C_W 1041.9 N^2 m s), kept here so that the tests exercise the machinery
// whatever step is stored later (a stored step whose swing heel goes through the ground
// between the optimiser's nodes does not walk: `sinew reproduce four-bar-biped` reports it).
Eigen::VectorXd walking_step() {
  return (Eigen::VectorXd(24) << 0.41861153079156727, 0.16876908639663013, 0.35483725546339651,
          -0.081220379827450562, -0.13231774999799426, 0.20943309613313932, -0.42064763634659724,
          -3.15270159763076, 1.9197678545357619, -3.7900896737414072, 1.8367464499602844,
          -2.2486803250667227, 0.0016353010686217602, -0.10002095773948665, 0.25729682304451229,
          0.55916434699022233, -0.19716723501059127, 0.42404764278116391, 0.18141848179157491,
          -0.34893414195694838, 1.1048026151231034, 1.0839398182128894, -0.70912047329833272,
          -3.6430287506011902).finished();
}

// this step lands its swing heel tangentially: the touchdown is imposed at the
// planned end when the heel is within 1 mm (ClosedLoopOptions::touchdown_gap)
ClosedLoopOptions options() {
  ClosedLoopOptions o;
  o.touchdown_gap = 1e-3;
  return o;
}

GaitConfig config() {
  GaitConfig c;
  c.speed = 2.2 / 3.6;
  return c;
}

const ClosedLoopResult& one_step() {
  static const ClosedLoopResult r = [] {
    ClosedLoopOptions o = options();
    o.steps = 1;
    o.poincare = false;
    const GaitProblem prob(four_bar(), config());
    return simulate_closed_loop(four_bar(), prob, walking_step(), o, "four_bar");
  }();
  return r;
}

TEST(BipedClosedLoop, OneStepEndsWithThePlannedImpacts) {
  const ClosedLoopResult& r = one_step();
  ASSERT_EQ(r.steps.size(), 1u) << r.message;
  const ClosedLoopStep& s = r.steps[0];
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(r.steps_completed, 1);
  // the first step starts on the plan
  EXPECT_EQ(s.start_error_q, 0.0);
  EXPECT_EQ(s.start_error_qd, 0.0);
  // the interpolated reference reproduces the plan's torques at its samples
  EXPECT_LT(r.reference_check, 1e-6);
  // the impacts where and when the optimisation put them (the plan holds its equalities to
  // ~1e-5 m; the tolerances leave room for a less converged stored step)
  EXPECT_LT(std::abs(s.toe_impact_time_error), 2e-3);
  EXPECT_LT(std::abs(s.heel_impact_time_error), 2e-3);
  EXPECT_LT(std::abs(s.toe_position_error), 1e-3);
  EXPECT_LT(std::abs(s.step_length_error), 1e-3);
  EXPECT_TRUE(s.toe_outcome_planned) << s.toe_outcome;
  // the plan's heel strike is impulse-free to 1e-6 N s: its signs are noise, and the
  // planned outcome is taken within the stated impact tolerances
  EXPECT_TRUE(s.heel_outcome_planned || s.heel_outcome_marginal) << s.heel_outcome;
  EXPECT_LT(s.heel_touchdown_gap, 1e-4);
  EXPECT_EQ(s.unplanned_events, 0) << s.message;
  // on the plan the feedback does almost nothing (the optimised torques reach 150 N m)
  EXPECT_LT(s.max_feedback_torque, 2.0);
}

// The stored revolute step (examples/four_bar_biped/stored_steps.cpp), whose swing heel clears
// the ground between the optimiser's nodes and comes down at 5 mm/s: one closed-loop step with
// the physical touchdown (none imposed) strikes where and when the plan does.
TEST(BipedClosedLoop, StoredStepTouchesDownWherePlanned) {
  const BipedKernels b(std::string(SINEW_SOURCE_DIR) + "/specs/revolute_knee_biped.yaml");
  const GaitProblem prob(b, config());
  ClosedLoopOptions o;
  o.steps = 1;
  o.poincare = false;
  o.trajectories = false;
  const ClosedLoopResult r = simulate_closed_loop(b, prob, stored_step("revolute"), o, "revolute");
  ASSERT_EQ(r.steps.size(), 1u) << r.message;
  const ClosedLoopStep& s = r.steps[0];
  ASSERT_TRUE(s.ok) << s.message;
  EXPECT_EQ(s.unplanned_events, 0) << s.message;
  EXPECT_LT(std::abs(s.toe_impact_time_error), 1e-5);
  EXPECT_LT(std::abs(s.heel_impact_time_error), 1e-5);
  EXPECT_LT(std::abs(s.toe_position_error), 1e-6);
  EXPECT_LT(std::abs(s.step_length_error), 1e-6);
  EXPECT_TRUE(s.toe_outcome_planned) << s.toe_outcome;
  // the stance toe's impulse at the heel impact sits at 0 (docs/four_bar_biped.md): the
  // planned outcome within the impact tolerances
  EXPECT_TRUE(s.heel_outcome_planned || s.heel_outcome_marginal) << s.heel_outcome;
  EXPECT_EQ(s.zmp_violation, 0.0);
  EXPECT_LT(s.friction_violation, 1e-4);
  EXPECT_EQ(s.normal_violation, 0.0);
  // the plan's free foot points between the nodes, sampled finely: above the ground
  for (const ClosedLoopResult::Clearance& c : r.plan_clearance)
    EXPECT_GT(c.height, 0.0) << c.point << " in the " << c.phase;
}

// a result written by hand: every field of the JSON must carry its own number
TEST(BipedClosedLoop, JsonFieldsSayWhatTheyHold) {
  ClosedLoopResult r;
  r.options.steps = 2;
  r.options.kp_stance = 1234;
  r.options.kd_stance = 56;
  r.options.kp_swing = 78;
  r.options.kd_swing = 9;
  r.steps_completed = 1;
  ClosedLoopStep a;
  a.ok = true;
  a.start_error_q = 1e-3;
  a.start_error_qd = 2e-3;
  a.toe_impact_time_error = -3e-4;
  a.heel_impact_time_error = 4e-4;
  a.step_length_error = 5e-5;
  a.zmp_violation = 0.01;
  a.friction_violation = 0.02;
  a.normal_violation = 0.03;
  a.toe_outcome_planned = true;
  r.steps.push_back(a);
  r.steps.push_back(ClosedLoopStep{});  // failed before its impacts
  r.reduced_coordinates = {"hip_1", "hip_1_dot"};
  const nlohmann::json j = closed_loop_json(r);
  for (const char* key :
       {"steps", "steps_completed", "cyclic", "gains", "tolerance", "impact_tolerance",
        "start_error_q", "start_error_qd", "toe_impact_time_error", "heel_impact_time_error",
        "toe_position_error", "step_length_error", "zmp_violation", "friction_violation",
        "normal_force_violation", "toe_outcome_planned", "heel_outcome_planned",
        "heel_touchdown_gap", "plan_clearance", "poincare_eigenvalues", "spectral_radius",
        "poincare"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["steps"], 2);
  EXPECT_EQ(j["steps_completed"], 1);
  EXPECT_EQ(j["gains"]["stance"]["kp"].get<double>(), 1234);
  EXPECT_EQ(j["gains"]["stance"]["kd"].get<double>(), 56);
  EXPECT_EQ(j["gains"]["swing"]["kp"].get<double>(), 78);
  EXPECT_EQ(j["gains"]["swing"]["kd"].get<double>(), 9);
  EXPECT_EQ(j["start_error_q"][0].get<double>(), 1e-3);
  EXPECT_EQ(j["start_error_qd"][0].get<double>(), 2e-3);
  EXPECT_EQ(j["toe_impact_time_error"][0].get<double>(), -3e-4);
  EXPECT_EQ(j["heel_impact_time_error"][0].get<double>(), 4e-4);
  EXPECT_EQ(j["step_length_error"][0].get<double>(), 5e-5);
  EXPECT_EQ(j["zmp_violation"][0].get<double>(), 0.01);
  EXPECT_EQ(j["friction_violation"][0].get<double>(), 0.02);
  EXPECT_EQ(j["normal_force_violation"][0].get<double>(), 0.03);
  EXPECT_TRUE(j["toe_outcome_planned"][0].get<bool>());
  EXPECT_FALSE(j["heel_outcome_planned"][0].get<bool>());
  // what the failed step did not reach is null, not 0
  EXPECT_TRUE(j["heel_impact_time_error"][1].is_null());
  EXPECT_TRUE(j["step_length_error"][1].is_null());
  EXPECT_TRUE(j["heel_touchdown_gap"][0].is_null());
  // no Poincare map: no eigenvalues, spectral radius null
  EXPECT_TRUE(j["spectral_radius"].is_null());
  EXPECT_EQ(j["poincare_eigenvalues"]["real"].size(), 0u);
  EXPECT_EQ(j["poincare"]["coordinates"].size(), 2u);
  // eigenvalues as given, largest modulus first, the radius that modulus
  r.poincare_ok = true;
  r.eigenvalues = Eigen::VectorXcd(2);
  r.eigenvalues << std::complex<double>(0.3, 0.4), std::complex<double>(-0.1, 0);
  r.spectral_radius = 0.5;
  const nlohmann::json g = closed_loop_json(r);
  EXPECT_EQ(g["poincare_eigenvalues"]["real"][0].get<double>(), 0.3);
  EXPECT_EQ(g["poincare_eigenvalues"]["imag"][0].get<double>(), 0.4);
  EXPECT_EQ(g["poincare_eigenvalues"]["real"][1].get<double>(), -0.1);
  EXPECT_EQ(g["spectral_radius"].get<double>(), 0.5);
  // the figures: the eigenvalue plot with the unit circle and one series per knee
  r.knee = "four_bar";
  const nlohmann::json f = closed_loop_figures({r});
  ASSERT_EQ(f.size(), 1u);  // no trajectory kept: only the eigenvalue plot
  EXPECT_EQ(f[0]["id"], "closed_loop_poincare");
  EXPECT_EQ(f[0]["panels"][0]["series"].size(), 2u);
}

// The stored steps' closed-loop orbits are stable under the default gains: a start 10^-5 rad
// off in hip_1 comes back within three steps. The first step amplifies it (the map is about
// rank one, w g^T with |w| |g| ~ 6 and g.w small), the next two shrink it below its start.
// With the stance leg at the swing leg's gains (kp 6400, kd 640) the four-bar errors grow
// 2.6 times per step (ratios 91, 242, 593 here: the test fails).
TEST(BipedClosedLoop, StoredStepsOrbitsAreStable) {
  const BipedKernels rev(std::string(SINEW_SOURCE_DIR) + "/specs/revolute_knee_biped.yaml");
  for (const char* knee : {"four_bar", "revolute"}) {
    const BipedKernels& b = std::string(knee) == "four_bar" ? four_bar() : rev;
    const GaitProblem prob(b, config());
    const StepToStepMap m = step_to_step_map(b, prob, stored_step(knee), ClosedLoopOptions{});
    const double d = 1e-5;
    Eigen::VectorXd x = m.x_ref, next;
    x[0] += d;
    std::vector<double> err;
    for (int k = 0; k < 3; ++k) {
      ASSERT_TRUE(m.map(x, next)) << knee << ": step " << k + 1 << " fails";
      err.push_back((next - m.x_ref).lpNorm<Eigen::Infinity>());
      x = next;
    }
    // measured: four-bar 6.1, 0.68, 0.065 d; revolute 2.0, 0.11, 0.028 d (near the
    // simulation's floor, 10^-7-10^-6)
    EXPECT_LT(err[1], err[0]) << knee;
    EXPECT_LT(err[2], 0.3 * d) << knee;
  }
}

TEST(BipedClosedLoop, StepMapLinearisationOnAReducedCase) {
  const ClosedLoopOptions o = options();
  const GaitProblem prob(four_bar(), config());
  const StepToStepMap m = step_to_step_map(four_bar(), prob, walking_step(), o);
  ASSERT_EQ(m.x_ref.size(), 10);
  ASSERT_EQ(m.coordinates[0], "hip_1");
  Eigen::VectorXd next;
  ASSERT_TRUE(m.map(m.x_ref, next));
  // the optimised step is cyclic in closed loop to the stated tolerances
  EXPECT_LT((next - m.x_ref).head(5).lpNorm<Eigen::Infinity>(), o.tolerance_q);
  EXPECT_LT((next - m.x_ref).tail(5).lpNorm<Eigen::Infinity>(), o.tolerance_qd);
  // reduced case: the map restricted to hip_1 and its rate, the other eight held
  const int a = 0, c = 5;
  const StepMap sub = [&](const Eigen::VectorXd& y, Eigen::VectorXd& out) {
    Eigen::VectorXd x = m.x_ref, full;
    x[a] = y[0];
    x[c] = y[1];
    if (!m.map(x, full)) return false;
    out = Eigen::Vector2d(full[a], full[c]);
    return true;
  };
  const Eigen::Vector2d y0(m.x_ref[a], m.x_ref[c]);
  // small steps: the heel passes within microns of the ground, and a larger perturbation
  // can make it touch down before the planned end (another branch of the map)
  const MapLinearisation L = linearise_map(sub, y0, 1e-6);
  ASSERT_TRUE(L.ok) << L.message;
  // against one-sided differences with a step 10 times larger: a converged derivative
  for (int j = 0; j < 2; ++j) {
    Eigen::Vector2d yp = y0, fp;
    const double h = 1e-5 * std::max(1.0, std::abs(y0[j]));
    yp[j] += h;
    Eigen::VectorXd f;
    ASSERT_TRUE(sub(yp, f));
    fp = (f - L.image) / h;
    for (int i = 0; i < 2; ++i)
      EXPECT_NEAR(L.jacobian(i, j), fp[i], 2e-2 * (1 + std::abs(fp[i]))) << i << "," << j;
  }
  // the 2 x 2 block's eigenvalues are those of linearise_map's report
  const double tr = L.jacobian.trace(), det = L.jacobian.determinant();
  const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr / 4 - det));
  const double rho = std::max(std::abs(tr / 2 + disc), std::abs(tr / 2 - disc));
  EXPECT_NEAR(L.spectral_radius, rho, 1e-9);
}

}  // namespace
}  // namespace sinew::biped
