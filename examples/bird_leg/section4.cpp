// Section 4 of the bird-leg paper: four bio-inspired ligaments (finger-ankle, ankle-knee and
// two knee-hip ligaments on either side of the knee).
//  - the equilibrium closest to the Fig. 5 posture (absolute angles) with every ligament
//    force >= 5 % of the weight (sec 4.1)
//  - the smallest identical stiffness that makes the Hessian positive definite (sec 4.2),
//    and the paper's remark that half of it on the two knee-hip ligaments also works, checked
//    at the paper's K = 60000 with the threshold of that split
#include <cmath>
#include <limits>

#include "examples/bird_leg/bird_leg.h"
#include "runtime/analysis/closest_equilibrium.h"
#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"

namespace sinew::bird_leg {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const Eigen::Vector4d kFig5Qe(0.1288, -0.2779, 0.5749, -1.6494);  // the paper's Fig. 5
const Eigen::Vector4d kPaperQe(0.1403, -0.2752, 0.5491, -1.6221);
const double kPaperF[4] = {0.5966, 0.1217, 0.5934, 0.0640};
constexpr double kPaperKmin = 60000;
constexpr double kFmin = 0.05;  // N: 5 % of m g = 1 N

}  // namespace

void section4(Report& r) {
  const LoadedModel leg = load_model(spec_path("quail_leg_bio4"));
  const StaticModel& sm = *leg.statics;
  const std::vector<std::string> cables = {"da", "ak", "kh", "kh2"};

  ClosestEquilibriumProblem prob;
  prob.p = leg.defaults();
  prob.generators = cables;
  prob.q_ref = kFig5Qe;
  prob.W = absolute_angles(4);
  prob.F_min = Eigen::VectorXd::Constant(4, kFmin);
  ClosestEquilibriumOptions opt;
  opt.random_starts = 8;  // the paper reports "a local minimum": look around
  opt.start_spread = 0.3;
  const ClosestEquilibriumResult ce = closest_equilibrium(sm, prob, opt);
  if (!ce.success) r.failures.push_back("sec 4 closest equilibrium: " + ce.message);
  for (int i = 0; i < 4; ++i)
    r.row("sec 4 qe[" + std::to_string(i + 1) + "] (rad)", kPaperQe[i], ce.q[i],
          "kh, kh2 hip terms: eq 6 erratum");
  for (int i = 0; i < 4; ++i)
    r.row("sec 4 F_" + cables[i] + " / mg", kPaperF[i], ce.forces[i],
          i == 3 ? "kh2 is not r_g-mirrored l_4 (erratum)" : "");

  // stiffness with the ligament forces held: A = gravity + sum F_i d2l_i; each ligament of
  // stiffness K adds K dl_i dl_i^T, so identical stiffness is A + K B, B = sum dl_i dl_i^T
  Eigen::VectorXd p_off = prob.p;
  for (const auto& c : cables) p_off[sm.cable_param(sm.cable(c))] = 0;  // its switch off
  Eigen::MatrixXd A = sm.potential_hessian(ce.q, p_off);
  const Eigen::MatrixXd Hl = sm.cable_length_hessian(ce.q, p_off);
  const Eigen::MatrixXd J = sm.cable_length_jacobian(ce.q, p_off);
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(4, 4), B_kh = B;
  for (int i = 0; i < 4; ++i) {
    A += ce.forces[i] * Hl.block(4 * i, 0, 4, 4);
    const Eigen::MatrixXd outer = J.row(i).transpose() * J.row(i);
    B += outer;
    if (i >= 2) B_kh += outer;
  }
  const MinStiffnessResult ms = min_stiffness_for_definiteness(A, B);
  r.row("sec 4.2 smallest identical stiffness (N/m)", kPaperKmin, ms.exists ? ms.k : kNaN,
        "paper: K > 60000");
  const double K = ms.exists ? ms.k : kNaN;
  // "A 2 times lower stiffness on K_kh = K_kh2 is also acceptable", read at the paper's
  // stiffness: K on da and ak, K/2 on kh and kh2, i.e. A + K (B - B_kh / 2). Its threshold
  // is the smallest K that makes that matrix positive definite.
  const StabilityResult half = analyse_stability(A + kPaperKmin * (B - 0.5 * B_kh));
  const MinStiffnessResult half_min = min_stiffness_for_definiteness(A, B - 0.5 * B_kh);
  r.row("sec 4.2 K = 60000, K/2 on kh, kh2: stable (1 = yes)", 1, half.stable ? 1 : 0,
        "paper: 'also acceptable'");
  r.row("sec 4.2 smallest K with K/2 on kh, kh2 (N/m)", kNaN,
        half_min.exists ? half_min.k : kNaN, "");
  r.json["sec4"] = {{"qe", to_std(ce.q)},
                    {"F", to_std(ce.forces)},
                    {"K_min_identical", ms.exists ? nlohmann::json(ms.k) : nlohmann::json(nullptr)},
                    {"half_knee_hip_stable_at_K60000", half.stable},
                    {"K_min_half_knee_hip",
                     half_min.exists ? nlohmann::json(half_min.k) : nlohmann::json(nullptr)},
                    {"objective", ce.objective}};

  // the elastic model with K = 1.5 K_min and rest lengths l - F/K keeps qe and is stable
  Eigen::VectorXd p = prob.p;
  const double k_use = 1.5 * K;
  const Eigen::VectorXd L = sm.cable_lengths(ce.q, prob.p);
  const char* stiff[4] = {"K_da", "K_ak", "K_kh", "K_kh2"};
  const char* rest[4] = {"l_vda", "l_vak", "l_vkh", "l_vkh2"};
  for (int i = 0; i < 4; ++i) {
    p = leg.with(p, stiff[i], k_use);
    p = leg.with(p, rest[i], L[i] - ce.forces[i] / k_use);
  }
  const EquilibriumResult el = solve_critical_point(sm, p, kFig5Qe);
  const StabilityResult st = analyse_stability(sm.potential_hessian(el.q, el.p));
  r.row("sec 4 elastic (K = 1.5 K_min) equilibrium = qe: max |dq|", 0,
        el.converged ? (el.q - ce.q).cwiseAbs().maxCoeff() : kNaN, "");
  r.row("sec 4 elastic equilibrium stable (1 = yes)", 1, st.stable ? 1 : 0, "");
  if (!el.valid) r.failures.push_back("sec 4 elastic equilibrium: " + el.message);
  r.figures.push_back({{"id", "fig18_four_ligaments"}, {"kind", "poses"}, {"layout", "overlay"},
                       {"title", "Closest equilibrium with four bio-inspired ligaments, "
                                 "forces >= 5% of the weight (Fig. 18)"},
                       {"poses",
                        {pose_json(leg, kFig5Qe, p, "Fig. 5 posture", "reference"),
                         pose_json(leg, el.q, el.p, "equilibrium")}}});
}

}  // namespace sinew::bird_leg
