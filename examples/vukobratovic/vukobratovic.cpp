// sinew reproduce vukobratovic: Vukobratovic & Frank, "On the stability of biped
// locomotion", Appendix I, on specs/compensating_mass_biped.yaml.
//
//   1. repeatable half-steps (eqs 2-6): Newton on the initial state for the symmetry
//      conditions psi_0 = psi_T, theta_0 = -theta_T (and the rates), with the sensitivity
//      matrix from the variational equations (runtime/analysis/periodic_orbit.h); the
//      monodromy eigenvalues of the half-step map;
//   2. closed symmetric phase portraits (Fig. AI.3) and a perturbed start drifting away;
//   3. the operating diagram over (T, alpha_m) (Figs. AI.4-AI.6): required friction, angle
//      ranges of psi and theta, the feasible region bounded by theta_max, psi_max and
//      mu = 0.9, and curves of constant speed.
//   4. Appendix II (examples/vukobratovic/appendix2.cpp): the 6-DOF body on two massless
//      legs under the control laws 1-6 (specs/vukobratovic_6dof_biped.yaml), a longitudinal
//      impulse, a step up and a hole; body, body path and stationary-gait stability and the
//      disturbance capability.
#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "examples/common/report_files.h"
#include "examples/reproduce.h"
#include "examples/vukobratovic/body6.h"
#include "examples/vukobratovic/gait.h"

namespace sinew {
namespace {

using namespace vukobratovic;
using nlohmann::json;

constexpr double kDeg = 180.0 / M_PI;
// limits of the feasible region (ours; the paper names them but gives no values)
constexpr double kThetaMax = 6 / kDeg;   // lateral lever angle, rad
constexpr double kPsiMax = 12 / kDeg;    // sagittal lever angle, rad
constexpr double kMu = 0.9;              // rubber tip on concrete (the paper)

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(n == 1 ? a : a + (b - a) * i / (n - 1));
  return v;
}

json series(const std::vector<double>& x, const std::vector<double>& y, const std::string& label,
            const std::string& style = "line") {
  return {{"x", x}, {"y", y}, {"label", label}, {"style", style}};
}

json eigen_json(const Eigen::VectorXcd& ev) {
  json a = json::array();
  for (Eigen::Index i = 0; i < ev.size(); ++i) a.push_back({ev[i].real(), ev[i].imag()});
  return a;
}

json vec_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

std::vector<double> scaled(std::vector<double> v, double k) {
  for (double& x : v) x *= k;
  return v;
}

// One orbit of Fig. AI.3 with its full step (the half-step and its mirror).
struct Portrait {
  double T = 0, alpha_m = 0;
  Orbit orbit;
  GaitMeasures half;
  double seconds = 0;
};

// x over k half-steps from x0, mirrored after each: the deviation from the orbit per step
std::vector<double> drift(const Biped& b, double T, double am, const Eigen::VectorXd& orbit,
                          Eigen::VectorXd x, int steps, std::vector<double>* theta_ends) {
  std::vector<double> dev;
  const VectorField f = b.half_step(T, am);
  for (int k = 0; k < steps; ++k) {
    dev.push_back((x - orbit).lpNorm<Eigen::Infinity>());
    theta_ends->push_back(x[1]);
    if (dev.back() > 0.5) break;  // the lever is falling: stop
    const Flow fl = integrate_flow(f, 0, T, x, false);
    if (!fl.ok) break;
    x = Biped::mirror() * fl.x;
  }
  return dev;
}

}  // namespace

int reproduce_vukobratovic(const ReproduceOptions& opt) {
  const Biped b(biped_spec_path());
  std::cerr << "sinew: vukobratovic: " << b.model().kernels->backend() << ", total mass "
            << b.total_mass() << " kg\n";
  json result;
  result["paper"] = "Vukobratovic & Frank, On the stability of biped locomotion (Appendices I, II)";
  result["spec"] = "specs/compensating_mass_biped.yaml";
  result["limits"] = {{"theta_max", kThetaMax}, {"psi_max", kPsiMax}, {"mu", kMu}};

  // ---- 1. repeatable half-steps at a few (T, alpha_m), continuation in alpha_m ----------
  std::vector<Portrait> portraits;
  json orbits = json::array();
  for (double T : {0.6, 0.8}) {
    Eigen::VectorXd guess;
    for (double am : {0.1, 0.2, 0.3}) {
      Portrait p;
      p.T = T;
      p.alpha_m = am;
      const auto t0 = std::chrono::steady_clock::now();
      p.orbit = find_orbit(b.half_step(T, am), 0, T, Biped::mirror(),
                           guess.size() ? guess : forcing_guess(b, T, am));
      p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      if (p.orbit.converged) {
        guess = p.orbit.x0;
        p.half = measure(b, T, am, p.orbit.x0);
      }
      orbits.push_back({{"T", T},
                        {"alpha_m", am},
                        {"converged", p.orbit.converged},
                        {"initial_state", vec_json(p.orbit.x0)},
                        {"state_names", {"psi", "theta", "psi_dot", "theta_dot"}},
                        {"residual", p.orbit.residual},
                        {"iterations", p.orbit.iterations},
                        {"monodromy_eigenvalues", eigen_json(p.orbit.eigenvalues)},
                        {"full_step_eigenvalues", eigen_json(sorted_eigenvalues(
                                                      p.orbit.monodromy * p.orbit.monodromy))},
                        {"seconds", p.seconds},
                        {"message", p.orbit.message}});
      std::cout << std::setprecision(4) << "orbit T = " << T << " s, alpha_m = " << am
                << " rad: " << (p.orbit.converged ? "converged" : "NOT converged") << " in "
                << p.orbit.iterations << " iterations, residual " << p.orbit.residual
                << ", x0 = [" << p.orbit.x0.transpose() << "], |lambda|max = "
                << std::abs(p.orbit.eigenvalues[0]) << ", " << p.seconds << " s\n";
      portraits.push_back(std::move(p));
    }
  }
  result["periodic_orbits"] = orbits;

  // uniqueness: from a distant start Newton finds the same x0 (the paper: one vector of
  // initial conditions per (T, alpha_m))
  const Portrait& ref = portraits[1];
  const Orbit other = find_orbit(b.half_step(ref.T, ref.alpha_m), 0, ref.T, Biped::mirror(),
                                 forcing_guess(b, ref.T, ref.alpha_m) * 0.2);
  const double uniqueness =
      other.converged ? (other.x0 - ref.orbit.x0).lpNorm<Eigen::Infinity>() : NAN;

  // ---- 2. a perturbed start drifts away ------------------------------------------------
  std::vector<double> theta_ends;
  const Eigen::VectorXd kick = (Eigen::VectorXd(4) << 0, 1e-3, 0, 0).finished();
  const std::vector<double> dev =
      drift(b, ref.T, ref.alpha_m, ref.orbit.x0, ref.orbit.x0 + kick, 30, &theta_ends);
  const std::vector<double> dev_orbit =
      drift(b, ref.T, ref.alpha_m, ref.orbit.x0, ref.orbit.x0, 8, &theta_ends);
  theta_ends.clear();
  drift(b, ref.T, ref.alpha_m, ref.orbit.x0, ref.orbit.x0 + kick, 30, &theta_ends);
  double growth = NAN;  // measured deviation ratio per half-step over the first steps
  if (dev.size() > 4) growth = std::pow(dev[4] / dev[0], 0.25);
  std::cout << "perturbed start (theta_0 + 1e-3 rad): deviation " << dev.front() << " -> "
            << dev.back() << " after " << dev.size() - 1 << " half-steps; growth "
            << growth << " per half-step, |lambda|max = "
            << std::abs(ref.orbit.eigenvalues[0]) << "\n";
  json a2_figures = json::array(), a2_table = json::array();  // Appendix II (appendix2.cpp)
  std::vector<double> steps_axis;
  for (size_t k = 0; k < dev.size(); ++k) steps_axis.push_back(static_cast<double>(k));
  result["disturbances"] = {
      {"simplified_model",
       {{"case", "initial theta perturbed by 1e-3 rad, no control"},
        {"T", ref.T},
        {"alpha_m", ref.alpha_m},
        {"per_step_deviation", dev},
        {"unperturbed_per_step_deviation", dev_orbit},
        {"growth_per_half_step", growth},
        {"largest_monodromy_eigenvalue", std::abs(ref.orbit.eigenvalues[0])},
        {"steps_to_recover", nullptr},
        {"recovers", false}}},
      {"six_dof_body", reproduce_appendix2(opt.quick, a2_figures, a2_table)}};

  // ---- 3. operating diagram ------------------------------------------------------------
  const int n = opt.quick ? 4 : 50;
  const std::vector<double> Ts = linspace(0.4, 1.2, n), As = linspace(0.05, 1.0, n);
  const Diagram d = operating_diagram(b, Ts, As, 0, diagram_options());
  std::cout << "operating diagram " << Ts.size() << " x " << As.size() << ": " << d.converged
            << " converged, " << d.seconds << " s\n";
  json grid;
  grid["T"] = Ts;
  grid["alpha_m"] = As;
  json conv = json::array(), fric = json::array(), prange = json::array(),
       trange = json::array(), feas = json::array(), speed = json::array(),
       normal = json::array(), eig = json::array(), yaw = json::array(), arm = json::array();
  int feasible_count = 0, unstable = 0;
  double feasible_yaw = 0, feasible_arm = 0;  // over the feasible points
  for (size_t i = 0; i < Ts.size(); ++i) {
    json c = json::array(), f = json::array(), pr = json::array(), tr = json::array(),
         fe = json::array(), sp = json::array(), nz = json::array(), ev = json::array(),
         yw = json::array(), ya = json::array();
    for (size_t j = 0; j < As.size(); ++j) {
      const DiagramPoint& p = d.at[i][j];
      c.push_back(p.converged);
      sp.push_back(2 * b.leg_length() * std::sin(As[j] / 2) / Ts[i]);
      if (!p.converged) {
        for (json* a : {&f, &pr, &tr, &nz, &ev, &yw, &ya}) a->push_back(nullptr);
        fe.push_back(false);
        continue;
      }
      const GaitMeasures& g = p.measures;
      f.push_back(g.friction);
      pr.push_back(g.psi_range);
      tr.push_back(g.theta_range);
      nz.push_back(g.min_normal);
      yw.push_back(g.yaw_torque);
      ya.push_back(g.yaw_arm);
      ev.push_back(p.max_eigenvalue);
      const bool ok = g.theta_range <= kThetaMax && g.psi_range <= kPsiMax && g.friction <= kMu &&
                      g.min_normal > 0;
      fe.push_back(ok);
      feasible_count += ok;
      if (ok) {
        feasible_yaw = std::max(feasible_yaw, g.yaw_torque);
        feasible_arm = std::max(feasible_arm, g.yaw_arm);
      }
      unstable += p.max_eigenvalue > 1;
    }
    conv.push_back(c);
    fric.push_back(f);
    prange.push_back(pr);
    trange.push_back(tr);
    feas.push_back(fe);
    speed.push_back(sp);
    normal.push_back(nz);
    yaw.push_back(yw);
    arm.push_back(ya);
    eig.push_back(ev);
  }
  std::cout << "support foot's yaw moment over the feasible points: up to " << feasible_yaw
            << " N m, |M_z|/R_z up to " << feasible_arm << " m (a disc foot at mu = " << kMu
            << " needs a radius of " << 1.5 * feasible_arm / kMu << " m)\n";
  grid["layout"] = "[i][j]: T[i], alpha_m[j]";
  grid["converged"] = conv;
  grid["friction"] = fric;
  grid["psi_range"] = prange;
  grid["theta_range"] = trange;
  grid["min_normal_force"] = normal;
  grid["max_yaw_torque"] = yaw;  // N m, the support foot's moment about the vertical
  grid["yaw_torque_per_normal_force"] = arm;  // m, max |M_z| / R_z
  grid["largest_monodromy_eigenvalue"] = eig;
  grid["feasible"] = feas;
  grid["speed"] = speed;
  grid["seconds"] = d.seconds;
  grid["converged_count"] = d.converged;
  grid["feasible_count"] = feasible_count;
  result["operating_diagram"] = grid;

  // ---- table against the paper's statements --------------------------------------------
  double max_res = 0;
  for (const Portrait& p : portraits) max_res = std::max(max_res, p.orbit.residual);
  json table = json::array();
  auto row = [&](const std::string& paper, const std::string& ours, bool agrees) {
    table.push_back({{"paper", paper}, {"sinew", ours}, {"agrees", agrees}});
    std::cout << (agrees ? "  agrees   " : "  DIFFERS  ") << paper << "\n            " << ours
              << "\n";
  };
  std::ostringstream s1, s2, s3, s4;
  s1 << "Newton with the variational sensitivity matrix closes every listed orbit; largest "
        "symmetry residual "
     << max_res;
  row("repeatability conditions (2) can be met by solving (5) for the initial state",
      s1.str(), max_res <= 1e-8);
  s2 << "from a start 5x closer to zero Newton reaches the same x0 within " << uniqueness;
  row("one vector of initial conditions per (T, alpha_m)", s2.str(), uniqueness < 1e-6);
  s3 << "all " << d.converged << " converged grid points have |lambda|max > 1 (" << unstable
     << "); a 1e-3 rad start error grows " << growth << "x per half-step";
  row("the motion has an unstable character: a perturbation destroys repeatability", s3.str(),
      unstable == d.converged && growth > 1);
  s4 << d.converged << " of " << Ts.size() * As.size() << " grid points converge, "
     << feasible_count << " are inside theta_max = " << kThetaMax * kDeg
     << " deg, psi_max = " << kPsiMax * kDeg << " deg, mu = " << kMu;
  row("(5) converges in a domain of (T, alpha_m); the working diagram is bounded by theta_max, "
      "psi_max and mu = 0.9",
      s4.str(), d.converged > 0 && feasible_count > 0);
  for (const json& r : a2_table) table.push_back(r);
  result["table"] = table;

  if (!opt.json.empty() && !write_json_file(opt.json, result)) return 1;
  if (opt.out.empty()) return 0;
  std::filesystem::create_directories(opt.out);

  // ---- figures --------------------------------------------------------------------------
  json figures = json::array();
  {  // Fig. AI.3: theta against psi over a full step (half-step + mirror), and rates
    json a = json::array(), bpan = json::array(), cpan = json::array();
    for (const Portrait& p : portraits) {
      if (!p.orbit.converged) continue;
      std::ostringstream label;
      label << "T = " << p.T << " s, alpha_m = " << p.alpha_m;
      const GaitMeasures& g = p.half;
      std::vector<double> psi = g.psi, th = g.theta, psid = g.psi_dot, thd = g.theta_dot;
      for (size_t k = 1; k < g.t.size(); ++k) {  // the mirrored half-step
        psi.push_back(g.psi[k]);
        th.push_back(-g.theta[k]);
        psid.push_back(g.psi_dot[k]);
        thd.push_back(-g.theta_dot[k]);
      }
      a.push_back(series(scaled(psi, kDeg), scaled(th, kDeg), label.str()));
      bpan.push_back(series(scaled(psi, kDeg), scaled(psid, kDeg), label.str()));
      cpan.push_back(series(scaled(th, kDeg), scaled(thd, kDeg), label.str()));
    }
    // curves panels share x; draw three figures
    figures.push_back({{"id", "figAI3_theta_psi"},
                       {"kind", "curves"},
                       {"title", "Repeatable steps: lever angles over a full step"},
                       {"xlabel", "psi (deg)"},
                       {"panels", {{{"ylabel", "theta (deg)"}, {"legend", "outside"}, {"series", a}}}}});
    figures.push_back({{"id", "figAI3_psi_phase"},
                       {"kind", "curves"},
                       {"title", "Phase portrait of psi over a full step"},
                       {"xlabel", "psi (deg)"},
                       {"panels", {{{"ylabel", "psi' (deg/s)"}, {"legend", "outside"}, {"series", bpan}}}}});
    figures.push_back({{"id", "figAI3_theta_phase"},
                       {"kind", "curves"},
                       {"title", "Phase portrait of theta over a full step"},
                       {"xlabel", "theta (deg)"},
                       {"panels", {{{"ylabel", "theta' (deg/s)"}, {"legend", "outside"}, {"series", cpan}}}}});
  }
  {  // the drift of a perturbed start, against |lambda|^k
    std::vector<double> pred;
    for (size_t k = 0; k < dev.size(); ++k)
      pred.push_back(dev[0] * std::pow(std::abs(ref.orbit.eigenvalues[0]), double(k)));
    std::vector<double> kk_orbit;
    for (size_t k = 0; k < dev_orbit.size(); ++k) kk_orbit.push_back(double(k));
    figures.push_back(
        {{"id", "drift_perturbed_start"},
         {"kind", "curves"},
         {"title", "A perturbed start drifts away (no control)"},
         {"xlabel", "half-steps"},
         {"panels",
          {{{"ylabel", "|x - x_orbit| at step start"},
            {"logy", true},
            {"series",
             {series(steps_axis, dev, "theta_0 + 1e-3 rad", "line"),
              series(steps_axis, pred, "1e-3 |lambda_max|^k", "dashed"),
              series(kk_orbit, dev_orbit, "on the orbit (integration error)", "points")}}}}}});
  }
  {  // Figs. AI.4 and AI.5: friction and angle ranges against alpha_m for a few T
    json fp = json::array(), pp = json::array(), tp = json::array();
    for (size_t i = 0; i < Ts.size(); i += opt.quick ? 1 : 12) {
      std::vector<double> f, pr, tr;
      for (size_t j = 0; j < As.size(); ++j) {
        const DiagramPoint& p = d.at[i][j];
        // where the foot would lift off (R_z <= 0) the ratio means nothing: a gap
        f.push_back(p.converged && p.measures.min_normal > 0 ? p.measures.friction : NAN);
        pr.push_back(p.converged ? p.measures.psi_range * kDeg : NAN);
        tr.push_back(p.converged ? p.measures.theta_range * kDeg : NAN);
      }
      std::ostringstream label;
      label << "T = " << std::setprecision(3) << Ts[i] << " s";
      fp.push_back(series(scaled(As, kDeg), f, label.str()));
      pp.push_back(series(scaled(As, kDeg), pr, label.str()));
      tp.push_back(series(scaled(As, kDeg), tr, label.str()));
    }
    auto nulls = [](json panel) {
      for (auto& s : panel)
        for (auto& y : s["y"])
          if (y.is_number() && std::isnan(y.get<double>())) y = nullptr;
      return panel;
    };
    figures.push_back({{"id", "figAI4_friction"},
                       {"kind", "curves"},
                       {"title", "Required friction coefficient (gaps: the foot would lift off)"},
                       {"xlabel", "alpha_m (deg)"},
                       {"panels", {{{"ylabel", "mu required"}, {"hlines", {kMu}},
                                    {"logy", true}, {"series", nulls(fp)}}}}});
    figures.push_back({{"id", "figAI5_angle_ranges"},
                       {"kind", "curves"},
                       {"title", "Angle ranges of the compensating lever"},
                       {"xlabel", "alpha_m (deg)"},
                       {"panels",
                        {{{"ylabel", "max |psi| (deg)"}, {"hlines", {kPsiMax * kDeg}},
                          {"series", nulls(pp)}},
                         {{"ylabel", "max |theta| (deg)"}, {"hlines", {kThetaMax * kDeg}},
                          {"series", nulls(tp)}}}}});
  }
  {  // Fig. AI.6: the operating diagram in (alpha_m, T)
    std::vector<double> fx, fy, ix, iy, nx, ny;
    for (size_t i = 0; i < Ts.size(); ++i)
      for (size_t j = 0; j < As.size(); ++j) {
        const DiagramPoint& p = d.at[i][j];
        const bool ok = feas[i][j].get<bool>();
        (p.converged ? (ok ? fx : ix) : nx).push_back(As[j] * kDeg);
        (p.converged ? (ok ? fy : iy) : ny).push_back(Ts[i]);
      }
    json ser = json::array();
    ser.push_back({{"x", fx}, {"y", fy}, {"label", "feasible"}, {"style", "points"},
                   {"color", "C2"}});
    ser.push_back({{"x", ix}, {"y", iy}, {"label", "outside the limits"}, {"style", "points"},
                   {"color", "0.75"}});
    ser.push_back({{"x", nx}, {"y", ny}, {"label", "no convergence"}, {"style", "points"},
                   {"color", "#d62728"}});
    const char* speed_colors[] = {"#1f77b4", "#9467bd", "#8c564b", "#17becf"};
    int speed_index = 0;
    for (double v : {0.1, 0.2, 0.3, 0.4}) {  // T = 2 l sin(alpha/2) / v
      std::vector<double> x;
      for (double a : As) x.push_back(a * kDeg);
      std::ostringstream label;
      label << "v = " << v << " m/s";
      json s = series(x, {}, label.str(), "dashed");
      json yy = json::array();
      for (double a : As) {
        const double T = 2 * b.leg_length() * std::sin(a / 2) / v;
        yy.push_back(T >= Ts.front() && T <= Ts.back() ? json(T) : json(nullptr));
      }
      s["y"] = yy;
      s["color"] = speed_colors[speed_index++];
      ser.push_back(s);
    }
    figures.push_back({{"id", "figAI6_operating_diagram"},
                       {"kind", "curves"},
                       {"title", "Operating diagram (|theta| <= 6, |psi| <= 12 deg, mu <= 0.9)"},
                       {"xlabel", "alpha_m (deg)"},
                       {"panels", {{{"ylabel", "T (s)"}, {"legend", "outside"}, {"series", ser}}}}});
  }
  for (const json& f : a2_figures) figures.push_back(f);
  if (!write_figures(opt.out, "vukobratovic", result["paper"], figures, opt.plots)) return 1;
  return 0;
}

}  // namespace sinew
