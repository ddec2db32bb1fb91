// `sinew reproduce four-bar-biped` on its quick path (2.2 km/h only, the stored steps of
// examples/four_bar_biped/stored_steps.cpp evaluated, not re-solved): the JSON contract of the
// issue (speeds; per knee C_W, foot_angle_end, phase_share, phase_durations, status;
// crossover_speed) and the CSV of the step; a solve from the stored step that converges to
// the stored criterion.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "examples/four_bar_biped/biped_kernels.h"
#include "examples/four_bar_biped/gait_problem.h"
#include "examples/four_bar_biped/ipopt_solve.h"
#include "examples/four_bar_biped/parametrisation.h"
#include "examples/four_bar_biped/stored_steps.h"
#include "examples/reproduce.h"

namespace sinew {
namespace {

TEST(BipedGaitReproduce, JsonContract) {
  const std::string dir = std::string(SINEW_BINARY_DIR) + "/biped_gait_quick";
  std::filesystem::create_directories(dir);
  ReproduceOptions opt;
  opt.quick = true;
  opt.plots = false;
  opt.json = dir + "/four-bar-biped.json";
  opt.out = dir;
  ASSERT_EQ(reproduce_four_bar_biped(opt), 0);
  nlohmann::json j;
  std::ifstream(opt.json) >> j;
  ASSERT_TRUE(j["speeds"].is_array());
  const size_t ns = j["speeds"].size();
  EXPECT_EQ(ns, 1u);
  EXPECT_DOUBLE_EQ(j["speeds"][0].get<double>(), 2.2);
  EXPECT_TRUE(j.contains("crossover_speed"));
  for (const char* knee : {"four_bar", "revolute"}) {
    const nlohmann::json& k = j[knee];
    for (const char* f : {"C_W", "foot_angle_end", "phase_share", "phase_durations", "status"}) {
      ASSERT_TRUE(k[f].is_array()) << knee << "." << f;
      EXPECT_EQ(k[f].size(), ns) << knee << "." << f;
    }
    EXPECT_GT(k["C_W"][0].get<double>(), 0) << knee;
    EXPECT_EQ(k["phase_share"][0].size(), 3u);
    double share = 0;
    for (const auto& v : k["phase_share"][0]) share += v.get<double>();
    EXPECT_NEAR(share, 1, 1e-12) << knee;
    // durations sum to the step time d / v
    const double T = k["step_length"][0].get<double>() / (2.2 / 3.6);
    EXPECT_NEAR(k["phase_durations"][0][0].get<double>() + k["phase_durations"][0][1].get<double>(),
                T, 1e-12);
    std::ifstream csv(dir + "/gait_" + std::string(knee) + "_2.2.csv");
    EXPECT_TRUE(csv.good()) << knee;
  }
}

// The stored steps are converged local optima: a short solve from the stored revolute step,
// warm-started (IpoptOptions::warm_start: 11 iterations, where the default start's push into
// the interior takes 70), reaches IPOPT's Solve_Succeeded at the stored 631.19 N^2 m s (within
// 2 %; IPOPT is deterministic, the tolerance allows other floating-point roundings), feasible
// to 1e-6 (rows and bounds, at the x returned).
TEST(BipedGaitReproduce, SolveFromStoredStepSucceeds) {
  const biped::BipedKernels b(std::string(SINEW_SOURCE_DIR) + "/specs/revolute_knee_biped.yaml");
  const biped::GaitProblem prob(b, biped::GaitConfig{});
  const Eigen::VectorXd P = biped::stored_step("revolute");
  ASSERT_EQ(P.size(), biped::Layout::size);
  EXPECT_NEAR(prob.evaluate(P, false).criterion, 631.19, 0.01);
  biped::IpoptOptions o;
  o.max_iterations = 30;
  o.warm_start = true;
  const biped::IpoptResult r = biped::solve_ipopt(prob.nlp(), P, o);
  EXPECT_TRUE(r.success) << r.status;
  EXPECT_NE(r.status.find("Solve_Succeeded"), std::string::npos) << r.status;
  EXPECT_LE(r.constraint_violation, 1e-6) << r.status;
  EXPECT_NEAR(prob.evaluate(r.x, false).criterion, 631.19, 0.02 * 631.19) << r.status;
}

}  // namespace
}  // namespace sinew
