// Speed of the linear-motor leg design (examples/linear_motor, issue 4's benchmark):
//   BM_DesignArchitecture/<n>    one architecture (paper numbering), multi-start and, where
//                                its starts end far above the bound, the global screen; one
//                                thread (the paper: about 26 s per architecture in MATLAB)
//   BM_DesignEightArchitectures  all eight on parallel threads, judged on all of D, as
//                                `sinew reproduce linear-motor` does: target < 5 s
//   BM_ReproduceLinearMotor      the whole reproduction (D, eight architectures, the four-motor
//                                sets), no JSON, CSV or plots
// Results and the command that produced them: bench/README.md.
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <vector>

#include "bench/quiet_streams.h"
#include "examples/linear_motor/design.h"
#include "examples/linear_motor/motions.h"
#include "examples/reproduce.h"
#include "generated/registry.h"

namespace {

using sinew::linear_motor::DesignSample;
using sinew::linear_motor::LegDesigner;

const sinew::FunctionTableModel& leg() {
  static const sinew::FunctionTableModel m = [] {
    const sinew_model_info* info = sinew::linked_model("human_leg_motors");
    if (!info) throw std::runtime_error("human_leg_motors is not linked into this program");
    return sinew::FunctionTableModel(info, "linked");
  }();
  return m;
}

const std::vector<DesignSample>& all_of_d() {
  static const std::vector<DesignSample> all =
      sinew::linear_motor::design_samples(sinew::linear_motor::desired_motions());
  return all;
}

void BM_DesignArchitecture(benchmark::State& state) {
  const LegDesigner fast(leg(), sinew::linear_motor::thin_samples(all_of_d(), 250));
  const auto arch = sinew::linear_motor::architectures()[static_cast<size_t>(state.range(0) - 1)];
  double c1 = 0;
  for (auto _ : state) c1 = fast.optimise(arch).c1;
  state.counters["C1_N"] = c1;
}

void BM_DesignEightArchitectures(benchmark::State& state) {
  const LegDesigner fast(leg(), sinew::linear_motor::thin_samples(all_of_d(), 250));
  const LegDesigner full(leg(), all_of_d());
  double best = 0;
  for (auto _ : state) {
    best = 1e300;
    for (const auto& r : sinew::linear_motor::optimise_all(fast, full))
      if (!r.motors.empty() && r.c1 < best) best = r.c1;
  }
  state.counters["best_C1_N"] = best;
}

void BM_ReproduceLinearMotor(benchmark::State& state) {
  int status = 0;
  {
    const sinew::bench::QuietStreams quiet;  // the tables and progress lines
    for (auto _ : state)
      status = sinew::reproduce_linear_motor(sinew::ReproduceOptions{"", "", false});
  }
  if (status != 0) state.SkipWithError("reproduce_linear_motor returned a non-zero status");
}

}  // namespace

BENCHMARK(BM_DesignArchitecture)->DenseRange(1, 8)->Unit(benchmark::kMillisecond)->Iterations(1);
// wall time: the eight run on parallel threads
BENCHMARK(BM_DesignEightArchitectures)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);
BENCHMARK(BM_ReproduceLinearMotor)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_MAIN();
