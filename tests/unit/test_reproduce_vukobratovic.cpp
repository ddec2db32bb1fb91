// `sinew reproduce vukobratovic` on a reduced grid (ReproduceOptions::quick, 4 x 4): the
// JSON carries the fields the reproduction promises, with values any correct run has
// (closed orbits, unstable monodromy, feasible flags consistent with the limits).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "examples/reproduce.h"

namespace sinew {
namespace {

TEST(ReproduceVukobratovic, JsonContractOnAReducedGrid) {
  const std::string path = std::string(SINEW_BINARY_DIR) + "/vukobratovic.json";
  ReproduceOptions opt;
  opt.json = path;
  opt.quick = true;
  ASSERT_EQ(reproduce_vukobratovic(opt), 0);
  nlohmann::json r;
  std::ifstream(path) >> r;
  ASSERT_TRUE(r.contains("periodic_orbits"));
  ASSERT_GE(r["periodic_orbits"].size(), 6u);
  for (const auto& o : r["periodic_orbits"]) {
    for (const char* k : {"T", "alpha_m", "initial_state", "residual", "iterations",
                          "monodromy_eigenvalues", "converged"})
      ASSERT_TRUE(o.contains(k)) << k;
    EXPECT_TRUE(o["converged"].get<bool>());
    EXPECT_LT(o["residual"].get<double>(), 1e-8);
    EXPECT_EQ(o["initial_state"].size(), 4u);
    ASSERT_EQ(o["monodromy_eigenvalues"].size(), 4u);
    const auto& ev = o["monodromy_eigenvalues"][0];
    EXPECT_GT(std::hypot(ev[0].get<double>(), ev[1].get<double>()), 1.0);
  }
  const auto& d = r["operating_diagram"];
  for (const char* k : {"T", "alpha_m", "converged", "friction", "psi_range", "theta_range",
                        "feasible", "speed", "max_yaw_torque", "yaw_torque_per_normal_force"})
    ASSERT_TRUE(d.contains(k)) << k;
  ASSERT_EQ(d["T"].size(), 4u);
  const double theta_max = r["limits"]["theta_max"], psi_max = r["limits"]["psi_max"],
               mu = r["limits"]["mu"];
  int converged = 0;
  for (size_t i = 0; i < 4; ++i)
    for (size_t j = 0; j < 4; ++j) {
      const bool c = d["converged"][i][j];
      converged += c;
      EXPECT_EQ(d["friction"][i][j].is_null(), !c);  // never filled in
      EXPECT_EQ(d["max_yaw_torque"][i][j].is_null(), !c);
      if (c) {
        EXPECT_GT(d["max_yaw_torque"][i][j].get<double>(), 0);
      }
      if (!c) {
        EXPECT_FALSE(d["feasible"][i][j].get<bool>());
        continue;
      }
      const bool inside = d["theta_range"][i][j].get<double>() <= theta_max &&
                          d["psi_range"][i][j].get<double>() <= psi_max &&
                          d["friction"][i][j].get<double>() <= mu;
      EXPECT_EQ(d["feasible"][i][j].get<bool>(), inside && d["min_normal_force"][i][j] > 0);
    }
  EXPECT_GE(converged, 12);
  ASSERT_TRUE(r.contains("disturbances"));
  EXPECT_FALSE(r["disturbances"]["simplified_model"]["recovers"].get<bool>());
  EXPECT_GT(r["disturbances"]["simplified_model"]["growth_per_half_step"].get<double>(), 1.0);
  // Appendix II: three disturbances of the walking 6-DOF body, each with its per-step gait
  // factors, steps to recover under the three notions and a capability by bisection
  const auto& six = r["disturbances"]["six_dof_body"];
  EXPECT_TRUE(six["undisturbed"]["completed"].get<bool>());
  EXPECT_GE(six["undisturbed"]["per_step"].size(), 20u);
  ASSERT_EQ(six["cases"].size(), 3u);
  for (const auto& c : six["cases"]) {
    for (const char* k : {"name", "magnitude", "per_step", "steps_to_recover", "capability"})
      ASSERT_TRUE(c.contains(k)) << k;
    EXPECT_TRUE(c["completed"].get<bool>()) << c["name"];
    EXPECT_GE(c["per_step"].size(), 20u);
    for (const char* k : {"step_time", "step_length", "mean_velocity", "duty_factor", "stride",
                          "cycle_time", "phasing", "max_abs_pitch", "max_abs_roll"})
      EXPECT_TRUE(c["per_step"][12].contains(k)) << k;
    for (const char* k : {"body", "path", "gait"}) {
      const int n = c["steps_to_recover"][k];
      EXPECT_GE(n, 1) << c["name"] << " " << k;  // recovers, after the disturbed step
      EXPECT_LE(n, 8) << c["name"] << " " << k;
    }
    const double cap = c["capability"]["value"];
    EXPECT_GE(cap, std::abs(c["magnitude"].get<double>()) /
                       (c["name"] == "impulse" ? six["v_d"].get<double>() : 1.0) - 1e-12);  // the case itself
    EXPECT_TRUE(c["capability"]["bounded"].get<bool>());
    EXPECT_FALSE(c["capability"]["limit"].get<std::string>().empty());
  }
  ASSERT_TRUE(r.contains("table"));
  // the one statement we measure to differ: the paper's constant foot placement (laws 5-6)
  // does not walk this body (docs/vukobratovic.md)
  int differs = 0;
  for (const auto& row : r["table"]) {
    const bool placement = row["paper"].get<std::string>().rfind("laws 5-6", 0) == 0;
    differs += placement;
    EXPECT_EQ(row["agrees"].get<bool>(), !placement) << row.dump();
  }
  EXPECT_EQ(differs, 1);
}

}  // namespace
}  // namespace sinew
