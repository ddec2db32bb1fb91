// Speed of the quail-leg model (specs/quail_leg.yaml) from spec to paper reproduction:
//   BM_CompileQuail       derivation + code generation (compile_spec + emit_model)
//   BM_Kernel/<name>      one call of each kernel of the linked generated model
//   BM_EvaluateAll        all kernels at once through the shared-subexpression entry point
//   BM_EquilibriumSolve   one solve_equilibrium, target < 20 us (Powell hybrid, the default)
//   BM_EquilibriumSolveNewton          the same solve by damped Newton
//   BM_EquilibriumKernels[Newton]      the kernel calls that solve makes, and nothing else:
//                         the solve's overhead is its time over this one (target: the solve
//                         within 3x its kernels)
//   BM_ReproduceBirdLeg   the whole `sinew reproduce bird-leg` analyses, target < 1 s
// Every evaluation is at the measured configuration (the spec's reference_q, paper sec 2.4).
// Results and the command that produced them: bench/README.md.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "bench/quiet_streams.h"
#include "compiler/codegen/emit_cpp.h"
#include "compiler/pipeline.h"
#include "examples/common/loaded_model.h"
#include "examples/reproduce.h"
#include "generated/registry.h"
#include "runtime/analysis/equilibrium.h"

namespace {

const std::string kSpec = std::string(SINEW_SOURCE_DIR) + "/specs/quail_leg.yaml";

const sinew_model_info& quail_info() {
  static const sinew_model_info* info = sinew::linked_model("quail_leg");
  if (!info) throw std::runtime_error("quail_leg is not linked into this program");
  return *info;
}

// The spec's mechanism (for the measured q and the cable meta) on the linked kernels.
const sinew::LoadedModel& quail() {
  static const sinew::LoadedModel m = sinew::load_model(kSpec, /*prefer_linked=*/true);
  return m;
}

Eigen::VectorXd measured_q() {
  const std::vector<double>& q = quail().mech->reference_q;
  return Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
}

void BM_CompileQuail(benchmark::State& state) {
  for (auto _ : state) {
    const sinew::CompiledSpec c = sinew::compile_spec(kSpec);
    sinew::GeneratedFiles files = sinew::emit_model(c.kernels);
    benchmark::DoNotOptimize(files.source.data());
  }
}

// The kernel through its function pointer, as an embedded caller would use it.
void BM_Kernel(benchmark::State& state, int k) {
  const sinew_model_info& info = quail_info();
  const Eigen::VectorXd q = measured_q();
  const std::vector<double> qd(info.nq, 0.0);
  const sinew_kernel_info& kernel = info.kernels[k];
  std::vector<double> out(static_cast<size_t>(kernel.rows) * kernel.cols);
  for (auto _ : state) {
    kernel.fn(q.data(), qd.data(), info.p_defaults, out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
}

void BM_EvaluateAll(benchmark::State& state) {
  const sinew_model_info& info = quail_info();
  const Eigen::VectorXd q = measured_q();
  const std::vector<double> qd(info.nq, 0.0);
  std::vector<std::vector<double>> out(info.nkernels);
  std::vector<double*> outs(info.nkernels);
  for (int k = 0; k < info.nkernels; ++k) {
    out[k].resize(static_cast<size_t>(info.kernels[k].rows) * info.kernels[k].cols);
    outs[k] = out[k].data();
  }
  for (auto _ : state) {
    info.evaluate_all(q.data(), qd.data(), info.p_defaults, outs.data());
    benchmark::DoNotOptimize(outs.data());
    benchmark::ClobberMemory();
  }
}

// The inextensible cable held at its length at the measured q, solved from the measured q
// with an initial tension guess F0 = 0.5 N: a start near the answer, as continuation sweeps
// make it.
// Counts the kernel calls of a solve: forwards to the linked model.
class CountingModel : public sinew::ForwardingKernelModel {
 public:
  explicit CountingModel(const sinew::KernelModel& m)
      : ForwardingKernelModel(m), calls(static_cast<size_t>(m.nkernels()), 0) {}
  void eval(int k, const double* q, const double* qd, const double* p,
            double* out) const override {
    ++calls[static_cast<size_t>(k)];
    inner().eval(k, q, qd, p, out);
  }

  mutable std::vector<int> calls;  // per kernel
};

sinew::EquilibriumInput solve_input() {
  const sinew::LoadedModel& m = quail();
  sinew::EquilibriumInput in;
  in.p = m.defaults();
  in.q0 = measured_q();
  in.target_lengths = m.statics->cable_lengths(in.q0, in.p);
  in.F0 = Eigen::VectorXd::Constant(1, 0.5);
  return in;
}

sinew::EquilibriumOptions solve_options(sinew::NonlinearMethod method) {
  sinew::EquilibriumOptions opt;
  opt.solver.method = method;
  return opt;
}

void BM_EquilibriumSolveMethod(benchmark::State& state, sinew::NonlinearMethod method) {
  const sinew::LoadedModel& m = quail();
  const sinew::EquilibriumInput in = solve_input();
  const sinew::EquilibriumOptions opt = solve_options(method);
  int iterations = 0;
  for (auto _ : state) {
    sinew::EquilibriumResult r = sinew::solve_equilibrium(*m.statics, in, opt);
    if (!r.converged) {
      state.SkipWithError(("equilibrium did not converge: " + r.message).c_str());
      break;
    }
    iterations = r.iterations;
    benchmark::DoNotOptimize(r.q.data());
  }
  state.counters["solver_iterations"] = iterations;
}

// Every kernel call one solve_equilibrium makes (counted once through CountingModel, with
// their arguments at the measured state), replayed through the function pointers.
void BM_EquilibriumKernels(benchmark::State& state, sinew::NonlinearMethod method) {
  const sinew::LoadedModel& m = quail();
  const CountingModel counting(*m.kernels);
  const sinew::StaticModel statics(counting, m.statics->info());
  const sinew::EquilibriumResult r =
      sinew::solve_equilibrium(statics, solve_input(), solve_options(method));
  if (!r.converged) {
    state.SkipWithError(("equilibrium did not converge: " + r.message).c_str());
    return;
  }
  const sinew_model_info& info = quail_info();
  const Eigen::VectorXd q = measured_q();
  const Eigen::VectorXd p = r.p;
  size_t largest = 0;
  int calls = 0;
  for (int k = 0; k < info.nkernels; ++k) {
    largest = std::max(largest, static_cast<size_t>(info.kernels[k].rows) * info.kernels[k].cols);
    calls += counting.calls[static_cast<size_t>(k)];
  }
  std::vector<double> out(largest);
  for (auto _ : state) {
    for (int k = 0; k < info.nkernels; ++k)
      for (int c = 0; c < counting.calls[static_cast<size_t>(k)]; ++c) {
        info.kernels[k].fn(q.data(), nullptr, p.data(), out.data());
        benchmark::ClobberMemory();
      }
  }
  state.counters["kernel_calls"] = calls;
}

void BM_ReproduceBirdLeg(benchmark::State& state) {
  int status = 0;
  {
    const sinew::bench::QuietStreams quiet;  // the tables and per-section progress lines
    for (auto _ : state)
      status = sinew::reproduce_bird_leg(sinew::ReproduceOptions{"", "", false});
  }
  if (status != 0) state.SkipWithError("reproduce_bird_leg returned a non-zero status");
}

}  // namespace

int main(int argc, char** argv) {
  // Registered here rather than with BENCHMARK() to list them in pipeline order, and to have
  // one BM_Kernel/<name> per kernel of the linked model, so a new kernel is measured too.
  // Wall time, as for the other compile benchmarks.
  benchmark::RegisterBenchmark("BM_CompileQuail", BM_CompileQuail)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  const sinew_model_info& info = quail_info();
  for (int k = 0; k < info.nkernels; ++k)
    benchmark::RegisterBenchmark((std::string("BM_Kernel/") + info.kernels[k].name).c_str(),
                                 BM_Kernel, k);
  benchmark::RegisterBenchmark("BM_EvaluateAll", BM_EvaluateAll);
  using sinew::NonlinearMethod;
  benchmark::RegisterBenchmark("BM_EquilibriumSolve", BM_EquilibriumSolveMethod,
                               NonlinearMethod::Auto)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_EquilibriumKernels", BM_EquilibriumKernels,
                               NonlinearMethod::Auto)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_EquilibriumSolveNewton", BM_EquilibriumSolveMethod,
                               NonlinearMethod::DampedNewton)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_EquilibriumKernelsNewton", BM_EquilibriumKernels,
                               NonlinearMethod::DampedNewton)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("BM_ReproduceBirdLeg", BM_ReproduceBirdLeg)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
