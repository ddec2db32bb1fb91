// Speed of the compensating-mass biped of Vukobratovic & Frank, Appendix I
// (specs/compensating_mass_biped.yaml, examples/vukobratovic/gait.h):
//   BM_FindOrbit          one repeatable half-step: find_orbit at (T, alpha_m) = (0.8 s,
//                         0.2 rad) from the forcing guess (Newton on x0, flows with
//                         sensitivities)
//   BM_HalfStepFlow/0|1   one flow of the half-step, without (0) and with (1) sensitivities
//   BM_Measure            what a found gait requires, sampled at 61 points (the diagram's)
//   BM_OperatingDiagram/n the n x n operating diagram with the options of `sinew reproduce
//                         vukobratovic` (T in [0.4, 1.2] s, alpha_m in [0.05, 1] rad, both
//                         threads); target for n = 50: under 10 s wall
// Results and the command that produced them: bench/README.md.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "examples/vukobratovic/gait.h"

namespace {

using namespace sinew;
using namespace sinew::vukobratovic;

const Biped& biped() {
  static const Biped b(biped_spec_path());
  return b;
}

constexpr double kT = 0.8, kAlpha = 0.2;

std::vector<double> linspace(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

void BM_FindOrbit(benchmark::State& state) {
  const Biped& b = biped();
  const VectorField field = b.half_step(kT, kAlpha);
  const Eigen::VectorXd guess = forcing_guess(b, kT, kAlpha);
  int iterations = 0;
  for (auto _ : state) {
    const Orbit o = find_orbit(field, 0, kT, Biped::mirror(), guess, diagram_options());
    if (!o.converged) throw std::runtime_error("BM_FindOrbit: " + o.message);
    iterations = o.iterations;
    benchmark::DoNotOptimize(o.x0.data());
  }
  state.counters["newton_iterations"] = iterations;
}

void BM_HalfStepFlow(benchmark::State& state) {
  const Biped& b = biped();
  const VectorField field = b.half_step(kT, kAlpha);
  const Orbit o =
      find_orbit(field, 0, kT, Biped::mirror(), forcing_guess(b, kT, kAlpha), diagram_options());
  const bool sens = state.range(0) != 0;
  long steps = 0;
  for (auto _ : state) {
    const Flow f = integrate_flow(field, 0, kT, o.x0, sens, diagram_options().flow);
    steps = f.steps;
    benchmark::DoNotOptimize(f.x.data());
  }
  state.counters["cvode_steps"] = static_cast<double>(steps);
}

void BM_Measure(benchmark::State& state) {
  const Biped& b = biped();
  const Orbit o = find_orbit(b.half_step(kT, kAlpha), 0, kT, Biped::mirror(),
                             forcing_guess(b, kT, kAlpha), diagram_options());
  for (auto _ : state) {
    const GaitMeasures g = measure(b, kT, kAlpha, o.x0, 61, diagram_options().flow);
    benchmark::DoNotOptimize(g.friction);
  }
}

void BM_OperatingDiagram(benchmark::State& state) {
  const Biped& b = biped();
  const int n = static_cast<int>(state.range(0));
  const std::vector<double> Ts = linspace(0.4, 1.2, n), As = linspace(0.05, 1.0, n);
  int converged = 0;
  std::vector<int> histogram(4, 0);  // points with 0, 1, 2, more Newton iterations
  for (auto _ : state) {
    const Diagram d = operating_diagram(b, Ts, As, 0, diagram_options());
    converged = d.converged;
    histogram.assign(4, 0);
    for (const auto& row : d.at)
      for (const DiagramPoint& p : row) ++histogram[std::min(p.iterations, 3)];
  }
  state.counters["converged"] = converged;
  for (int k = 0; k < 4; ++k)
    state.counters["newton" + std::to_string(k) + (k == 3 ? "+" : "")] = histogram[k];
  state.counters["points"] = n * n;
}

}  // namespace

BENCHMARK(BM_FindOrbit)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HalfStepFlow)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Measure)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_OperatingDiagram)->Arg(10)->Arg(50)->Unit(benchmark::kMillisecond)
    ->Iterations(1)->UseRealTime()->MeasureProcessCPUTime();

BENCHMARK_MAIN();
