// The JSON shapes of the analysis results: keys, types and names.
#include <gtest/gtest.h>

#include "runtime/analysis/result_json.h"
#include "tests/support/toy_models.h"

namespace sinew {
namespace {

TEST(ResultJson, Equilibrium) {
  toy::Config c = toy::pendulum({toy::moment_arm("b", true, 0.3, {0.05}),
                                 toy::moment_arm("a", false, 0.3, {0.02}, 1000, 0.32)},
                                20.0);
  c.support_x = std::array<double, 2>{-0.5, 0.5};
  toy::Chain chain(c);
  StaticModel model(chain, chain.info());
  EquilibriumInput in{chain.defaults(), Eigen::VectorXd::Constant(1, 0.31),
                      Eigen::VectorXd::Zero(1), {}};
  const nlohmann::json j = to_json(solve_equilibrium(model, in));
  for (const char* key : {"q", "tensions", "com", "com_over_support", "residual", "iterations",
                          "converged", "valid", "message", "warnings", "slack_cables"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j.size(), 11u);
  EXPECT_TRUE(j["q"].is_array());
  EXPECT_NEAR(j["q"][0].get<double>(), 0.2, 1e-12);
  EXPECT_TRUE(j["tensions"]["b"].is_number());
  EXPECT_EQ(j["tensions"]["a"].get<double>(), 0.0);  // slack
  EXPECT_EQ(j["slack_cables"], nlohmann::json::array({"a"}));
  EXPECT_EQ(j["com"].size(), 2u);
  EXPECT_EQ(j["com_over_support"], true);
  EXPECT_EQ(j["converged"], true);

  toy::Chain bare{toy::pendulum({})};
  StaticModel m2(bare, bare.info());
  const nlohmann::json k = to_json(solve_critical_point(m2, bare.defaults(), Eigen::VectorXd::Zero(1)));
  EXPECT_TRUE(k["com_over_support"].is_null());  // unknown without a support interval
  EXPECT_TRUE(k["tensions"].is_object());
}

TEST(ResultJson, Stability) {
  const nlohmann::json j = to_json(analyse_stability(Eigen::Matrix2d::Identity()));
  EXPECT_EQ(j["minors"], nlohmann::json::array({1.0, 1.0}));
  EXPECT_EQ(j["order"], nlohmann::json::array({0, 1}));
  EXPECT_EQ(j["eigenvalues"].size(), 2u);
  EXPECT_EQ(j["stable"], true);
  EXPECT_EQ(j["symmetric"], true);
  EXPECT_TRUE(j["message"].is_string());
}

TEST(ResultJson, SweepWithStability) {
  toy::Chain chain{toy::pendulum({toy::moment_arm("b", true, 0.3, {0.05})})};
  StaticModel model(chain, chain.info());
  EquilibriumInput base{chain.defaults(), Eigen::VectorXd::Constant(1, 0.3), Eigen::VectorXd::Zero(1), {}};
  SweepOptions opt;
  opt.stability = true;
  const nlohmann::json j =
      to_json(sweep_equilibrium(model, base, SweepQuantity::cable_length(model, "b"), 0.3, 0.32, 2, opt));
  ASSERT_EQ(j["points"].size(), 3u);
  const auto& pt = j["points"][1];
  EXPECT_NEAR(pt["value"].get<double>(), 0.31, 1e-15);
  EXPECT_TRUE(pt["stable"].is_boolean());
  EXPECT_TRUE(pt["min_eigenvalue"].is_number());
  EXPECT_TRUE(pt["tensions"]["b"].is_number());
  EXPECT_TRUE(j["limit_points"].is_array());
  EXPECT_TRUE(j["branch_points"].is_array());
  EXPECT_EQ(j["quantity"], "length of cable 'b'");
  EXPECT_EQ(j["completed"], true);

  ContinuationEvent e{0.5, Eigen::Vector2d(1, 2), 3};
  EXPECT_EQ(to_json(e), nlohmann::json({{"value", 0.5}, {"x", {1.0, 2.0}}, {"after_point", 3}}));
}

TEST(ResultJson, NonFiniteBecomesNull) {
  StabilityResult s;
  s.minors = {NAN};
  EXPECT_TRUE(to_json(s)["minors"][0].is_null());
}

}  // namespace
}  // namespace sinew
