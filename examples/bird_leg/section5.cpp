// Section 5 of the bird-leg paper: does the route of a bi-articular ligament decide whether
// an inverted double pendulum (ankle, knee, mass at the hip) can stand stably? The paper
// sets up the model (eq 58-62) with s_c = +1 (the ligament on the same side of both
// pulleys, like real muscles) or s_c = -1 (crossing between the joints, like the conceptual
// red line) but prints no result. Sinew scans a grid of pulley radii, stiffnesses and rest
// lengths, finds every taut equilibrium from a grid of starts, and counts the stable ones.
#include <cmath>
#include <limits>
#include <sstream>

#include "examples/bird_leg/bird_leg.h"
#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"

namespace sinew::bird_leg {

namespace {

struct ScanResult {
  int parameter_sets = 0, equilibria = 0, positive_definite = 0;
  nlohmann::json example_stable, example_unstable;  // a pose of each, when found
};

ScanResult scan(const std::string& spec) {
  const LoadedModel leg = load_model(spec_path(spec));
  const StaticModel& sm = *leg.statics;
  const Eigen::Vector2d q_ref(-0.3, 0.6);
  ScanResult out;
  for (double rc : {0.003, 0.0047, 0.007})
    for (double rg : {0.005, 0.0074, 0.01})
      for (double K : {5e3, 2e4, 8e4})
        for (double T0 : {2.0, 5.0, 10.0, 20.0}) {  // N: ligament tension at q_ref
          Eigen::VectorXd p = leg.defaults();
          p = leg.with(p, "r_c", rc);
          p = leg.with(p, "r_g", rg);
          p = leg.with(p, "K", K);
          p = leg.with(p, "l_v", 0.0);
          const double l_ref = sm.cable_lengths(q_ref, p)[0];
          p = leg.with(p, "l_v", l_ref - T0 / K);
          ++out.parameter_sets;
          std::vector<Eigen::VectorXd> found;
          for (double qa = -1.2; qa <= 1.2 + 1e-9; qa += 0.4)
            for (double qk = -1.2; qk <= 1.2 + 1e-9; qk += 0.4) {
              const EquilibriumResult e = solve_critical_point(sm, p, Eigen::Vector2d(qa, qk));
              // a standing equilibrium: converged, ligament taut, mass above the ankle
              if (!e.valid || !e.slack_cables.empty() || e.tensions[0].tension <= 0) continue;
              if (e.com.y() <= 0 || e.q.cwiseAbs().maxCoeff() > M_PI) continue;
              bool seen = false;
              for (const auto& f : found) seen = seen || (f - e.q).norm() < 1e-6;
              if (seen) continue;
              found.push_back(e.q);
              ++out.equilibria;
              const StabilityResult st = analyse_stability(sm.potential_hessian(e.q, e.p));
              if (st.stable) ++out.positive_definite;
              nlohmann::json& ex = st.stable ? out.example_stable : out.example_unstable;
              if (ex.is_null()) {
                ex = pose_json(leg, e.q, e.p, st.stable ? "stable" : "unstable");
                std::ostringstream text;  // second heading line: short enough for a panel
                text << "r_c = " << rc * 1000 << " mm, K = " << K << " N/m";
                ex["text"] = text.str();
                // the thigh's only named point is the ligament's insertion, 15 mm up: draw
                // the bone on to the hip, where the mass sits (the spec's com)
                const nlohmann::json knee = ex["joints"].back(), hip = ex["com"];
                ex["lines"].push_back({knee[0], knee[1], hip[0], hip[1]});
              }
            }
        }
  return out;
}

}  // namespace

void section5(Report& r) {
  nlohmann::json sec5 = nlohmann::json::object();
  nlohmann::json poses = nlohmann::json::array();
  for (const auto& [key, spec] : {std::pair<std::string, std::string>{"plus", "double_pendulum_plus"},
                                  {"minus", "double_pendulum_minus"}}) {
    const ScanResult s = scan(spec);
    sec5[key] = {{"cases", s.equilibria},
                 {"parameter_sets", s.parameter_sets},
                 {"positive_definite", s.positive_definite}};
    const double share = s.equilibria ? static_cast<double>(s.positive_definite) / s.equilibria
                                      : std::numeric_limits<double>::quiet_NaN();
    r.row("sec 5 s_c = " + std::string(key == "plus" ? "+1" : "-1") +
              ": stable share of " + std::to_string(s.equilibria) + " equilibria",
          std::numeric_limits<double>::quiet_NaN(), share, "paper prints no result");
    for (const nlohmann::json* ex : {&s.example_stable, &s.example_unstable})
      if (!ex->is_null()) {
        nlohmann::json pose = *ex;
        pose["label"] = "s_c = " + std::string(key == "plus" ? "+1: " : "-1: ") +
                        pose["label"].get<std::string>();
        poses.push_back(pose);
      }
  }
  r.json["sec5"] = sec5;
  if (!poses.empty())
    r.figures.push_back({{"id", "sec5_double_pendulum"}, {"kind", "poses"}, {"layout", "grid"},
                         {"title", "Double pendulum: ligament route and stability (sec 5)"},
                         {"poses", poses}});
}

}  // namespace sinew::bird_leg
