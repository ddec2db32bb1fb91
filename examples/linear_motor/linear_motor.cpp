// sinew reproduce linear-motor: the attachment-point design of Chevallereau, Wenger, Aoustin
// et al. (2021) for the eight three-motor architectures, from specs/human_leg_motors.yaml
// (lever arms and their parameter derivatives: generated kernels) and the desired motions D
// of examples/linear_motor/motions.h (joint torques from Sinew's inverse dynamics of
// specs/human_leg.yaml). Prints the appendix-8.3-style table and writes JSON and figures;
// then the same for the four-motor sets of actuation redundancy (redundancy.h).
#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "examples/common/report_files.h"
#include "examples/linear_motor/biarticular_heuristic.h"
#include "examples/linear_motor/certificate.h"
#include "examples/linear_motor/design.h"
#include "examples/linear_motor/motions.h"
#include "examples/linear_motor/paper_heuristic.h"
#include "examples/linear_motor/redundancy.h"
#include "examples/reproduce.h"
#include "generated/registry.h"
#include "runtime/parallel_for.h"

namespace sinew {
namespace {

using linear_motor::Architecture;
using linear_motor::DesignResult;
using linear_motor::DesignSample;
using linear_motor::LegDesigner;
using linear_motor::RedundantResult;

constexpr double kDeg = 180.0 / M_PI;

// The paper's appendix 8.3: C1 (N) and C2 (1e5 N^2 s) of its eight optimal designs.
struct PaperDesign {
  double c1, c2;
};
const PaperDesign kPaper[8] = {{922.9, 4.61}, {922.9, 3.72}, {722.6, 4.9},  {922.9, 4.4},
                               {485, 3.79},   {922.9, 4.59}, {922.9, 3.53}, {922.9, 4.18}};

std::string format_params(const linear_motor::MotorDesign& m) {
  std::ostringstream s;
  s << std::fixed;
  for (size_t i = 0; i < m.names.size(); ++i) {
    const bool angle = m.names[i][0] == 'q';
    s << (i ? ", " : "") << m.names[i] << " = " << std::setprecision(angle ? 1 : 3)
      << (angle ? m.values[i] * kDeg : m.values[i]) << (angle ? " deg" : " m");
  }
  return s.str();
}

nlohmann::json series(const std::vector<double>& x, const std::vector<double>& y,
                      const std::string& label, const std::string& style = "line") {
  return {{"x", x}, {"y", y}, {"label", label}, {"style", style}};
}

// Actuation redundancy (examples/linear_motor/redundancy.h): every four-motor set, its
// attachments optimised for each force distribution from the three-motor designs, the
// minimax run also from the least-squares optimum; evaluated on all of D.
struct RedundantRun {
  std::vector<RedundantResult> results;  // per set: least squares, then minimax
  std::vector<double> minimax_c1_of_ls;  // the least-squares design's C1 with minimax forces
  int best = -1;                         // smallest C1
  double seconds = 0;
};

RedundantRun design_redundant(const LegDesigner& fast, const LegDesigner& full,
                              const std::vector<DesignResult>& three) {
  using linear_motor::Distribution;
  const auto t0 = std::chrono::steady_clock::now();
  const linear_motor::RedundantDesigner red_fast(fast), red_full(full);
  RedundantRun run;
  const auto sets = linear_motor::redundant_architectures();
  // per set: least squares, then minimax (slots 2i, 2i + 1); the sets run in parallel
  run.results.resize(2 * sets.size());
  run.minimax_c1_of_ls.assign(2 * sets.size(), 0.0);
  std::mutex log;
  parallel_for(sets.size(), 0, [&](size_t i) {
    const auto& a = sets[i];
    {
      std::lock_guard<std::mutex> lock(log);
      std::cerr << "sinew: linear-motor: four motors R" << a.number << " (" << a.label() << ")\n";
    }
    const RedundantResult ls = red_fast.optimise(a, Distribution::kLeastSquares, three);
    std::vector<Eigen::VectorXd> extra;
    if (!ls.motors.empty()) extra.push_back(red_fast.params(ls));
    const RedundantResult mm = red_fast.optimise(a, Distribution::kMinimax, three, extra);
    size_t slot = 2 * i;
    for (const RedundantResult& r : {ls, mm}) {
      if (r.motors.empty()) {
        run.results[slot++] = r;
        continue;
      }
      const Eigen::VectorXd p = red_fast.params(r);
      RedundantResult e = red_full.evaluate(a, p, r.distribution);
      e.start_c1 = r.start_c1;  // on the optimiser's samples
      e.start_c2 = r.start_c2;
      e.start_from = r.start_from;
      e.converged = r.converged;
      e.message = r.message;
      e.starts = r.starts;
      e.evaluations = r.evaluations;
      run.minimax_c1_of_ls[slot] = red_full.evaluate(a, p, Distribution::kMinimax).c1;
      run.results[slot++] = e;
    }
  });
  for (size_t i = 0; i < run.results.size(); ++i)
    if (!run.results[i].motors.empty() &&
        (run.best < 0 || run.results[i].c1 < run.results[static_cast<size_t>(run.best)].c1))
      run.best = static_cast<int>(i);
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

void print_redundant(const RedundantRun& run, const DesignResult& best3) {
  std::cout << "\nActuation redundancy (the paper's section 7): four motors, forces split by least "
               "squares (LS: min sum F^2 at each instant) or minimax (MM: min max |F|), "
               "attachments optimised for each\n\n"
            << std::left << std::setw(6) << "arch" << std::setw(5) << "F" << std::setw(7) << "motor"
            << std::setw(58) << "parameters" << std::right << std::setw(9) << "C1 N"
            << std::setw(12) << "C2 1e5N2s" << std::setw(12) << "max v m/s"
            << "\n";
  for (size_t k = 0; k < run.results.size(); ++k) {
    const RedundantResult& r = run.results[k];
    const std::string arch = "R" + std::to_string(r.arch.number);
    const std::string dist = r.distribution == linear_motor::Distribution::kMinimax ? "MM" : "LS";
    if (r.motors.empty()) {
      std::cout << std::left << std::setw(6) << arch << std::setw(5) << dist
                << "no design: " << r.message << "\n";
      continue;
    }
    for (const auto& m : r.motors)
      std::cout << std::left << std::setw(6) << arch << std::setw(5) << dist << std::setw(7)
                << linear_motor::motor_name(m.motor) << std::setw(58) << format_params(m)
                << std::right << std::setprecision(1) << std::setw(9) << m.c1
                << std::setprecision(2) << std::setw(12) << m.c2 / 1e5 << std::setw(12)
                << m.max_speed << "\n";
    std::ostringstream note;
    note << std::fixed << std::setprecision(0) << "bound " << r.lower_bound << " N, "
         << r.above_bound() << "% above; from " << r.start_from;
    if (r.distribution == linear_motor::Distribution::kLeastSquares)
      note << "; MM forces: C1 " << run.minimax_c1_of_ls[k];
    if (!r.converged) note << "; NOT CONVERGED";
    std::cout << std::left << std::setw(6) << arch << std::setw(5) << dist << std::setw(7)
              << "total" << std::setw(58) << note.str() << std::right << std::setprecision(1)
              << std::setw(9) << r.c1 << std::setprecision(2) << std::setw(12) << r.c2 / 1e5
              << "\n";
  }
  if (run.best >= 0) {
    const RedundantResult& b = run.results[static_cast<size_t>(run.best)];
    std::cout << "\nbest four-motor design: R" << b.arch.number << " (" << b.arch.label() << "), "
              << linear_motor::distribution_name(b.distribution)
              << ", C1 = " << std::setprecision(1) << b.c1 << " N, C2 = " << std::setprecision(2)
              << b.c2 / 1e5 << "e5 N^2 s; best three-motor: " << best3.arch.number << " ("
              << best3.arch.label() << "), C1 = " << std::setprecision(1) << best3.c1 << " N ("
              << std::setprecision(0) << 100 * (b.c1 / best3.c1 - 1) << "%)\n";
  }
  std::cout << "design of the four-motor sets: " << std::setprecision(2) << run.seconds << " s\n";
}

nlohmann::json redundant_json(const RedundantRun& run, const DesignResult& best3) {
  nlohmann::json archs = nlohmann::json::array();
  for (size_t k = 0; k < run.results.size(); ++k) {
    const RedundantResult& r = run.results[k];
    nlohmann::json motors = nlohmann::json::array(), params = nlohmann::json::object(),
                   per_motor = nlohmann::json::array();
    for (int m : r.arch.motors) motors.push_back(linear_motor::motor_name(m));
    for (const auto& m : r.motors) {
      nlohmann::json pm = {{"motor", linear_motor::motor_name(m.motor)},
                           {"C1", m.c1},
                           {"C2", m.c2},
                           {"max_speed", m.max_speed}};
      for (size_t i = 0; i < m.names.size(); ++i) {
        params[m.names[i]] = m.values[i];
        pm["params"][m.names[i]] = m.values[i];
      }
      per_motor.push_back(pm);
    }
    const bool ok = !r.motors.empty();
    nlohmann::json a = {
        {"number", r.arch.number},
        {"motors", motors},
        {"distribution", linear_motor::distribution_name(r.distribution)},
        {"params", params},
        {"C1", ok ? nlohmann::json(r.c1) : nlohmann::json(nullptr)},
        {"C2", ok ? nlohmann::json(r.c2) : nlohmann::json(nullptr)},
        {"lower_bound", r.lower_bound},
        {"above_bound_percent", ok ? r.above_bound() : 0.0},
        {"start", {{"C1", r.start_c1}, {"C2", r.start_c2}, {"from_architecture", r.start_from}}},
        {"min_sigma3", r.min_rank_margin},
        {"converged", r.converged},
        {"message", r.message},
        {"per_motor", per_motor}};
    if (ok && r.distribution == linear_motor::Distribution::kLeastSquares)
      a["minimax_C1_same_design"] = run.minimax_c1_of_ls[k];
    archs.push_back(a);
  }
  nlohmann::json out = {{"architectures", archs}, {"seconds", run.seconds}};
  if (run.best >= 0) {
    const RedundantResult& b = run.results[static_cast<size_t>(run.best)];
    nlohmann::json bm = nlohmann::json::array();
    for (int m : b.arch.motors) bm.push_back(linear_motor::motor_name(m));
    out["best"] = {
        {"number", b.arch.number},
        {"motors", bm},
        {"distribution", linear_motor::distribution_name(b.distribution)},
        {"C1", b.c1},
        {"C2", b.c2},
        {"three_motor", {{"number", best3.arch.number}, {"C1", best3.c1}, {"C2", best3.c2}}},
        {"C1_change_percent", 100 * (b.c1 / best3.c1 - 1)}};
  }
  return out;
}

// the JSON key `certificate` as a table: per architecture C1, the paper's bound, the best
// bound (lone motors), the gap, and the global searches
void print_certificate(const nlohmann::json& c) {
  std::cout << "\nCertificate: lower bounds of C1 (paper: peak torque / 0.1 m per joint; lone "
               "motor: interval branch and bound over its attachment box) and global searches\n";
  for (const auto& b : c["lone_motor_bounds"])
    std::cout << "  " << std::left << std::setw(4) << b["motor"].get<std::string>() << " alone on the "
              << std::setw(6) << b["joint"].get<std::string>() << std::right << std::setprecision(1)
              << b["lower"].get<double>() << " N <= min <= " << b["upper"].get<double>() << " N ("
              << b["boxes"].get<long>() << " boxes" << (b["closed"].get<bool>() ? "" : ", gap left open")
              << ")\n";
  for (const auto& a : c["architectures"])
    for (const auto& b : a["bounds"]["pairs"])
      std::cout << "  " << std::left << std::setw(4) << b["motor"].get<std::string>() << " alone on the "
                << b["alone_on"].get<std::string>() << ", the " << b["shares"].get<std::string>()
                << " shared with " << b["with"].get<std::string>() << ": " << std::right
                << std::setprecision(1) << b["lower"].get<double>() << " N <= min <= "
                << b["upper"].get<double>() << " N (" << b["boxes"].get<long>() << " boxes"
                << (b["closed"].get<bool>() ? "" : ", gap left open") << ")\n";
  for (const auto& a : c["architectures"]) {
    if (a["C1"].is_null()) continue;
    std::cout << "  arch " << a["number"].get<int>() << ": best C1 " << std::setprecision(1)
              << a["C1"].get<double>() << " N (" << a["design_from"].get<std::string>()
              << "), paper bound " << a["bounds"]["paper"].get<double>()
              << " N, best bound " << a["bounds"]["best"].get<double>() << " N ("
              << a["gap_percent"].get<double>() << "% above)";
    for (const auto& s : a["searches"])
      std::cout << "; " << s["method"].get<std::string>() << " " << s["evaluations"].get<long>()
                << " evaluations + SLSQP: "
                << (s["C1"].is_null() ? std::string("none") : std::to_string(s["C1"].get<double>()));
    if (a.contains("agreement_percent") && !a["agreement_percent"].is_null())
      std::cout << std::setprecision(3) << "; agree within " << a["agreement_percent"].get<double>()
                << "% of mu C1 + C2";
    std::cout << "\n";
  }
  for (const auto& e : c["counter_examples"])
    std::cout << "  architecture 5 on " << e["description"].get<std::string>() << ": C1 "
              << std::setprecision(1) << e["C1"].get<double>() << " N, paper bound "
              << e["paper_bound"].get<double>() << " N ("
              << e["above_paper_bound_percent"].get<double>() << "% above), Mkh alone on the hip "
              << e["Mkh_hip_bound"].get<double>() << " N\n";
  std::cout << "certificate: " << std::setprecision(2) << c["seconds"].get<double>() << " s\n";
}

}  // namespace

int reproduce_linear_motor(const ReproduceOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  std::cerr << "sinew: linear-motor: desired motions and inverse dynamics...\n";
  const std::vector<linear_motor::Motion> motions = linear_motor::desired_motions();
  const std::vector<DesignSample> all = linear_motor::design_samples(motions);
  Eigen::Vector3d peak = Eigen::Vector3d::Zero();
  for (const DesignSample& s : all) peak = peak.cwiseMax(s.tau.cwiseAbs());
  // the optimiser works on a thinned D; the results are evaluated on all of it
  const std::vector<DesignSample> sub = linear_motor::thin_samples(all, 250);
  const sinew_model_info* info = linked_model("human_leg_motors");
  if (!info) {
    std::cerr << "sinew: human_leg_motors is not linked into this program\n";
    return 1;
  }
  const FunctionTableModel kernels(info, "linked");
  const LegDesigner fast(kernels, sub), full(kernels, all);

  std::mutex log;
  const std::vector<DesignResult> results =
      linear_motor::optimise_all(fast, full, [&](const Architecture& a) {
        std::lock_guard<std::mutex> lock(log);
        std::cerr << "sinew: linear-motor: architecture " << a.number << " (" << a.label()
                  << ")\n";
      });
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // lower bounds per lone motor, global searches where a result stays above its bound, and
  // architecture 5 on changed D (certificate.h); --quick leaves them out (about 30 s)
  nlohmann::json certificate = {{"skipped", "--quick"}};
  if (!opt.quick) {
    std::cerr << "sinew: linear-motor: certificate (bounds, global searches)...\n";
    certificate = linear_motor::certify(fast, full, results);
    std::cerr << "sinew: linear-motor: counter-examples (architecture 5 on changed D)...\n";
    certificate["counter_examples"] = linear_motor::counter_examples(kernels, motions);
  }

  int best = -1;
  for (size_t i = 0; i < results.size(); ++i)
    if (!results[i].motors.empty() &&
        (best < 0 || results[i].c1 < results[static_cast<size_t>(best)].c1 - 1e-9 ||
         (std::abs(results[i].c1 - results[static_cast<size_t>(best)].c1) < 1e-9 &&
          results[i].c2 < results[static_cast<size_t>(best)].c2)))
      best = static_cast<int>(i);

  std::cout << "Chevallereau, Wenger, Aoustin et al., Leg design with linear actuation (2021):\n"
            << "eight architectures, attachments optimised over D (mu C1 + C2, mu = 30000)\n\n"
            << std::fixed << std::setprecision(1) << "peak joint torques over D: ankle " << peak[0]
            << " N m, knee " << peak[1] << " N m, hip " << peak[2] << " N m (paper: 92, 64, 47)\n"
            << "D: " << all.size() << " samples (" << sub.size() << " in the optimisation)\n\n";
  std::cout << std::left << std::setw(6) << "arch" << std::setw(7) << "motor" << std::setw(58)
            << "parameters" << std::right << std::setw(9) << "C1 N" << std::setw(12) << "C2 1e5N2s"
            << std::setw(12) << "max v m/s"
            << "\n";
  for (const DesignResult& r : results) {
    if (r.motors.empty()) {
      std::cout << std::left << std::setw(6) << r.arch.number << "no design: " << r.message << "\n";
      continue;
    }
    for (const auto& m : r.motors)
      std::cout << std::left << std::setw(6) << r.arch.number << std::setw(7)
                << linear_motor::motor_name(m.motor) << std::setw(58) << format_params(m)
                << std::right << std::setprecision(1) << std::setw(9) << m.c1
                << std::setprecision(2) << std::setw(12) << m.c2 / 1e5 << std::setw(12)
                << m.max_speed << "\n";
    std::cout << std::left << std::setw(6) << r.arch.number << std::setw(7) << "total"
              << std::setw(58)
              << ("bound " + std::to_string(static_cast<int>(std::lround(r.lower_bound))) + " N, " +
                  std::to_string(static_cast<int>(std::lround(r.above_bound()))) +
                  "% above; paper C1 " +
                  std::to_string(static_cast<int>(std::lround(kPaper[r.arch.number - 1].c1))) +
                  (r.converged ? "" : "; NOT CONVERGED"))
              << std::right << std::setprecision(1) << std::setw(9) << r.c1 << std::setprecision(2)
              << std::setw(12) << r.c2 / 1e5 << "\n";
  }
  if (best >= 0)
    std::cout << "\nbest architecture: " << results[static_cast<size_t>(best)].arch.number << " ("
              << results[static_cast<size_t>(best)].arch.label()
              << "), C1 = " << std::setprecision(1) << results[static_cast<size_t>(best)].c1
              << " N (paper: 5, Ma, Mak, Mkh, 485 N)\n";
  std::cout << "design of all eight: " << std::setprecision(2) << seconds << " s\n";
  if (!opt.quick) print_certificate(certificate);
  // the paper's bi-articular heuristic (sec 5.3, Table 3) for architecture 3 on all of D
  const linear_motor::BiarticularHeuristic bi = linear_motor::biarticular_heuristic(full);
  if (!bi.failure.empty())
    std::cerr << "sinew: linear-motor: the bi-articular heuristic (sec 5.3) failed: " << bi.failure
              << "\n";
  else
    std::cout << "\nBi-articular heuristic (the paper's sec 5.3, Table 3) for architecture 3 on D: "
               "q_B = "
            << std::setprecision(1) << bi.qB * kDeg << " deg (knee force " << bi.knee_force
            << " N), r_ak ~ " << std::showpos << bi.ratio << std::noshowpos << " at q_a = "
            << bi.qa_peak * kDeg << " deg, q_A = " << bi.qA * kDeg << " deg\n";
  for (const auto& m : bi.result.motors)
    std::cout << std::left << std::setw(6) << "3H" << std::setw(7)
              << linear_motor::motor_name(m.motor) << std::setw(58) << format_params(m)
              << std::right << std::setprecision(1) << std::setw(9) << m.c1
              << std::setprecision(2) << std::setw(12) << m.c2 / 1e5 << "\n";
  if (bi.failure.empty())
    std::cout << std::left << std::setw(6) << "3H" << std::setw(7) << "total" << std::setw(58)
            << "paper heuristic: C1 776.1 N, C2 6.4e5 N^2 s" << std::right
            << std::setprecision(1) << std::setw(9) << bi.result.c1 << std::setprecision(2)
            << std::setw(12) << bi.result.c2 / 1e5 << "\n";

  RedundantRun redundant;
  if (best >= 0) {
    redundant = design_redundant(fast, full, results);
    print_redundant(redundant, results[static_cast<size_t>(best)]);
  }

  // JSON
  nlohmann::json archs = nlohmann::json::array();
  for (const DesignResult& r : results) {
    nlohmann::json motors = nlohmann::json::array(), params = nlohmann::json::object(),
                   per_motor = nlohmann::json::array();
    for (int m : r.arch.motors) motors.push_back(linear_motor::motor_name(m));
    for (const auto& m : r.motors) {
      nlohmann::json pm = {{"motor", linear_motor::motor_name(m.motor)},
                           {"C1", m.c1},
                           {"C2", m.c2},
                           {"max_speed", m.max_speed}};
      for (size_t i = 0; i < m.names.size(); ++i) {
        params[m.names[i]] = m.values[i];
        pm["params"][m.names[i]] = m.values[i];
      }
      per_motor.push_back(pm);
    }
    archs.push_back(
        {{"number", r.arch.number},
         {"motors", motors},
         {"params", params},
         {"C1", r.motors.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.c1)},
         {"C2", r.motors.empty() ? nlohmann::json(nullptr) : nlohmann::json(r.c2)},
         {"lower_bound", r.lower_bound},
         {"above_bound_percent", r.motors.empty() ? 0.0 : r.above_bound()},
         {"heuristic", {{"C1", r.heuristic_c1}, {"C2", r.heuristic_c2}}},
         {"paper",
          {{"C1", kPaper[r.arch.number - 1].c1}, {"C2", kPaper[r.arch.number - 1].c2 * 1e5}}},
         {"converged", r.converged},
         {"message", r.message},
         {"per_motor", per_motor}});
  }
  nlohmann::json result = {
      {"paper", "linear-motor"},
      {"max_torque", {{"ankle", peak[0]}, {"knee", peak[1]}, {"hip", peak[2]}}},
      {"architectures", archs},
      {"heuristic", linear_motor::paper_heuristic_json()},
      {"certificate", certificate},
      {"seconds", seconds}};
  result["heuristic"]["table3"] = linear_motor::biarticular_heuristic_json(bi);
  if (best >= 0) {
    nlohmann::json bm = nlohmann::json::array();
    for (int m : results[static_cast<size_t>(best)].arch.motors)
      bm.push_back(linear_motor::motor_name(m));
    result["best"] = {{"number", results[static_cast<size_t>(best)].arch.number}, {"motors", bm}};
    result["redundant"] = redundant_json(redundant, results[static_cast<size_t>(best)]);
  }
  if (!opt.json.empty() && !write_json_file(opt.json, result)) return 1;

  if (!opt.out.empty() && best >= 0) {
    std::filesystem::create_directories(opt.out);
    nlohmann::json figures = nlohmann::json::array();
    figures.push_back(linear_motor::torque_figure(motions));
    // Figs 17 and 18: C1 per motor and C2 per architecture, with the lower bounds
    std::vector<double> xs, c1s[3], lbs, c2s, paper_c1, paper_c2;
    for (const DesignResult& r : results) {
      if (r.motors.empty()) continue;
      xs.push_back(r.arch.number);
      for (int i = 0; i < 3; ++i) c1s[i].push_back(r.motors[static_cast<size_t>(i)].c1);
      lbs.push_back(r.lower_bound);
      c2s.push_back(r.c2 / 1e5);
      paper_c1.push_back(kPaper[r.arch.number - 1].c1);
      paper_c2.push_back(kPaper[r.arch.number - 1].c2);
    }
    figures.push_back(
        {{"id", "fig17_max_force"},
         {"kind", "curves"},
         {"title", "Maximal force of each motor (C1) for the eight architectures"},
         {"xlabel", "architecture"},
         {"panels",
          {{{"ylabel", "max |F| (N)"},
            {"series",
             {series(xs, c1s[0], "motor 1", "points"), series(xs, c1s[1], "motor 2", "points"),
              series(xs, c1s[2], "motor 3", "points"), series(xs, lbs, "lower bound", "dashed"),
              series(xs, paper_c1, "paper C1", "points")}}}}}});
    figures.push_back(
        {{"id", "fig18_force_integral"},
         {"kind", "curves"},
         {"title", "Integral of the squared forces (C2)"},
         {"xlabel", "architecture"},
         {"panels",
          {{{"ylabel", "C2 (1e5 N^2 s)"},
            {"series",
             {series(xs, c2s, "Sinew", "points"), series(xs, paper_c2, "paper", "points")}}}}}});
    // Fig 8: the mono-articular design, F_M |J_jj(q_j)| against |Gamma_j| over D
    const DesignResult& mono = results[0];
    if (!mono.motors.empty()) {
      const Eigen::VectorXd p = full.params(mono);
      nlohmann::json panels = nlohmann::json::array();
      const char* joint[3] = {"ankle", "knee", "hip"};
      for (int j = 0; j < 3; ++j) {
        std::vector<double> qj, tj, qs, arm;
        for (const DesignSample& s : all) {
          qj.push_back(s.q[j] * kDeg);
          tj.push_back(std::abs(s.tau[j]));
        }
        double lo = *std::min_element(qj.begin(), qj.end()),
               hi = *std::max_element(qj.begin(), qj.end());
        const int id = kernels.require("motor_length_jacobian");
        Eigen::Matrix<double, 5, 3, Eigen::RowMajor> J;
        for (int k = 0; k <= 100; ++k) {
          Eigen::Vector3d q = Eigen::Vector3d::Zero();
          q[j] = (lo + (hi - lo) * k / 100.0) / kDeg;
          const std::vector<double> qd(3, 0.0);
          kernels.eval(id, q.data(), qd.data(), p.data(), J.data());
          qs.push_back(q[j] * kDeg);
          arm.push_back(mono.motors[static_cast<size_t>(j)].c1 *
                        std::abs(J(mono.arch.motors[static_cast<size_t>(j)], j)));
        }
        panels.push_back(
            {{"ylabel", std::string(joint[j]) + " (N m)"},
             {"series",
              {series(qj, tj, "|torque| over D", "points"), series(qs, arm, "F_M |J|")}}});
      }
      figures.push_back({{"id", "fig08_mono_design"},
                         {"kind", "curves"},
                         {"title", "Mono-articular design: F_M |J_jj(q_j)| and |torque| over D"},
                         {"xlabel", "joint angle (deg)"},
                         {"panels", panels}});
    }
    // Fig 19: the best design drawn on the leg (standing, q = 0): segments ankle -> knee ->
    // hip -> trunk, the motors between their attachment points
    {
      const DesignResult& b = results[static_cast<size_t>(best)];
      const Eigen::VectorXd p = full.params(b);
      const double q[3] = {0, 0, 0}, qd[3] = {0, 0, 0};
      Eigen::Matrix<double, 3, 2, Eigen::RowMajor> joints;
      Eigen::Matrix<double, 1, 2, Eigen::RowMajor> head;
      Eigen::Matrix<double, 5, 4, Eigen::RowMajor> ends;
      kernels.eval(kernels.require("joint_positions"), q, qd, p.data(), joints.data());
      kernels.eval(kernels.require("point_positions"), q, qd, p.data(), head.data());
      kernels.eval(kernels.require("motor_attachments"), q, qd, p.data(), ends.data());
      nlohmann::json lines = nlohmann::json::array(), motors = nlohmann::json::array(),
                     dots = nlohmann::json::array();
      // the trunk only as a 0.25 m stub towards the head, so the leg fills the figure
      const Eigen::Vector2d hip(joints(2, 0), joints(2, 1)), up(head(0, 0), head(0, 1));
      const Eigen::Vector2d stub = hip + 0.25 * (up - hip).normalized();
      for (int i = 0; i < 3; ++i) {
        const double x1 = i < 2 ? joints(i + 1, 0) : stub.x();
        const double y1 = i < 2 ? joints(i + 1, 1) : stub.y();
        lines.push_back({joints(i, 0), joints(i, 1), x1, y1});
        dots.push_back({joints(i, 0), joints(i, 1)});
      }
      std::string names;
      for (int m : b.arch.motors) {
        motors.push_back({ends(m, 0), ends(m, 1), ends(m, 2), ends(m, 3)});
        names += (names.empty() ? "" : ", ") + std::string(linear_motor::motor_name(m));
      }
      figures.push_back({{"id", "fig19_best_design"},
                         {"kind", "poses"},
                         {"layout", "overlay"},
                         {"ground", false},
                         {"title", "Best design (" + names + "), standing; motors as thin lines"},
                         {"poses",
                          {{{"label", "architecture " + std::to_string(best + 1)},
                            {"lines", lines},
                            {"joints", dots},
                            {"cable_segments", motors}}}}});
    }
    // Fig 20: forces along D, best design vs all mono-articular
    {
      const DesignResult& b = results[static_cast<size_t>(best)];
      const Eigen::MatrixXd Fb = full.forces(b.arch, full.params(b));
      const Eigen::MatrixXd Fm = full.forces(mono.arch, full.params(mono));
      std::vector<double> t;
      for (size_t i = 0; i < all.size(); ++i) t.push_back(static_cast<double>(i) * all[0].weight);
      nlohmann::json panels = nlohmann::json::array();
      for (int i = 0; i < 3; ++i) {
        std::vector<double> fb(Fb.rows()), fm(Fm.rows());
        for (Eigen::Index k = 0; k < Fb.rows(); ++k) fb[static_cast<size_t>(k)] = Fb(k, i);
        for (Eigen::Index k = 0; k < Fm.rows(); ++k) fm[static_cast<size_t>(k)] = Fm(k, i);
        panels.push_back(
            {{"ylabel", "F (N)"},
             {"series",
              {series(t, fb,
                      std::string("best: ") +
                          linear_motor::motor_name(b.arch.motors[static_cast<size_t>(i)])),
               series(t, fm,
                      std::string("mono: ") +
                          linear_motor::motor_name(mono.arch.motors[static_cast<size_t>(i)]),
                      "dashed")}}});
      }
      figures.push_back({{"id", "fig20_forces_along_D"},
                         {"kind", "curves"},
                         {"title", "Motor forces along D (walking stance, swing, squat)"},
                         {"xlabel", "time along D (s)"},
                         {"panels", panels}});
    }
    // forces along D: the best four-motor design against the best three-motor one
    if (redundant.best >= 0) {
      const RedundantResult& r = redundant.results[static_cast<size_t>(redundant.best)];
      const DesignResult& b = results[static_cast<size_t>(best)];
      const linear_motor::RedundantDesigner red_full(full);
      const Eigen::MatrixXd Fr = red_full.forces(r.arch, red_full.params(r), r.distribution);
      const Eigen::MatrixXd Fb = full.forces(b.arch, full.params(b));
      std::vector<double> t;
      for (size_t i = 0; i < all.size(); ++i) t.push_back(static_cast<double>(i) * all[0].weight);
      auto column = [](const Eigen::MatrixXd& F, Eigen::Index i) {
        return std::vector<double>(F.col(i).data(), F.col(i).data() + F.rows());
      };
      nlohmann::json panels = nlohmann::json::array();
      for (int i = 0; i < 4; ++i) {
        const int motor = r.arch.motors[static_cast<size_t>(i)];
        // json::array: a braced list of one json is a copy of it for clang (CWG 2137)
        nlohmann::json ss = nlohmann::json::array({series(
            t, column(Fr, i), std::string("four motors: ") + linear_motor::motor_name(motor))});
        for (int k = 0; k < 3; ++k)
          if (b.arch.motors[static_cast<size_t>(k)] == motor)
            ss.push_back(series(t, column(Fb, k),
                                std::string("three motors: ") + linear_motor::motor_name(motor),
                                "dashed"));
        panels.push_back({{"ylabel", std::string("F ") + linear_motor::motor_name(motor) + " (N)"},
                          {"series", ss}});
      }
      figures.push_back(
          {{"id", "fig_redundant_forces_along_D"},
           {"kind", "curves"},
           {"title", "Motor forces along D: best four-motor design (R" +
                         std::to_string(r.arch.number) + ", " +
                         linear_motor::distribution_name(r.distribution) +
                         ") vs best three-motor design (" + std::to_string(b.arch.number) + ")"},
           {"xlabel", "time along D (s)"},
           {"panels", panels}});
    }
    if (bi.failure.empty())
      for (const auto& f : linear_motor::biarticular_heuristic_figures(bi, full))
        figures.push_back(f);
    std::ofstream csv(opt.out + "/architectures.csv");
    csv << "architecture,motors,C1_N,C2_N2s,lower_bound_N,above_bound_percent,paper_C1_N\n";
    for (const DesignResult& r : results)
      if (!r.motors.empty())
        csv << r.arch.number << ",\"" << r.arch.label() << "\"," << r.c1 << ',' << r.c2 << ','
            << r.lower_bound << ',' << r.above_bound() << ',' << kPaper[r.arch.number - 1].c1
            << '\n';
    std::cerr << "sinew: wrote " << opt.out << "/architectures.csv\n";
    std::ofstream rcsv(opt.out + "/redundant.csv");
    rcsv << "set,motors,distribution,C1_N,C2_N2s,lower_bound_N,above_bound_percent\n";
    for (const RedundantResult& r : redundant.results)
      if (!r.motors.empty())
        rcsv << 'R' << r.arch.number << ",\"" << r.arch.label() << "\","
             << linear_motor::distribution_name(r.distribution) << ',' << r.c1 << ',' << r.c2 << ','
             << r.lower_bound << ',' << r.above_bound() << '\n';
    std::cerr << "sinew: wrote " << opt.out << "/redundant.csv\n";
    if (!write_figures(opt.out, "linear-motor",
                       "Chevallereau, Wenger, Aoustin et al., Leg design for biped locomotion "
                       "with mono-articular and bi-articular linear actuation (2021)",
                       figures, opt.plots))
      return 1;
  }
  bool all_ok = best >= 0 && bi.failure.empty();
  for (const DesignResult& r : results) all_ok = all_ok && !r.motors.empty();
  return all_ok ? 0 : 1;
}

}  // namespace sinew
