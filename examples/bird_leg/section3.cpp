// Section 3 of the bird-leg paper: two single-joint ligaments added at the toe and ankle.
//  - the equilibrium closest to the measured posture (absolute angles) that the three cables
//    can hold with positive forces (eq 41-45)
//  - the paper's iterative choice of K_c R_c^2 and K_d R_d^2 from the leading minors taken in
//    the order q4, q3, q2, q1 (sec 3.2), with K = 20000 in the long cable
//  - rest lengths that make that posture the equilibrium, and its stability
//  - the equilibria and their stability as the long cable's rest length changes (Fig. 13-16)
#include <cmath>
#include <limits>

#include "examples/bird_leg/bird_leg.h"
#include "runtime/analysis/closest_equilibrium.h"
#include "runtime/analysis/continuation.h"
#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"

namespace sinew::bird_leg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Eigen::Vector4d kPaperQe(0.0493, -0.5055, 1.2325, -1.8279);
constexpr double kPaperKcRc2 = 0.1, kPaperKdRd2 = 0.2, kPaperRc = 0.0022, kPaperRd = 0.0032;
constexpr double kK = 20000;  // N/m, every cable (sec 3.2)

double det_block(const Eigen::MatrixXd& H, const std::vector<int>& idx) {
  Eigen::MatrixXd B(idx.size(), idx.size());
  for (size_t i = 0; i < idx.size(); ++i)
    for (size_t j = 0; j < idx.size(); ++j) B(i, j) = H(idx[i], idx[j]);
  return B.determinant();
}

nlohmann::json series(const std::string& label, const std::vector<double>& x,
                      const std::vector<double>& y) {
  nlohmann::json ys = nlohmann::json::array();
  for (double v : y) ys.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
  return {{"label", label}, {"x", x}, {"y", ys}};
}

}  // namespace

void section3(Report& r) {
  const LoadedModel leg = load_model(spec_path("quail_leg_3cables"));
  const StaticModel& sm = *leg.statics;
  const std::vector<std::string> cables = {"long", "finger", "ankle"};

  // ---- the reachable posture closest to the measured one --------------------------------
  ClosestEquilibriumProblem prob;
  prob.p = leg.defaults();
  prob.generators = cables;
  prob.q_ref = kMeasuredQ;
  prob.W = absolute_angles(4);
  prob.F_min = Eigen::VectorXd::Zero(3);
  const ClosestEquilibriumResult ce = closest_equilibrium(sm, prob);
  if (!ce.success) r.failures.push_back("sec 3 closest equilibrium: " + ce.message);
  const Eigen::VectorXd qe = ce.q;
  for (int i = 0; i < 4; ++i)
    r.row("sec 3 qe[" + std::to_string(i + 1) + "] (rad)", kPaperQe[i], qe[i],
          i < 2 ? "q1, q2 free: ligaments balance them" : "eq 45; depends on eq 6 (erratum)");
  for (int i = 0; i < 3; ++i)
    r.row("sec 3 force in '" + cables[i] + "' / mg", kNaN, ce.forces[i], "not printed");

  // ---- the minors method of sec 3.2 -----------------------------------------------------
  // stiffness without the ligaments' own stiffness: gravity + F_i d2l_i + K dl dl^T (long)
  Eigen::VectorXd p_off = prob.p;
  for (const auto& c : cables) p_off[sm.cable_param(sm.cable(c))] = 0;  // its switch off
  Eigen::MatrixXd A = sm.potential_hessian(qe, p_off);
  const Eigen::MatrixXd Hl = sm.cable_length_hessian(qe, p_off);
  const Eigen::MatrixXd J = sm.cable_length_jacobian(qe, p_off);
  for (int i = 0; i < 3; ++i) A += ce.forces[i] * Hl.block(4 * i, 0, 4, 4);
  const int c_long = sm.cable("long");
  A += kK * J.row(c_long).transpose() * J.row(c_long);
  // order q4, q3, q2, q1 (0-based 3, 2, 1, 0)
  const double det1 = A(3, 3), det2 = det_block(A, {2, 3}), det3i = det_block(A, {1, 2, 3});
  const double kc_min = det3i < 0 ? -det3i / det2 : 0;  // det3 = det3i + K_c R_c^2 det2
  Eigen::MatrixXd A3 = A;
  A3(1, 1) += kPaperKcRc2;
  const double det3 = det_block(A3, {1, 2, 3}), det4i = A3.determinant();
  const double kd_min = det4i < 0 ? -det4i / det3 : 0;  // det4 = det4i + K_d R_d^2 det3
  r.row("sec 3.2 det1 = K(4,4) > 0", kNaN, det1, "paper: > 0 for any stiffness");
  r.row("sec 3.2 det2 = det K(3:4,3:4), K = 20000", kNaN, det2, "paper: > 0 once K > 100");
  r.row("sec 3.2 min K_c R_c^2 = -det3i/det2 (N m)", kNaN, kc_min, "paper chooses 0.1");
  r.row("sec 3.2 min K_d R_d^2 with K_c R_c^2 = 0.1 (N m)", kNaN, kd_min, "paper chooses 0.2");
  const bool paper_choice_ok = kPaperKcRc2 > kc_min && kPaperKdRd2 > kd_min;
  // Sinew keeps the paper's choice when it is stable, else doubles the minima
  const double kcrc2 = paper_choice_ok ? kPaperKcRc2 : 2 * kc_min;
  const double kdrd2 = paper_choice_ok ? kPaperKdRd2 : 2 * kd_min;
  const double Rc = std::sqrt(kcrc2 / kK), Rd = std::sqrt(kdrd2 / kK);
  r.row("sec 3.2 R_c (m), K_c = 20000", kPaperRc, Rc, "from K_c R_c^2 = 0.1");
  r.row("sec 3.2 R_d (m), K_d = 20000", kPaperRd, Rd, "from K_d R_d^2 = 0.2");
  r.json["sec3"] = {{"Rc", Rc},
                    {"Rd", Rd},
                    {"qe", to_std(qe)},
                    {"forces", to_std(ce.forces)},
                    {"KcRc2_min", kc_min},
                    {"KdRd2_min", kd_min}};

  // ---- rest lengths that make qe the equilibrium; its stability -------------------------
  Eigen::VectorXd p = prob.p;
  p = leg.with(p, "K", kK);
  p = leg.with(p, "K_c", kK);
  p = leg.with(p, "K_d", kK);
  p = leg.with(p, "R_c", Rc);
  p = leg.with(p, "R_d", Rd);
  // the forces that hold qe with the final radii (the posture does not depend on them: the
  // ligaments only balance q1 and q2), then rest lengths l_v = l - F/K for each cable
  ClosestEquilibriumProblem final_prob = prob;
  final_prob.p = p;
  final_prob.q0 = qe;
  const ClosestEquilibriumResult cf = closest_equilibrium(sm, final_prob);
  if (!cf.success) r.failures.push_back("sec 3 forces with the chosen radii: " + cf.message);
  const Eigen::VectorXd L = sm.cable_lengths(cf.q, p);
  p = leg.with(p, "l_v", L[sm.cable("long")] - cf.forces[0] / kK);
  p = leg.with(p, "l_vd", L[sm.cable("finger")] - cf.forces[1] / kK);
  p = leg.with(p, "l_vc", L[sm.cable("ankle")] - cf.forces[2] / kK);
  const EquilibriumResult el = solve_critical_point(sm, p, kMeasuredQ);
  if (!el.valid) r.failures.push_back("sec 3 elastic equilibrium: " + el.message);
  const StabilityResult st =
      analyse_stability(sm.potential_hessian(el.q, el.p), {{3, 2, 1, 0}, 1e-9, 1e-9});
  r.row("sec 3 elastic equilibrium = qe: max |dq| (rad)", 0,
        el.converged ? (el.q - qe).cwiseAbs().maxCoeff() : kNaN, "rest lengths l - F/K");
  r.row("sec 3 stable (Hessian positive definite, 1 = yes)", 1, st.stable ? 1 : 0,
        "paper: stable (Fig. 12)");
  r.json["sec3"]["stable"] = st.stable;
  r.json["sec3"]["minors_q4_to_q1"] = st.minors;
  r.figures.push_back({{"id", "fig12_three_ligaments"}, {"kind", "poses"}, {"layout", "overlay"},
                       {"title", "Stable equilibrium with three ligaments (Fig. 12)"},
                       {"poses",
                        {pose_json(leg, kMeasuredQ, p, "measured q", "reference"),
                         pose_json(leg, el.q, el.p, "equilibrium")}}});

  // ---- Fig. 13-16: vary the long cable's rest length ------------------------------------
  std::vector<double> x, q[4], F[3], minors[4], xcom;
  std::vector<std::vector<double>> csv;
  nlohmann::json poses = nlohmann::json::array();
  const double lv0 = p[leg.param("l_v")];
  const int steps = 30, zero = 25;  // dl = -0.005 + 0.0002 i; i = 25 is dl = 0
  struct Point {
    EquilibriumResult eq;
    StabilityResult st;
    bool ok = false;
  };
  std::vector<Point> pts(steps + 1);
  // from dl = 0 (the designed equilibrium) outwards, warm-starting each solve from its
  // neighbour: a cold start far from the design finds nothing
  for (int dir : {-1, 1}) {
    Eigen::VectorXd guess = el.q;
    for (int i = zero; i >= 0 && i <= steps; i += dir) {
      const double dl = -0.005 + 0.006 * i / steps;
      Point& pt = pts[i];
      pt.eq = solve_critical_point(sm, leg.with(p, "l_v", lv0 + dl), guess);
      pt.ok = pt.eq.valid && pt.eq.slack_cables.empty();
      if (!pt.ok) continue;
      guess = pt.eq.q;
      pt.st = analyse_stability(sm.potential_hessian(pt.eq.q, pt.eq.p), {{3, 2, 1, 0}, 1e-9, 1e-9});
    }
  }
  for (int i = 0; i <= steps; ++i) {
    const double dl = -0.005 + 0.006 * i / steps;
    const Point& pt = pts[i];
    const bool ok = pt.ok;
    x.push_back(dl);
    for (int j = 0; j < 4; ++j) q[j].push_back(ok ? pt.eq.q[j] : kNaN);
    for (int j = 0; j < 3; ++j) F[j].push_back(ok ? pt.eq.tensions[j].tension : kNaN);
    for (int j = 0; j < 4; ++j) minors[j].push_back(ok ? pt.st.minors[j] : kNaN);
    xcom.push_back(ok ? pt.eq.com.x() : kNaN);
    csv.push_back({dl, q[0].back(), q[1].back(), q[2].back(), q[3].back(), F[0].back(),
                   F[1].back(), F[2].back(), minors[0].back(), minors[1].back(),
                   minors[2].back(), minors[3].back(), xcom.back()});
    const double shown[4] = {-0.005, -0.003, -0.001, 0.001};  // the paper's Fig. 16 a)-d)
    for (int c = 0; c < 4; ++c)
      if (ok && std::fabs(dl - shown[c]) < 1e-9)
        poses.push_back(pose_json(leg, pt.eq.q, pt.eq.p,
                                  "(" + std::string(1, static_cast<char>('a' + c)) +
                                      ") dl = " + std::to_string(shown[c]).substr(0, 6)));
  }
  {
    // Fig. 16 d) is the sweep's last point, dl = +0.001. Where the taut equilibria end on
    // the way there, bisect for the end and report the forces at it: the one that falls
    // to zero is why there is no panel d) at the paper's dl.
    const Point& d = pts[steps];
    r.row("sec 3.3 Fig 16 d) dl = +0.001: taut equilibrium (1 = yes)", 1, d.ok ? 1 : 0,
          d.ok ? "" : "no equilibrium with all three cables taut: see the next rows");
    r.json["sec3"]["fig16d_taut"] = d.ok;
    int last = zero;
    while (last < steps && pts[last + 1].ok) ++last;
    if (last < steps && pts[last].ok) {
      double lo = -0.005 + 0.006 * last / steps, hi = -0.005 + 0.006 * (last + 1) / steps;
      EquilibriumResult at_lo = pts[last].eq;
      for (int it = 0; it < 30; ++it) {
        const double mid = 0.5 * (lo + hi);
        const EquilibriumResult t = solve_critical_point(sm, leg.with(p, "l_v", lv0 + mid), at_lo.q);
        bool taut = t.valid && t.slack_cables.empty();
        for (const auto& ten : t.tensions) taut = taut && ten.tension > 0;
        if (taut) lo = mid, at_lo = t;
        else hi = mid;
      }
      int weakest = 0;
      for (int j = 1; j < 3; ++j)
        if (at_lo.tensions[j].tension < at_lo.tensions[weakest].tension) weakest = j;
      r.row("sec 3.3 largest dl with the three cables taut (m)", 0.001, lo,
            "the '" + cables[weakest] + "' force falls to 0 there");
      r.json["sec3"]["taut_dl_max"] = lo;
      if (!d.ok) {  // panel d) at the last taut equilibrium instead of the paper's +0.001
        nlohmann::json pose = pose_json(leg, at_lo.q, at_lo.p,
                                        "(d) dl = " + std::to_string(lo).substr(0, 8));
        pose["text"] = "taut limit (paper: 0.001)";
        poses.push_back(pose);
      }
      r.json["sec3"]["taut_dl_max_slack_cable"] = cables[weakest];
      r.json["sec3"]["taut_dl_max_F"] = {at_lo.tensions[0].tension, at_lo.tensions[1].tension,
                                         at_lo.tensions[2].tension};
    }
  }
  r.table("fig13_three_ligaments_vs_rest_length",
          {"dl_v", "q1", "q2", "q3", "q4", "F_long", "F_finger", "F_ankle", "minor_q4",
           "minor_q4q3", "minor_q4q3q2", "minor_all", "x_com"},
          csv);
  nlohmann::json angles = {{"ylabel", "joint angle (rad)"}, {"series", nlohmann::json::array()}};
  for (int j = 0; j < 4; ++j)
    angles["series"].push_back(series("q" + std::to_string(j + 1), x, q[j]));
  nlohmann::json forces = {{"ylabel", "F / mg"}, {"series", nlohmann::json::array()}};
  for (int j = 0; j < 3; ++j) forces["series"].push_back(series(cables[j], x, F[j]));
  r.figures.push_back({{"id", "fig13_14_three_ligaments_vs_rest_length"},
                       {"kind", "curves"},
                       {"title", "Three ligaments: equilibrium and forces vs the long cable's "
                                 "rest length (Fig. 13-14)"},
                       {"xlabel", "change of the long cable's rest length (m)"},
                       {"panels",
                        {angles, forces,
                         {{"ylabel", "x_CoM (m)"},
                          {"series", {series("x_CoM", x, xcom)}},
                          {"hlines", {0.0}}}}}});
  nlohmann::json mp = nlohmann::json::array();
  const char* names[4] = {"det K(4,4)", "det K(3:4,3:4)", "det K(2:4,2:4)", "det K"};
  for (int j = 0; j < 4; ++j)
    mp.push_back({{"ylabel", names[j]}, {"series", {series(names[j], x, minors[j])}},
                  {"hlines", {0.0}}});
  r.figures.push_back({{"id", "fig15_three_ligaments_minors"}, {"kind", "curves"},
                       {"title", "Leading minors (order q4, q3, q2, q1) stay positive (Fig. 15)"},
                       {"xlabel", "change of the long cable's rest length (m)"},
                       {"panels", mp}});
  r.figures.push_back({{"id", "fig16_three_ligaments_poses"}, {"kind", "poses"},
                       {"layout", "grid"},
                       {"title", "Equilibria for four rest lengths of the long cable (Fig. 16)"},
                       {"poses", poses}});
  int stable = 0, total = 0;
  for (size_t i = 0; i < x.size(); ++i)
    if (std::isfinite(minors[0][i])) {
      ++total;
      stable += minors[0][i] > 0 && minors[1][i] > 0 && minors[2][i] > 0 && minors[3][i] > 0;
    }
  r.row("sec 3.3 stable points / solved points of the sweep", 1,
        total ? static_cast<double>(stable) / total : kNaN, "paper: stable in all cases");
}

}  // namespace sinew::bird_leg
