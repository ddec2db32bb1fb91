// Section 2.4.1 of the bird-leg paper: the long ligament attached at S031 instead of S032
// (Figs 8-9). The paper gives no coordinates for S031, only that it is closer to the hip;
// specs/bird_leg/quail_leg_s031.yaml takes it halfway between the hip and S032 (its header
// says why). The spec is JIT-compiled, not one of the linked models of specs/*.yaml: the compiler's output for it depends
// on GiNaC's address-seeded hash ordering (two byte-different, equal-valued kernel sources
// across runs), so it cannot be a committed generated model until that is fixed.
// This is a qualitative reproduction: it checks the paper's statements, not its numbers.
//  - Fig. 8: the equilibrium for the cable length at the measured configuration
//  - Fig. 9: equilibria as the cable length changes, against S032's: the paper says S031
//    gives "greater angular and force variations" for the same change of length
#include <cmath>
#include <limits>

#include "compiler/program_files.h"
#include "examples/bird_leg/bird_leg.h"
#include "runtime/analysis/equilibrium.h"

namespace sinew::bird_leg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Leg {
  LoadedModel m;
  Eigen::VectorXd p;
  double L_meas = 0;  // cable length at the measured q, m
};

EquilibriumResult solve_at(const Leg& leg, double length, const Eigen::VectorXd& q0, double F0) {
  EquilibriumInput in;
  in.p = leg.p;
  in.target_lengths = Eigen::VectorXd::Constant(1, length);
  in.q0 = q0;
  in.F0 = Eigen::VectorXd::Constant(1, F0);
  return solve_equilibrium(*leg.m.statics, in);
}

nlohmann::json series(const std::string& label, const std::vector<double>& x,
                      const std::vector<double>& y, const std::string& style, int colour) {
  nlohmann::json ys = nlohmann::json::array();
  for (double v : y) ys.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
  return {{"label", label}, {"x", x}, {"y", ys}, {"style", style},
          {"color", "C" + std::to_string(colour)}};
}

}  // namespace

void section2_s031(Report& r) {
  Leg legs[2] = {{load_model(data_file("specs/bird_leg/quail_leg_s031.yaml")), {}, 0},
                 {load_model(spec_path("quail_leg")), {}, 0}};
  const std::string names[2] = {"S031", "S032"};
  EquilibriumResult eq[2];
  for (int k = 0; k < 2; ++k) {
    legs[k].p = legs[k].m.defaults();
    legs[k].L_meas = legs[k].m.statics->cable_lengths(kMeasuredQ, legs[k].p)[0];
    eq[k] = solve_at(legs[k], legs[k].L_meas, kMeasuredQ, 0.5);
    if (!eq[k].valid)
      r.failures.push_back("sec 2.4.1 " + names[k] + " equilibrium: " + eq[k].message);
  }
  const EquilibriumResult& e = eq[0];
  for (int i = 0; i < 4; ++i)
    r.row("sec 2.4.1 S031 qe[" + std::to_string(i + 1) + "] (rad)", kNaN, e.q[i],
          "no coordinates printed: S031 chosen (qualitative)");
  r.row("sec 2.4.1 S031 Fe / mg", kNaN, e.tensions[0].tension, "");

  // the paper's remark: in both cases the CoM is a bit lower than the knee, and behind it
  const auto knee_and_com = [](const LoadedModel& m, const EquilibriumResult& s) {
    const KernelModel& k = *m.kernels;
    const int id = k.require("joint_positions");
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(
        k.shape(id).rows, k.shape(id).cols);
    k.eval(id, s.q.data(), nullptr, s.p.data(), out.data());
    // joint_positions rows: finger, ankle, knee, hip
    return Eigen::Vector4d(out(2, 0), out(2, 1), s.com.x(), s.com.y());
  };
  nlohmann::json cmp = nlohmann::json::object();
  for (int k = 0; k < 2; ++k) {
    const Eigen::Vector4d kc = knee_and_com(legs[k].m, eq[k]);
    r.row(std::string("sec 2.4.1 ") + names[k] + ": CoM below the knee (m)", kNaN, kc[1] - kc[3],
          "paper: a bit lower than the knee");
    r.row(std::string("sec 2.4.1 ") + names[k] + ": CoM behind the knee (m)", kNaN, kc[0] - kc[2],
          "paper: at the back");
    cmp[names[k]] = {{"qe", to_std(eq[k].q)},
                     {"Fe", eq[k].tensions[0].tension},
                     {"com_below_knee", kc[1] - kc[3]},
                     {"com_behind_knee", kc[0] - kc[2]}};
  }

  // Fig. 9: the same changes of length as Fig. 7, from each leg's own measured length
  std::vector<double> x, q[2][4], F[2], xcom[2];
  std::vector<std::vector<double>> csv;
  const int steps = 40;
  for (int k = 0; k < 2; ++k) {
    Eigen::VectorXd guess = eq[k].q;
    double guess_F = eq[k].tensions[0].tension;
    // from the measured length outwards both ways, so warm starts stay close
    std::vector<double> dl(steps + 1);
    for (int i = 0; i <= steps; ++i) dl[i] = -0.008 + 0.02 * i / steps;
    const int zero = 16;  // dl = 0
    for (int j = 0; j < 4; ++j) q[k][j].assign(steps + 1, kNaN);
    F[k].assign(steps + 1, kNaN);
    xcom[k].assign(steps + 1, kNaN);
    for (int dir : {-1, 1}) {
      guess = eq[k].q;
      guess_F = eq[k].tensions[0].tension;
      for (int i = zero; i >= 0 && i <= steps; i += dir) {
        const EquilibriumResult s = solve_at(legs[k], legs[k].L_meas + dl[i], guess, guess_F);
        if (!s.valid || s.tensions[0].tension < 0) break;  // beyond: no taut equilibrium
        for (int j = 0; j < 4; ++j) q[k][j][i] = s.q[j];
        F[k][i] = s.tensions[0].tension;
        xcom[k][i] = s.com.x();
        guess = s.q;
        guess_F = F[k][i];
      }
    }
    if (k == 0) x = std::vector<double>(dl.begin(), dl.end());
  }
  for (double& v : x) v *= 1000;  // mm
  for (int i = 0; i <= steps; ++i)
    csv.push_back({x[i] / 1000, q[0][0][i], q[0][1][i], q[0][2][i], q[0][3][i], xcom[0][i],
                   F[0][i], q[1][0][i], q[1][1][i], q[1][2][i], q[1][3][i], xcom[1][i], F[1][i]});
  r.table("fig09_s031_vs_cable_length",
          {"l_minus_l_meas", "S031_q1", "S031_q2", "S031_q3", "S031_q4", "S031_x_com",
           "S031_F_over_mg", "S032_q1", "S032_q2", "S032_q3", "S032_q4", "S032_x_com",
           "S032_F_over_mg"},
          csv);
  // sensitivity at the measured length: central differences over the neighbours of dl = 0
  const double h = (x[17] - x[15]) / 1000;  // m
  double slope[2][5];
  for (int k = 0; k < 2; ++k) {
    for (int j = 0; j < 4; ++j) slope[k][j] = (q[k][j][17] - q[k][j][15]) / h;
    slope[k][4] = (F[k][17] - F[k][15]) / h;
  }
  for (int k = 0; k < 2; ++k) {
    r.row(std::string("sec 2.4.1 ") + names[k] + ": dF/dl at l_meas (1/m, F/mg)", kNaN,
          slope[k][4], k == 0 ? "paper: greater force variations with S031" : "");
    cmp[names[k]]["dF_dl"] = slope[k][4];
    cmp[names[k]]["dq_dl"] = {slope[k][0], slope[k][1], slope[k][2], slope[k][3]};
  }
  // distance of each attachment from the hip, from the specs' points (trunk frame, hip origin)
  for (int k = 0; k < 2; ++k) {
    const Mechanism& mech = *legs[k].m.mech;
    for (const auto& pt : mech.points)
      if (pt.name == std::string("attach_") + names[k].substr(0, 1) + names[k].substr(2))
        cmp[names[k]]["attachment_from_hip_m"] =
            std::hypot(mech.value_of(pt.at[0]), mech.value_of(pt.at[1]));
  }
  r.json["sec2_4_1"] = cmp;

  nlohmann::json fig8 = {{"id", "fig08_s031_equilibrium"}, {"kind", "poses"}, {"layout", "overlay"},
                         {"title", "S031 attachment (a chosen point), measured length (Fig. 8)"}};
  fig8["poses"] = {pose_json(legs[0].m, kMeasuredQ, legs[0].p, "measured q", "reference"),
                   pose_json(legs[0].m, e.q, e.p,
                             "equilibrium, F/mg = " + std::to_string(e.tensions[0].tension).substr(0, 5))};
  r.figures.push_back(fig8);
  nlohmann::json angles = {{"ylabel", "joint angle (rad)"}, {"series", nlohmann::json::array()}};
  for (int j = 0; j < 4; ++j) {
    angles["series"].push_back(series("q" + std::to_string(j + 1) + " S031", x, q[0][j], "line", j));
    angles["series"].push_back(series("q" + std::to_string(j + 1) + " S032", x, q[1][j], "dashed", j));
  }
  r.figures.push_back(
      {{"id", "fig09_s031_vs_cable_length"}, {"kind", "curves"},
       {"title", "S031 (solid) against S032 (dashed) vs cable length (Fig. 9, qualitative)"},
       {"xlabel", "l - l_meas (mm), l_meas: the length at the measured q"},
       {"panels",
        {angles,
         {{"ylabel", "x_CoM (m)"},
          {"series", {series("S031", x, xcom[0], "line", 0), series("S032", x, xcom[1], "dashed", 0)}},
          {"hlines", {0.0}}},
         {{"ylabel", "F / mg"},
          {"series", {series("S031", x, F[0], "line", 0), series("S032", x, F[1], "dashed", 0)}}}}}});
}

}  // namespace sinew::bird_leg
