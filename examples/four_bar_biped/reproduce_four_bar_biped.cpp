// `sinew reproduce four-bar-biped`: optimal cyclic steps of the biped with crossed four-bar
// knees and of its revolute-knee twin (Aoustin & Hamon 2013, sections 4-5), by the parametric
// optimisation of gait_problem.h solved with IPOPT on exact first derivatives. The step has a double
// support, a toe impact and a flat-foot single support ended by a heel impact; the paper's
// underactuated toe-rotation sub-phase is not in it yet (docs/four_bar_biped.md).
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <map>
#include <sstream>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "compiler/program_files.h"
#include "examples/common/loaded_model.h"
#include "examples/common/report_files.h"
#include "examples/four_bar_biped/closed_loop.h"
#include "examples/four_bar_biped/gait_problem.h"
#include "examples/four_bar_biped/ipopt_solve.h"
#include "examples/four_bar_biped/parametrisation.h"
#include "examples/four_bar_biped/stored_steps.h"
#include "examples/reproduce.h"

namespace sinew {

namespace {

using biped::GaitConfig;
using biped::GaitEvaluation;
using biped::GaitProblem;

constexpr double kDeg = 180 / M_PI;

struct StepResult;
nlohmann::json ev_count(const std::vector<StepResult>& res);

struct StepResult {
  double speed_kmh = 0;
  bool success = false;
  std::string status;
  int evaluations = 0, iterations = 0;
  double violation = 0;
  double criterion = std::nan(""), foot_angle_end = std::nan("");
  double share[3] = {0, 0, 0}, durations[3] = {0, 0, 0};
  Eigen::VectorXd P;
  GaitEvaluation ev;
};

// start: P to start from (empty: the heuristic start)
StepResult optimise(const biped::BipedKernels& b, GaitConfig cfg, int max_iterations,
                    const Eigen::VectorXd& start) {
  const double kmh = cfg.speed * 3.6;
  const GaitProblem prob(b, cfg);
  StepResult r;
  r.speed_kmh = kmh;
  if (max_iterations <= 0) {
    // quick: the (converged) stored step as it is; a few interior-point iterations from an
    // optimum first move into the interior, far from it (violation 0.9 after 5)
    r.P = start;
    r.status = "not re-solved (--quick): the stored step, evaluated";
    try {
      const GaitEvaluation e = prob.evaluate(start, false);
      r.violation = std::max(e.eq.cwiseAbs().maxCoeff(), std::max(0.0, e.in.maxCoeff()));
    } catch (const std::exception&) {
      r.violation = std::nan("");
    }
  } else {
    biped::IpoptOptions io;
    io.max_iterations = max_iterations;
    const biped::IpoptResult res = biped::solve_ipopt(
        prob.nlp(), start.size() ? start : prob.heuristic_start(0.25 + 0.05 * kmh), io);
    r.success = res.success;
    r.status = res.status;
    r.iterations = res.iterations;
    r.evaluations = res.evaluations;
    r.violation = res.constraint_violation;
    r.P = res.x;
  }
  try {
    r.ev = prob.evaluate(r.P, false, true);
    r.criterion = r.ev.criterion;
    const double tot = r.ev.phase_criterion[0] + r.ev.phase_criterion[1];
    r.share[0] = r.ev.phase_criterion[0] / tot;
    r.share[1] = r.ev.phase_criterion[1] / tot;
    r.durations[0] = r.ev.T_ds;
    r.durations[1] = r.ev.T - r.ev.T_ds;
    // stance foot (foot 1) at the end of the step: flat without the toe sub-phase
    r.foot_angle_end = b.foot_angle(0, r.ev.impacts.front().q) * kDeg;
  } catch (const std::exception& e) {
    r.success = false;
    r.status += std::string("; evaluation failed: ") + e.what();
  }
  return r;
}

// The best of several starts (empty entries: the heuristic start): the problem has several
// local optima (at 2.2 km/h the four-bar step converges to 525.4 from the heuristic start
// and to 732.3 from another step); a converged result beats an unconverged one.
StepResult optimise_multistart(const biped::BipedKernels& b, GaitConfig cfg, int max_iterations,
                               const std::vector<Eigen::VectorXd>& starts, int* chosen = nullptr) {
  StepResult best;
  int k = 0;
  for (const Eigen::VectorXd& st : starts) {
    StepResult r = optimise(b, cfg, max_iterations, st);
    std::cerr << "  start " << k << ": C_W " << r.criterion << ", " << r.status << "\n";
    const bool better = !std::isfinite(best.criterion) ||
                        (r.success && !best.success) ||
                        (r.success == best.success && std::isfinite(r.criterion) &&
                         r.criterion < best.criterion);
    if (better) {
      best = std::move(r);
      if (chosen) *chosen = k;
    }
    ++k;
  }
  return best;
}

nlohmann::json ev_count(const std::vector<StepResult>& res) {
  nlohmann::json a = nlohmann::json::array();
  for (const StepResult& r : res) a.push_back(r.evaluations);
  return a;
}

void write_csv(const std::string& path, const biped::BipedKernels& b, const StepResult& r) {
  std::ofstream f(path);
  const int n = b.n();
  f << "# " << b.name() << " optimal step at " << r.speed_kmh << " km/h, C_W = " << r.criterion
    << " N^2 m s; status: " << r.status << "\n";
  f << "t,phase";
  for (const char* w : {"q_", "qd_", "qdd_"})
    for (const std::string& qn : b.q_names()) f << ',' << w << qn;
  for (int c : b.actuated()) f << ",Gamma_" << b.q_names()[c];
  f << ",fx_foot1,fy_foot1,fx_foot2,fy_foot2,zmp_x\n" << std::setprecision(10);
  for (const biped::GaitSample& s : r.ev.samples) {
    f << s.t << ',' << (s.phase == 0 ? "double_support" : "flat_foot");
    for (const Eigen::VectorXd* v : {&s.q, &s.qd, &s.qdd})
      for (int i = 0; i < n; ++i) f << ',' << (*v)[i];
    for (int i = 0; i < s.u.size(); ++i) f << ',' << s.u[i];
    for (int i = 0; i < 4; ++i) f << ',' << s.ground[i];
    f << ',' << s.zmp << '\n';
  }
  f << "\n# impacts: t,what,then q, qd-, qd+ (coordinates as above), impulses foot 1 (x, y), "
       "foot 2 (x, y) N s, take-off velocity m/s\n";
  for (const biped::GaitImpact& im : r.ev.impacts) {
    f << im.t << ",\"" << im.what << '"';
    for (const Eigen::VectorXd* v : {&im.q, &im.qd_minus, &im.qd_plus})
      for (int i = 0; i < n; ++i) f << ',' << (*v)[i];
    f << ',' << im.impulse_foot1[0] << ',' << im.impulse_foot1[1] << ',' << im.impulse_foot2[0]
      << ',' << im.impulse_foot2[1] << ',' << im.takeoff_velocity << '\n';
  }
}

}  // namespace

int reproduce_four_bar_biped(const ReproduceOptions& opt) {
  const std::vector<std::pair<std::string, std::string>> knees = {
      {"four_bar", "specs/four_bar_biped.yaml"}, {"revolute", "specs/revolute_knee_biped.yaml"}};
  // quick (`reproduce --quick`, as `reproduce all` in the test suite runs): 2.2 km/h only,
  // the stored optimum evaluated
  const bool quick = opt.quick;
  std::vector<double> speeds;
  if (quick)
    speeds = {2.2};
  else
    for (int i = 0; i <= 12; ++i) {
      speeds.push_back(1.0 + 0.25 * i);
      if (i == 4) speeds.push_back(2.2);  // the paper's speed of Fig. 5
    }
  // full: up to 500 iterations (the converging solves from the heuristic start take 100-440);
  // quick: the stored steps evaluated, not re-solved
  const int max_iterations = quick ? 0 : 500;
  const double friction = GaitConfig().friction;
  nlohmann::json result = {{"paper", "four-bar-biped"},
                           {"speeds", speeds},
                           {"friction", friction},
                           {"toe_phase", false},
                           {"paper_criterion_2_2", 1350.0}};
  std::map<std::string, std::vector<StepResult>> all;
  std::map<std::string, std::unique_ptr<biped::BipedKernels>> kernels;
  std::vector<biped::ClosedLoopResult> loops;
  for (const auto& [knee, spec] : knees) {
    kernels[knee] = std::make_unique<biped::BipedKernels>(data_file(spec));
    const biped::BipedKernels& b = *kernels[knee];
    std::vector<StepResult> res(speeds.size());
    // One speed after the other, each started from the previous speed's step (continuation):
    // IPOPT's sequential MUMPS (Debian's libmumps-seq) is not thread-safe, so the speeds cannot
    // run on threads of one process.
    for (size_t i = 0; i < speeds.size(); ++i) {
      // quick: from the stored step; full: the best of the heuristic start and the previous
      // speed's step (continuation), and at 2.2 km/h also the stored step
      std::vector<Eigen::VectorXd> starts;
      if (quick) {
        starts.push_back(biped::stored_step(knee));
      } else {
        starts.push_back(Eigen::VectorXd());
        if (i > 0 && std::isfinite(res[i - 1].criterion)) starts.push_back(res[i - 1].P);
        if (std::abs(speeds[i] - 2.2) < 1e-9) starts.push_back(biped::stored_step(knee));
      }
      GaitConfig cfg;
      cfg.speed = speeds[i] / 3.6;
      res[i] = optimise_multistart(b, cfg, max_iterations, starts);
      std::cerr << knee << " " << speeds[i] << " km/h: C_W " << res[i].criterion << ", "
                << res[i].status << "\n";
    }
    nlohmann::json k = {{"spec", spec}};
    nlohmann::json cw = nlohmann::json::array(), fa = nlohmann::json::array(),
                   sh = nlohmann::json::array(), du = nlohmann::json::array(),
                   st = nlohmann::json::array(), ok = nlohmann::json::array(),
                   it = nlohmann::json::array(), vi = nlohmann::json::array(),
                   dl = nlohmann::json::array(), pp = nlohmann::json::array();
    for (const StepResult& r : res) {
      cw.push_back(r.criterion);
      fa.push_back(r.foot_angle_end);
      sh.push_back({r.share[0], r.share[1], r.share[2]});
      du.push_back({r.durations[0], r.durations[1], r.durations[2]});
      st.push_back(r.status);
      ok.push_back(r.success);
      it.push_back(r.iterations);
      vi.push_back(r.violation);
      dl.push_back(r.ev.d);
      pp.push_back(std::vector<double>(r.P.data(), r.P.data() + r.P.size()));
    }
    k["C_W"] = cw;
    k["foot_angle_end"] = fa;
    k["phase_share"] = sh;
    k["phase_durations"] = du;
    k["status"] = st;
    k["converged"] = ok;
    k["evaluations"] = ev_count(res);
    k["constraint_violation"] = vi;
    k["step_length"] = dl;
    k["iterations"] = it;
    k["P"] = pp;
    // how the step at 2.2 km/h moves with the choices of gait_config.h, each from the stored
    // step (full run only)
    // Each variant starts from the reference step at 2.2 km/h: a looser constraint (friction
    // 1.0, torque_max 200 N m) keeps that start feasible, so its optimum cannot be higher
    // than the reference one; `monotone` records whether that holds (a test of optimality).
    nlohmann::json sens = nlohmann::json::array();
    size_t i22 = 0;
    for (size_t i = 0; i < speeds.size(); ++i)
      if (std::abs(speeds[i] - 2.2) < 1e-9) i22 = i;
    const StepResult& ref = res[i22];
    if (!quick) {
      struct Variant { const char* what; double mu, torque; };
      for (const Variant& v : {Variant{"reference (friction 0.7, torque_max 150 N m)", 0.7, 150},
                               Variant{"friction 0.5", 0.5, 150}, Variant{"friction 1.0", 1.0, 150},
                               Variant{"torque_max 100 N m", 0.7, 100},
                               Variant{"torque_max 200 N m", 0.7, 200}}) {
        GaitConfig cfg;
        cfg.speed = 2.2 / 3.6;
        cfg.friction = v.mu;
        cfg.torque_max = v.torque;
        const StepResult r = optimise(b, cfg, max_iterations, ref.P);
        std::cerr << knee << " 2.2 km/h, " << v.what << ": C_W " << r.criterion << ", " << r.status
                  << "\n";
        nlohmann::json row = {{"variant", v.what}, {"friction", v.mu}, {"torque_max", v.torque},
                              {"C_W", r.criterion}, {"status", r.status},
                              {"converged", r.success}, {"constraint_violation", r.violation}};
        const GaitConfig reference;
        if (v.mu >= reference.friction && v.torque >= reference.torque_max)
          row["monotone"] = r.criterion <= ref.criterion * (1 + 1e-5);  // IPOPT tol 1e-6
        sens.push_back(row);
      }
    }
    k["sensitivity_2_2"] = sens;
    // the independent check (closed_loop.h): the stored 2.2 km/h step in closed loop, with the
    // physical touchdown of the swing heel (the figures), then for comparison with the
    // touchdown imposed at the planned end
    {
      GaitConfig cfg;
      cfg.speed = 2.2 / 3.6;
      const GaitProblem prob(b, cfg);
      biped::ClosedLoopOptions co;
      if (quick) co.steps = 1, co.poincare = false;
      loops.push_back(biped::simulate_closed_loop(b, prob, biped::stored_step(knee), co, knee));
      const biped::ClosedLoopResult& physical = loops.back();
      co.touchdown_gap = 1e-3;
      const biped::ClosedLoopResult imposed =
          biped::simulate_closed_loop(b, prob, biped::stored_step(knee), co, knee);
      k["closed_loop"] = biped::closed_loop_json(physical);
      k["closed_loop"]["imposed_touchdown"] = biped::closed_loop_json(imposed);
      std::cerr << knee << " stored 2.2 km/h step in closed loop: " << physical.message
                << ", spectral radius " << physical.spectral_radius
                << "; touchdown imposed within 1 mm: " << imposed.message << ", spectral radius "
                << imposed.spectral_radius << "\n";
    }
    result[knee] = k;
    if (!opt.out.empty()) {
      std::filesystem::create_directories(opt.out);
      for (const StepResult& r : res)
        if (std::abs(r.speed_kmh - 2.2) < 1e-9) write_csv(opt.out + "/gait_" + knee + "_2.2.csv", b, r);
    }
    all[knee] = std::move(res);
  }
  // The speed where the four-bar criterion falls below the revolute one: reported only when
  // every speed converged for both knees and the difference changes sign exactly once, from
  // worse to better; otherwise null, with the reason in crossover_note.
  nlohmann::json crossover = nullptr;
  std::string note;
  int changes = 0;
  bool all_converged = true;
  for (size_t i = 0; i < speeds.size(); ++i)
    all_converged = all_converged && all["four_bar"][i].success && all["revolute"][i].success;
  for (size_t i = 0; i + 1 < speeds.size(); ++i) {
    const double a0 = all["four_bar"][i].criterion - all["revolute"][i].criterion;
    const double a1 = all["four_bar"][i + 1].criterion - all["revolute"][i + 1].criterion;
    if ((a0 > 0) != (a1 > 0)) {
      ++changes;
      if (a0 > 0) crossover = speeds[i] + (speeds[i + 1] - speeds[i]) * a0 / (a0 - a1);
    }
  }
  if (!all_converged) {
    crossover = nullptr;
    note = "not every speed converged";
  } else if (changes != 1 || crossover.is_null()) {
    crossover = nullptr;
    note = "four-bar minus revolute changes sign " + std::to_string(changes) +
           " times: no single crossover";
  } else {
    note = "one change of sign, from worse to better";
  }
  result["crossover_speed"] = crossover;
  result["crossover_note"] = note;

  std::cout << "Aoustin & Hamon (2013), optimal cyclic steps (double support, toe impact, flat "
               "foot, heel impact; no toe-rotation sub-phase), friction "
            << friction << "\n"
            << std::setw(8) << "km/h" << std::setw(14) << "C_W 4-bar" << std::setw(14)
            << "C_W revolute" << "   status\n";
  for (size_t i = 0; i < speeds.size(); ++i) {
    const StepResult &a = all["four_bar"][i], &r = all["revolute"][i];
    std::cout << std::fixed << std::setprecision(2) << std::setw(8) << speeds[i] << std::setw(14)
              << std::setprecision(1) << a.criterion << std::setw(14) << r.criterion << "   "
              << (a.success ? "ok" : "NOT CONVERGED") << " / " << (r.success ? "ok" : "NOT CONVERGED")
              << "\n";
  }
  std::cout << "paper (with the toe sub-phase), 2.2 km/h, four-bar: C = 1350 N^2 m s\n";
  if (!opt.json.empty() && !write_json_file(opt.json, result)) return 1;
  if (!opt.out.empty()) {
    nlohmann::json figures = nlohmann::json::array();
    auto curve = [](const std::vector<double>& x, const std::vector<double>& y,
                    const std::string& label, const std::string& style = "line") {
      nlohmann::json yy = nlohmann::json::array();
      for (double v : y) yy.push_back(std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr));
      return nlohmann::json{{"x", x}, {"y", yy}, {"label", label}, {"style", style}};
    };
    if (speeds.size() > 1) {
      std::vector<double> c4, cr, ds4, ss4, dsr, ssr;
      for (size_t i = 0; i < speeds.size(); ++i) {
        c4.push_back(all["four_bar"][i].criterion);
        cr.push_back(all["revolute"][i].criterion);
        ds4.push_back(all["four_bar"][i].durations[0]);
        ss4.push_back(all["four_bar"][i].durations[1]);
        dsr.push_back(all["revolute"][i].durations[0]);
        ssr.push_back(all["revolute"][i].durations[1]);
      }
      figures.push_back(
          {{"id", "fig06_criterion_speed"},
           {"kind", "curves"},
           {"title", "Optimal criterion C_W against speed (no toe sub-phase)"},
           {"xlabel", "speed (km/h)"},
           {"panels",
            {{{"ylabel", "C_W (N^2 m s)"},
              {"series", {curve(speeds, c4, "four-bar knee", "dashed"), curve(speeds, cr, "revolute knee")}},
              {"markers", {{{"x", 2.2}, {"y", 1350.0}, {"label", "paper, four-bar, 2.2 km/h"}}}}}}}});
      figures.push_back(
          {{"id", "fig10_phase_durations"},
           {"kind", "curves"},
           {"title", "Phase durations against speed"},
           {"xlabel", "speed (km/h)"},
           {"panels",
            {{{"ylabel", "double support (s)"},
              {"series", {curve(speeds, ds4, "four-bar", "dashed"), curve(speeds, dsr, "revolute")}}},
             {{"ylabel", "flat foot (s)"},
              {"series", {curve(speeds, ss4, "four-bar", "dashed"), curve(speeds, ssr, "revolute")}}}}}});
    }
    for (const auto& [knee, spec] : knees) {
      size_t i22 = 0;
      for (size_t i = 0; i < speeds.size(); ++i)
        if (std::abs(speeds[i] - 2.2) < 1e-9) i22 = i;
      const StepResult& r = all[knee][i22];
      if (r.ev.samples.empty()) continue;
      const LoadedModel m = load_model(data_file(spec));
      const Eigen::VectorXd p = m.defaults();
      nlohmann::json poses = nlohmann::json::array();
      for (size_t k = 0; k < r.ev.samples.size(); k += 3) {
        std::ostringstream lab;
        lab << std::fixed << std::setprecision(2) << "t = " << r.ev.samples[k].t << " s";
        poses.push_back(pose_json(m, r.ev.samples[k].q, p, lab.str()));
      }
      figures.push_back({{"id", "fig05_stick_" + knee},
                         {"kind", "poses"},
                         {"layout", "grid"},
                         {"title", "One step at 2.2 km/h, " + knee + " knee: C_W = " +
                                       std::to_string(static_cast<int>(std::round(r.criterion))) +
                                       " N^2 m s"},
                         {"poses", poses}});
      std::vector<double> t, zmp, fn, ft, u[6];
      for (const biped::GaitSample& g : r.ev.samples) {
        t.push_back(g.t);
        zmp.push_back(g.zmp);
        fn.push_back(g.ground[1] + g.ground[3]);
        ft.push_back(std::abs(g.ground[0]) / std::max(1e-9, g.ground[1]));
        for (int j = 0; j < 6; ++j) u[j].push_back(g.u[j]);
      }
      const biped::BipedKernels& bk = *kernels.at(knee);
      nlohmann::json useries = nlohmann::json::array();
      for (int j = 0; j < 6; ++j) useries.push_back(curve(t, u[j], bk.q_names()[bk.actuated()[j]]));
      const GaitConfig cfg;
      figures.push_back(
          {{"id", "step_" + knee + "_2.2"},
           {"kind", "curves"},
           {"title", "Step at 2.2 km/h, " + knee + " knee (double support to " +
                         std::to_string(r.ev.T_ds).substr(0, 5) + " s, then flat foot)"},
           {"xlabel", "t (s)"},
           {"panels",
            {{{"ylabel", "torque (N m)"}, {"series", useries}, {"legend", "outside"},
              {"hlines", {cfg.torque_max, -cfg.torque_max}}},
             {{"ylabel", "CoP x (m)"}, {"series", {curve(t, zmp, "centre of pressure")}},
              {"hlines", {0.0, bk.foot_length()}}},
             {{"ylabel", "normal force (N)"}, {"series", {curve(t, fn, "sum over the feet")}},
              {"hlines", {0.0}}},
             {{"ylabel", "|fx| / fy, foot 1"}, {"series", {curve(t, ft, "foot 1")}},
              {"hlines", {friction}}}}}});
    }
    for (const nlohmann::json& f : biped::closed_loop_figures(loops)) figures.push_back(f);
    if (!write_figures(opt.out, "four-bar-biped",
                       "Aoustin & Hamon, Human like trajectory generation for a biped robot with "
                       "a four-bar linkage for the knees (2013)",
                       figures, opt.plots))
      return 1;
  }
  return 0;
}

}  // namespace sinew
