// Section 2 of the bird-leg paper: the quail leg held by one long ligament.
//  2.4  equilibrium with an inextensible cable for the measured cable length, and for four
//       other lengths (Fig. 5-7)
//  2.5  finger-pulley radius and winding side (Fig. 10-11, three special cases)
//  2.6  the same equilibrium with an elastic cable (l_v = l - F/K)
//  2.7  stability from the Hessian: minimum stiffness (eq 29-30), leading minors
#include <cmath>
#include <limits>

#include "examples/bird_leg/bird_leg.h"
#include "examples/bird_leg/paper_equations.h"
#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"

namespace sinew::bird_leg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPaperLmeas = 0.0523;  // l(q) - l0 at the measured q, sec 2.4
const Eigen::Vector4d kPaperQe(0.1288, -0.2779, 0.5749, -1.6494);
constexpr double kPaperFe = 0.6268;
// Fig. 6 (a)-(d): l - l0 and F/mg
constexpr double kFig6Length[4] = {0.0443, 0.0503, 0.0563, 0.0623};
constexpr double kFig6F[4] = {0.0852, 0.4933, 0.8854, 1.2474};
constexpr double kPaperKmin = 1.8262e4;

struct Solved {
  EquilibriumResult eq;
  double F = kNaN;  // tension of the long cable, N (= F/mg: m g = 1 N in the spec)
};

Solved solve(const LoadedModel& leg, const Eigen::VectorXd& p, double target,
             const Eigen::VectorXd& q0, double F0) {
  EquilibriumInput in;
  in.p = p;
  in.target_lengths = Eigen::VectorXd::Constant(1, target);
  in.q0 = q0;
  in.F0 = Eigen::VectorXd::Constant(1, F0);
  Solved s{solve_equilibrium(*leg.statics, in), kNaN};
  if (s.eq.converged) s.F = s.eq.tensions[0].tension;
  return s;
}

// Hessian of the elastic potential at an equilibrium of the inextensible model, for a cable
// of stiffness K whose rest length makes that configuration an equilibrium:
// d2U_e = d2U_g + F d2l + K dl dl^T (eq 27-28)
Eigen::MatrixXd elastic_hessian(const LoadedModel& leg, const EquilibriumResult& eq, double K) {
  const Eigen::MatrixXd A = equilibrium_stiffness(*leg.statics, eq.q, eq.p);
  const Eigen::MatrixXd J = leg.statics->cable_length_jacobian(eq.q, eq.p);
  return A + K * J.transpose() * J;
}

nlohmann::json series(const std::string& label, const std::vector<double>& x,
                      const std::vector<double>& y, const std::string& style = "line") {
  nlohmann::json ys = nlohmann::json::array();
  for (double v : y) ys.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
  return {{"label", label}, {"x", x}, {"y", ys}, {"style", style}};
}

}  // namespace

void section2(Report& r) {
  const LoadedModel leg = load_model(spec_path("quail_leg"));
  const StaticModel& sm = *leg.statics;
  const Eigen::VectorXd p = leg.defaults();
  const Eigen::VectorXd qm = kMeasuredQ;

  // ---- 2.4: cable length at the measured configuration ---------------------------------
  // l0 is the paper's eq 8 constant: Sinew's l(q) minus the paper's variable part (eq 7, 9
  // with the corrected eq 6), which tests/unit/test_model_quail.cpp checks is constant.
  const double L_meas = sm.cable_lengths(qm, p)[0];
  const double l0 = L_meas - paper::variable_length(kMeasuredQ, false);
  const double l_meas = L_meas - l0;
  r.json["l_meas"] = l_meas;
  r.row("l(q_meas) - l0 (m)", kPaperLmeas, l_meas, "eq 6 erratum: printed eq gives 0.05227");

  const Solved e = solve(leg, p, L_meas, qm, 0.5);
  if (!e.eq.valid) r.failures.push_back("sec 2.4 equilibrium: " + e.eq.message);
  const paper::Equilibrium pe = paper::solve_eq18(kPaperLmeas, kMeasuredQ);
  for (int i = 0; i < 4; ++i)
    r.row("qe[" + std::to_string(i + 1) + "] (rad)", kPaperQe[i], e.eq.q[i],
          "printed eqs re-solved: " + std::to_string(pe.q[i]));
  r.row("Fe / mg", kPaperFe, e.F, "printed eqs re-solved: " + std::to_string(pe.F));
  // eq 17 as printed is the derivative of the corrected a_4: with it in the gradient and the
  // printed eq 6 in the length, eq 18 no longer gives the paper's numbers
  const paper::Equilibrium pe17 = paper::solve_eq18(kPaperLmeas, kMeasuredQ, 0.5, paper::r_d,
                                                    true, paper::Derivative::printed_eq14_17);
  r.row("Fe / mg, printed eqs with eq 14-17 for dl4/dq4", kPaperFe,
        pe17.converged ? pe17.F : kNaN, "eq 17 differentiates the corrected eq 6");
  r.json["printed_eqs"] = {{"l_meas", paper::variable_length(kMeasuredQ)},
                           {"qe", to_std(pe.q)},
                           {"Fe", pe.F},
                           {"Fe_with_eq14_17", pe17.converged ? nlohmann::json(pe17.F)
                                                              : nlohmann::json(nullptr)}};
  r.row("x_CoM(qe) (m), over the toes", 0.0, e.eq.com.x(), "paper: 'very close to zero'");
  r.json["qe"] = to_std(e.eq.q);
  r.json["Fe"] = e.F;

  nlohmann::json fig5 = {{"id", "fig05_equilibrium"}, {"kind", "poses"}, {"layout", "overlay"},
                         {"title", "Equilibrium for the measured cable length (Fig. 5)"}};
  fig5["poses"] = {pose_json(leg, qm, p, "measured q", "reference"),
                   pose_json(leg, e.eq.q, e.eq.p, "equilibrium, F/mg = " + std::to_string(e.F))};
  r.figures.push_back(fig5);

  // ---- Fig. 6: four other cable lengths ---------------------------------------------------
  nlohmann::json fig6 = nlohmann::json::array();
  nlohmann::json fig6_poses = nlohmann::json::array();
  nlohmann::json printed_fig6 = nlohmann::json::array();
  for (int c = 0; c < 4; ++c) {
    // the paper's offsets from its measured length, applied to ours: l - l0 = l_meas + dl
    const double length = l_meas + (kFig6Length[c] - kPaperLmeas);
    const Solved s = solve(leg, p, L_meas + (length - l_meas), e.eq.q, e.F);
    if (!s.eq.valid) r.failures.push_back("fig 6 case " + std::to_string(c) + ": " + s.eq.message);
    const std::string tag(1, static_cast<char>('a' + c));
    fig6.push_back({{"case", tag},
                    {"length", length},
                    {"paper_length", kFig6Length[c]},
                    {"qe", to_std(s.eq.q)},
                    {"Fe", s.F},
                    {"paper_Fe", kFig6F[c]}});
    const paper::Equilibrium pc = paper::solve_eq18(kFig6Length[c], kPaperQe, kFig6F[c]);
    printed_fig6.push_back(pc.F);
    r.row("Fig 6" + tag + " F/mg (paper l-l0 = " + std::to_string(kFig6Length[c]).substr(0, 6) +
              ", ours " + std::to_string(length).substr(0, 6) + ")",
          kFig6F[c], s.F, "printed eqs re-solved: " + std::to_string(pc.F));
    nlohmann::json pose = pose_json(leg, s.eq.q, s.eq.p,
                                    "(" + tag + ") l-l0 = " + std::to_string(length).substr(0, 6));
    pose["text"] = "F/mg = " + std::to_string(s.F).substr(0, 5) + " (paper " +
                   std::to_string(kFig6F[c]).substr(0, 5) + ")";
    fig6_poses.push_back(pose);
  }
  r.json["printed_eqs"]["fig6_Fe"] = printed_fig6;
  r.json["fig6"] = fig6;
  r.figures.push_back({{"id", "fig06_equilibria"}, {"kind", "poses"}, {"layout", "grid"},
                       {"columns", 2},  // two heading lines per panel: too wide for four
                       {"title", "Equilibria for four cable lengths (Fig. 6)"},
                       {"poses", fig6_poses}});

  // ---- Fig. 7: sweep of the cable length, with stability minors at K = 20000 -----------
  {
    std::vector<double> x, q[4], xcom, F, pq[4], pF, minors[4];
    std::vector<std::vector<double>> csv;
    Eigen::VectorXd guess_q = e.eq.q;
    double guess_F = e.F;
    Eigen::Vector4d paper_guess = pe.q;
    double paper_F = pe.F;
    const int steps = 40;
    for (int i = 0; i <= steps; ++i) {
      // the paper's l - l0 from 0.044 to 0.064; both models are solved at the same change
      // from their own measured length, which is the figure's abscissa
      const double len = 0.044 + (0.064 - 0.044) * i / steps;
      const Solved s = solve(leg, p, L_meas + (len - kPaperLmeas), guess_q, guess_F);
      x.push_back(1000 * (len - kPaperLmeas));  // mm: metres crowd the ticks
      const bool ok = s.eq.valid;
      for (int j = 0; j < 4; ++j) q[j].push_back(ok ? s.eq.q[j] : kNaN);
      xcom.push_back(ok ? s.eq.com.x() : kNaN);
      F.push_back(ok ? s.F : kNaN);
      StabilityResult st;
      if (ok) {
        st = analyse_stability(elastic_hessian(leg, s.eq, 20000));
        guess_q = s.eq.q;
        guess_F = s.F;
      }
      for (int j = 0; j < 4; ++j) minors[j].push_back(ok ? st.minors[j] : kNaN);
      const paper::Equilibrium pp = paper::solve_eq18(len, paper_guess, paper_F);
      for (int j = 0; j < 4; ++j) pq[j].push_back(pp.converged ? pp.q[j] : kNaN);
      pF.push_back(pp.converged ? pp.F : kNaN);
      if (pp.converged) paper_guess = pp.q, paper_F = pp.F;
      csv.push_back({len - kPaperLmeas, l_meas + (len - kPaperLmeas), len, q[0].back(), q[1].back(), q[2].back(), q[3].back(), xcom.back(),
                     F.back(), minors[0].back(), minors[1].back(), minors[2].back(),
                     minors[3].back(), pq[0].back(), pq[1].back(), pq[2].back(), pq[3].back(),
                     pF.back()});
    }
    r.table("fig07_vs_cable_length",
            {"l_minus_l_meas", "l_minus_l0", "paper_l_minus_l0", "q1", "q2", "q3", "q4", "x_com", "F_over_mg", "minor1_K20000",
             "minor2_K20000", "minor3_K20000", "minor4_K20000", "paper_eq_q1", "paper_eq_q2",
             "paper_eq_q3", "paper_eq_q4", "paper_eq_F"},
            csv);
    nlohmann::json angles = {{"ylabel", "joint angle (rad)"}, {"series", nlohmann::json::array()}};
    for (int j = 0; j < 4; ++j) {  // each coordinate and its printed-eq twin in one colour
      const std::string colour = "C" + std::to_string(j);
      nlohmann::json a = series("q" + std::to_string(j + 1), x, q[j]);
      nlohmann::json b = series("q" + std::to_string(j + 1) + " (printed eqs)", x, pq[j],
                                "dashed");
      a["color"] = b["color"] = colour;
      angles["series"].push_back(a);
      angles["series"].push_back(b);
    }
    nlohmann::json force = {{"ylabel", "F / mg"},
                            {"series", {series("Sinew", x, F), series("paper's printed eqs", x, pF,
                                                                      "dashed")}}};
    for (int c = 0; c < 4; ++c)
      force["markers"].push_back(
          {{"x", 1000 * (kFig6Length[c] - kPaperLmeas)}, {"y", kFig6F[c]}, {"label", c == 0 ? "paper Fig. 6" : ""}});
    r.figures.push_back(
        {{"id", "fig07_vs_cable_length"}, {"kind", "curves"},
         {"title", "Equilibrium, CoM projection and cable force vs cable length (Fig. 7)"},
         {"xlabel", "l - l_meas (mm), l_meas: the length at the measured q"},
         {"panels",
          {angles,
           {{"ylabel", "x_CoM (m)"}, {"series", {series("x_CoM", x, xcom)}}, {"hlines", {0.0}}},
           force}}});
    nlohmann::json mp = nlohmann::json::array();
    for (int j = 0; j < 4; ++j)
      mp.push_back({{"ylabel", "minor " + std::to_string(j + 1)},
                    {"series", {series("det K(1:" + std::to_string(j + 1) + ")", x, minors[j])}},
                    {"hlines", {0.0}}});
    r.figures.push_back({{"id", "fig07b_minors_vs_cable_length"}, {"kind", "curves"},
                         {"title", "Leading principal minors of the Hessian, K = 20000 (sec 2.7)"},
                         {"xlabel", "l - l_meas (mm)"}, {"panels", mp}});
  }

  // ---- 2.7: stability -------------------------------------------------------------------
  {
    const Eigen::MatrixXd A = equilibrium_stiffness(sm, e.eq.q, e.eq.p);
    const Eigen::RowVectorXd J = sm.cable_length_jacobian(e.eq.q, e.eq.p).row(0);
    // eq 29-30: the diagonal of A + K J^T J must be positive
    double kmin = 0;
    for (int i = 0; i < 4; ++i)
      if (A(i, i) < 0 && J[i] != 0) kmin = std::max(kmin, -A(i, i) / (J[i] * J[i]));
    r.json["K_min"] = kmin;
    r.row("K_min eq 29-30 (N/m)", kPaperKmin, kmin, "at Sinew's qe; differs with qe");
    const StabilityResult st = analyse_stability(elastic_hessian(leg, e.eq, 20000));
    r.json["minors_K20000"] = st.minors;
    for (int i = 0; i < 4; ++i)
      r.row("minor " + std::to_string(i + 1) + " of d2U_e, K = 20000", kNaN, st.minors[i],
            i == 1 ? "paper: < 0 for any K (eq 38)" : "");
    const MinStiffnessResult ms =
        min_stiffness_for_definiteness(A, J.transpose() * J);
    r.json["sec2_stable_for_some_K"] = ms.exists;
    r.row("some K makes d2U_e positive definite (1 = yes)", 0, ms.exists ? 1 : 0,
          "paper sec 2.7: no, whatever the parameters");
  }

  // ---- 2.6: the elastic model has the same equilibrium ----------------------------------
  {
    const LoadedModel leg3 = load_model(spec_path("quail_leg_3cables"));
    Eigen::VectorXd p3 = leg3.defaults();
    const double K = 20000;
    p3 = leg3.with(p3, "K", K);
    p3 = leg3.with(p3, "l_v", L_meas - e.F / K);
    p3 = leg3.with(p3, "active_finger", 0);
    p3 = leg3.with(p3, "active_ankle", 0);
    const EquilibriumResult el = solve_critical_point(*leg3.statics, p3, qm);  // from afar
    const double dq = el.converged ? (el.q - e.eq.q).cwiseAbs().maxCoeff() : kNaN;
    r.row("elastic (l_v = l - F/K) vs inextensible: max |dq| (rad)", 0, dq,
          "sec 2.6, quail_leg_3cables.yaml with the ligaments off");
    if (!el.converged) r.failures.push_back("sec 2.6 elastic equilibrium: " + el.message);
  }

  // ---- 2.5: finger pulley radius and winding side (Fig. 10-11) --------------------------
  {
    const LoadedModel left = load_model(spec_path("quail_leg_finger_left"));
    struct Side {
      const LoadedModel* m;
      double sign;  // +1: cable right of the toe pulley (quail_leg), -1: left
    };
    const Side right_side{&leg, 1.0}, left_side{&left, -1.0};
    // The paper holds its "variable length" (the part of l that depends on q) at the
    // measured value while r_d changes: target = l(q_meas; r_d) - s r_d q1m + r_d0 q1m.
    auto solve_rd = [&](const Side& side, double rd, const Eigen::VectorXd& q0, double F0) {
      Eigen::VectorXd pp = side.m->with(side.m->defaults(), "r_d", rd);
      EquilibriumInput in;
      in.p = pp;
      in.target_lengths = Eigen::VectorXd::Constant(
          1, side.m->statics->cable_lengths(qm, pp)[0] - side.sign * rd * qm[0] +
                 paper::r_d * qm[0]);
      in.q0 = q0;
      in.F0 = Eigen::VectorXd::Constant(1, F0);
      return solve_equilibrium(*side.m->statics, in);
    };
    std::vector<double> x, q[4], xcom, F;
    const int steps = 20;
    for (const Side& side : {left_side, right_side}) {
      Eigen::VectorXd guess_q = e.eq.q;
      double guess_F = e.F;
      std::vector<std::vector<double>> rows;  // signed r_d, q1..q4, x_com, F
      // from the nominal radius outwards in both directions so warm starts stay close
      std::vector<double> radii;
      for (int i = 0; i <= steps; ++i) radii.push_back(paper::r_g * i / steps);
      for (double rd : radii) {
        const EquilibriumResult s = solve_rd(side, rd, guess_q, guess_F);
        const bool ok = s.valid;
        rows.push_back({side.sign * rd, ok ? s.q[0] : kNaN, ok ? s.q[1] : kNaN,
                        ok ? s.q[2] : kNaN, ok ? s.q[3] : kNaN, ok ? s.com.x() : kNaN,
                        ok ? s.tensions[0].tension : kNaN});
        if (ok) guess_q = s.q, guess_F = s.tensions[0].tension;
      }
      if (side.sign < 0) std::reverse(rows.begin(), rows.end());  // plot from -r_g up to 0
      for (const auto& row : rows) {
        x.push_back(row[0]);
        for (int j = 0; j < 4; ++j) q[j].push_back(row[1 + j]);
        xcom.push_back(row[5]);
        F.push_back(row[6]);
      }
    }
    std::vector<std::vector<double>> csv;
    for (size_t i = 0; i < x.size(); ++i)
      csv.push_back({x[i], q[0][i], q[1][i], q[2][i], q[3][i], xcom[i], F[i]});
    r.table("fig11_vs_finger_radius",
            {"signed_r_d", "q1", "q2", "q3", "q4", "x_com", "F_over_mg"}, csv);
    nlohmann::json angles = {{"ylabel", "joint angle (rad)"}, {"series", nlohmann::json::array()}};
    for (int j = 0; j < 4; ++j)
      angles["series"].push_back(series("q" + std::to_string(j + 1), x, q[j]));
    r.figures.push_back(
        {{"id", "fig11_vs_finger_radius"}, {"kind", "curves"},
         {"title", "Equilibrium vs finger-pulley radius; negative: cable left of the pulley (Fig. 11)"},
         {"xlabel", "signed finger pulley radius r_d (m)"},
         {"panels",
          {angles,
           {{"ylabel", "x_CoM (m)"}, {"series", {series("x_CoM", x, xcom)}}, {"hlines", {0.0}}},
           {{"ylabel", "F / mg"}, {"series", {series("F", x, F)}}}}}});

    // the three special cases of sec 2.5 and the nominal one (Fig. 10)
    nlohmann::json poses = nlohmann::json::array();
    auto special = [&](const Side& side, double rd, const std::string& label) {
      const EquilibriumResult s = solve_rd(side, rd, e.eq.q, e.F);
      if (!s.valid) r.failures.push_back("sec 2.5 " + label + ": " + s.message);
      poses.push_back(pose_json(*side.m, s.q, s.p, label));
      return s;
    };
    const EquilibriumResult knee = special(right_side, paper::r_g, "r_d = r_g (right)");
    special(right_side, paper::r_d, "r_d = 0.002 (right, nominal)");
    const EquilibriumResult zero = special(right_side, 0.0, "r_d = 0");
    const EquilibriumResult foot = special(left_side, paper::r_c, "r_d = r_c (left)");
    const Eigen::MatrixXd joints = [&] {
      const KernelModel& k = *leg.kernels;
      const int id = k.require("joint_positions");
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(
          k.shape(id).rows, k.shape(id).cols);
      k.eval(id, knee.q.data(), nullptr, knee.p.data(), out.data());
      return Eigen::MatrixXd(out);
    }();
    // joint_positions rows: tarsus (finger joint), tibia (ankle), femur (knee), trunk (hip)
    r.row("sec 2.5 r_d = r_g: x_knee - x_finger (m)", 0, joints(2, 0) - joints(0, 0),
          "knee above the finger joint");
    r.row("sec 2.5 r_d = 0: x_CoM - x_finger (m)", 0, zero.com.x() - joints(0, 0),
          "CoM over the finger joint");
    r.row("sec 2.5 r_d = r_c, left: q1 (rad)", 0, foot.q[0], "vertical foot");
    r.json["sec2_5"] = {{"knee_over_finger_dx", joints(2, 0) - joints(0, 0)},
                        {"com_over_finger_dx", zero.com.x() - joints(0, 0)},
                        {"vertical_foot_q1", foot.q[0]}};
    r.figures.push_back({{"id", "fig10_finger_radius_cases"}, {"kind", "poses"},
                         {"layout", "grid"},
                         {"title", "Finger-pulley radius and winding side (Fig. 10)"},
                         {"poses", poses}});
  }
}

}  // namespace sinew::bird_leg
