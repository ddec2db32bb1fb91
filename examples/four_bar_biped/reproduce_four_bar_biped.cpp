// `sinew reproduce four-bar-biped`: optimal cyclic steps of the biped with crossed four-bar
// knees and of its revolute-knee twin (Aoustin & Hamon 2013, sections 4-5), by the parametric
// optimisation of gait_problem.h solved with SLSQP on exact derivatives. The step has a double
// support, a toe impact and a flat-foot single support ended by a heel impact; the paper's
// underactuated toe-rotation sub-phase is not in it yet (docs/four_bar_biped.md).
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <map>
#include <mutex>
#include <cmath>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "compiler/program_files.h"
#include "examples/common/loaded_model.h"
#include "examples/common/report_files.h"
#include "examples/four_bar_biped/gait_problem.h"
#include "examples/four_bar_biped/ipopt_solve.h"
#include "examples/four_bar_biped/parametrisation.h"
#include "examples/reproduce.h"
#include "runtime/parallel_for.h"

namespace sinew {

namespace {

using biped::GaitConfig;
using biped::GaitEvaluation;
using biped::GaitProblem;

constexpr double kDeg = 180 / M_PI;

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

StepResult optimise(const biped::BipedKernels& b, double kmh, double friction) {
  GaitConfig cfg;
  cfg.speed = kmh / 3.6;
  cfg.friction = friction;
  const GaitProblem prob(b, cfg);
  StepResult r;
  r.speed_kmh = kmh;
  if (std::getenv("DEVQUICK")) {
    const GaitEvaluation e0 = prob.evaluate(prob.heuristic_start(0.25 + 0.05 * kmh), false, true);
    std::cerr << "start C_W " << e0.criterion << "\n";
    for (const auto& smp : e0.samples) std::cerr << smp.t << " ph " << smp.phase << " u " << smp.u.transpose() << " | q " << smp.q.transpose() << " | F " << smp.ground.transpose() << "\n";
    for (const auto& im : e0.impacts) std::cerr << im.what << " qd- " << im.qd_minus.transpose() << "\n qd+ " << im.qd_plus.transpose() << "\n";
    for (int i = 0; i < e0.in.size(); ++i) if (e0.in[i] > 1) std::cerr << e0.in_names[i] << " " << e0.in[i] << "\n";
  }
  if (std::getenv("DEVFD")) {
    Eigen::VectorXd P = prob.heuristic_start(0.25 + 0.05 * kmh);
    const GaitEvaluation e = prob.evaluate(P, true);
    for (int j = 0; j < P.size(); ++j) {
      Eigen::VectorXd a = P, c = P;
      a[j] += 1e-6; c[j] -= 1e-6;
      const GaitEvaluation ea = prob.evaluate(a, false), ec = prob.evaluate(c, false);
      Eigen::VectorXd fin = (ea.in - ec.in) / 2e-6, feq = (ea.eq - ec.eq) / 2e-6;
      Eigen::Index rr;
      const double err = (fin - e.Jin.col(j)).cwiseAbs().maxCoeff(&rr);
      std::cerr << "col " << j << " grad " << e.grad[j] << " fd " << (ea.criterion - ec.criterion) / 2e-6
                << " eq err " << (feq - e.Jeq.col(j)).cwiseAbs().maxCoeff() << " in err " << err
                << " at row " << rr << " (" << fin[rr] << ")\n";
    }
  }
  const biped::IpoptResult res = biped::solve_ipopt(prob.nlp(), prob.heuristic_start(0.25 + 0.05 * kmh));
  r.success = res.success;
  r.status = res.status;
  r.iterations = res.iterations;
  r.evaluations = res.evaluations;
  r.violation = res.constraint_violation;
  r.P = res.x;
  try {
    r.ev = prob.evaluate(res.x, false, true);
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
  std::vector<double> speeds;
  if (opt.quick || std::getenv("DEVQUICK"))
    speeds = {2.2};
  else
    for (int i = 0; i <= 12; ++i) speeds.push_back(1.0 + 0.25 * i);
  const double friction = GaitConfig().friction;
  nlohmann::json result = {{"paper", "four-bar-biped"},
                           {"speeds", speeds},
                           {"friction", friction},
                           {"toe_phase", false},
                           {"paper_criterion_2_2", 1350.0}};
  std::map<std::string, std::vector<StepResult>> all;
  std::mutex print;
  for (const auto& [knee, spec] : knees) {
    const biped::BipedKernels b(data_file(spec));
    std::vector<StepResult> res(speeds.size());
    parallel_for(speeds.size(), 2, [&](size_t i) {
      res[i] = optimise(b, speeds[i], friction);
      std::lock_guard<std::mutex> lock(print);
      std::cerr << knee << " " << speeds[i] << " km/h: C_W " << res[i].criterion << ", "
                << res[i].status << "\n";
    });
    nlohmann::json k = {{"spec", spec}};
    nlohmann::json cw = nlohmann::json::array(), fa = nlohmann::json::array(),
                   sh = nlohmann::json::array(), du = nlohmann::json::array(),
                   st = nlohmann::json::array(), ok = nlohmann::json::array(),
                   it = nlohmann::json::array(), vi = nlohmann::json::array(),
                   dl = nlohmann::json::array();
    for (const StepResult& r : res) {
      cw.push_back(r.criterion);
      fa.push_back(r.foot_angle_end);
      sh.push_back({r.share[0], r.share[1], r.share[2]});
      du.push_back({r.durations[0], r.durations[1], r.durations[2]});
      st.push_back(r.status);
      ok.push_back(r.success);
      it.push_back(r.evaluations);
      vi.push_back(r.violation);
      dl.push_back(r.ev.d);
    }
    k["C_W"] = cw;
    k["foot_angle_end"] = fa;
    k["phase_share"] = sh;
    k["phase_durations"] = du;
    k["status"] = st;
    k["converged"] = ok;
    k["evaluations"] = it;
    k["constraint_violation"] = vi;
    k["step_length"] = dl;
    result[knee] = k;
    if (!opt.out.empty()) {
      std::filesystem::create_directories(opt.out);
      for (const StepResult& r : res)
        if (std::abs(r.speed_kmh - 2.2) < 1e-9) write_csv(opt.out + "/gait_" + knee + "_2.2.csv", b, r);
    }
    all[knee] = std::move(res);
  }
  // the lowest speed above which the four-bar criterion stays below the revolute one
  nlohmann::json crossover = nullptr;
  for (size_t i = 0; i + 1 < speeds.size(); ++i) {
    const double a0 = all["four_bar"][i].criterion - all["revolute"][i].criterion;
    const double a1 = all["four_bar"][i + 1].criterion - all["revolute"][i + 1].criterion;
    if (std::isfinite(a0) && std::isfinite(a1) && a0 > 0 && a1 <= 0)
      crossover = speeds[i] + (speeds[i + 1] - speeds[i]) * a0 / (a0 - a1);
  }
  result["crossover_speed"] = crossover;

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
  return 0;
}

}  // namespace sinew
