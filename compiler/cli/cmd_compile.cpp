// sinew compile SPEC -o DIR: derive the kernels and write DIR/<model>/<model>.{h,cpp,json}
// (and with --mex the MEX gateway <model>_mex.cpp, compiler/codegen/emit_mex.h).
//
// Progress (docs/limits.md): with --progress, or when stderr is a terminal, every stage
// prints its name, elapsed time and the process's peak memory to stderr as it finishes, and
// a long stage says every few seconds that it is still running (on a terminal: one line,
// rewritten). The stages are those of compiler/pipeline.h and codegen/codegen.cpp, run here
// one by one: read + check, build, derive, lower (per kernel, then evaluate_all), emit.
// --max-memory bounds the resident memory: past it the compile stops with an error naming
// the stage (exit status 1).
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "compiler/cli/cli_util.h"
#include "compiler/cli/commands.h"
#include "compiler/codegen/codegen.h"
#include "compiler/codegen/emit_mex.h"
#include "compiler/codegen/pipeline.h"
#include "compiler/diagnostics.h"
#include "compiler/model/derive.h"
#include "compiler/pipeline.h"
#include "tools/embedded_check/embedded_check.h"

namespace sinew::cli {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// VmHWM (peak) or VmRSS (current) of this process, MiB; 0 when /proc is not there.
double memory_mib(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(key, 0) == 0) return std::atof(line.c_str() + std::string(key).size()) / 1024.0;
  return 0;
}

std::string format(double v, int precision) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << v;
  return s.str();
}

// 3/4 of the physical memory, MiB (0 when unknown: no limit).
double default_memory_limit_mib() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0;
  return 0.75 * static_cast<double>(pages) * static_cast<double>(page) / (1024.0 * 1024.0);
}

// Stage lines on stderr; a ticker thread reports a stage that is still running and
// enforces the memory limit. Only the strings under the mutex are shared with the ticker;
// it never touches GiNaC.
class Progress {
 public:
  // limit_mib: resident memory at which the compile is stopped (0: none)
  Progress(bool enabled, bool terminal, double limit_mib, std::string spec)
      : enabled_(enabled), terminal_(terminal), limit_mib_(limit_mib), spec_(std::move(spec)) {
    if (enabled_ || limit_mib_ > 0) ticker_ = std::thread([this] { tick(); });
  }
  ~Progress() {
    if (!ticker_.joinable()) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    ticker_.join();
    clear_line();
  }

  void begin(const std::string& stage) {
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = stage;
    detail_.clear();
    start_ = Clock::now();
  }
  void detail(const std::string& d) {
    std::lock_guard<std::mutex> lock(mutex_);
    detail_ = d;
  }
  // The finished stage, e.g. "derived 23 kernels": "sinew: derived 23 kernels 3.2 s (peak 180 MiB)"
  void done(const std::string& what) {
    if (!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    clear_line();
    std::cerr << "sinew: " << what << "  " << format(seconds_since(start_), 2) << " s (peak "
              << format(memory_mib("VmHWM:"), 0) << " MiB)\n";
    stage_.clear();
  }

 private:
  void clear_line() {
    if (terminal_ && shown_) std::cerr << "\r\033[K" << std::flush;
    shown_ = false;
  }
  void tick() {
    std::unique_lock<std::mutex> lock(mutex_);
    auto last = Clock::now();
    for (bool first = true; !stop_; first = false) {
      if (!first) wake_.wait_for(lock, std::chrono::milliseconds(terminal_ ? 500 : 1000));
      if (stop_) continue;
      const double rss = memory_mib("VmRSS:");
      if (limit_mib_ > 0 && rss > limit_mib_) {
        // GiNaC cannot be interrupted: stop the process (the output files are written
        // last, each through a temporary file and a rename, so none is left half written)
        clear_line();
        std::cerr << UserError(SourceLoc{spec_, 0, 0}, "",
                               "compiling stopped while " + (stage_.empty() ? "starting" : stage_) +
                                   ": " + format(rss, 0) + " MiB in use, more than --max-memory " +
                                   format(limit_mib_, 0) + " MiB",
                               "raise --max-memory (0: no limit), or ask for fewer kernels "
                               "(--kernels; docs/limits.md has the largest measured models)")
                         .what()
                  << std::endl;
        std::_Exit(1);
      }
      if (!enabled_ || stage_.empty()) continue;
      const double t = seconds_since(start_);
      if (t < 2) continue;  // short stages only get their final line
      if (!terminal_ && seconds_since(last) < 10) continue;
      last = Clock::now();
      const std::string line = "sinew: " + stage_ + (detail_.empty() ? "" : " (" + detail_ + ")") +
                               " " + format(t, 1) + " s, " + format(memory_mib("VmRSS:"), 0) +
                               " MiB";
      if (terminal_) {
        std::cerr << "\r\033[K" << line << std::flush;
        shown_ = true;
      } else {
        std::cerr << line << "\n";
      }
    }
  }

  const bool enabled_, terminal_;
  const double limit_mib_;
  const std::string spec_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread ticker_;
  bool stop_ = false, shown_ = false;
  std::string stage_, detail_;
  Clock::time_point start_ = Clock::now();
};

}  // namespace

Command add_compile(CLI::App& app) {
  struct Opts {
    std::string spec, out = "generated", params = "spec", dynamics = "auto";
    bool progress = false, nlp_derivatives = false, vector_trig = false, check = false,
         mex = false;
    std::vector<std::string> kernels;
    double max_memory = default_memory_limit_mib();
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("compile", "generate the C++ kernels of a spec");
  sub->add_option("spec", o->spec, "spec file (YAML)")->required();
  sub->add_option("-o,--out", o->out, "output directory (files go to DIR/<model>/)");
  sub->add_option("--parameters", o->params,
                  "spec: as declared; symbolic: all spec parameters are kernel inputs; "
                  "folded: all fold to numbers")
      ->check(CLI::IsMember({"spec", "symbolic", "folded"}));
  add_dynamics_option(*sub, o->dynamics);
  sub->add_flag("--nlp-derivatives", o->nlp_derivatives,
                "with dynamics, also bias_dq, bias_dqd, mass_matrix_dq and the q, qd derivatives "
                "of the constraint and contact kernels (docs/dynamics.md)");
  sub->add_option("--kernels", o->kernels,
                  "only these kernels, comma-separated (e.g. mass_matrix,gravity,bias); "
                  "default: all")
      ->delimiter(',');
  sub->add_flag("--vector-trig", o->vector_trig,
                "sines and cosines in batches of 4, of sums of coordinates too (the absolute "
                "angles, instead of angle addition): an inline polynomial (at most 2 ulp) when "
                "the generated source is compiled with -mavx2 -mfma, glibc's libmvec with "
                "-mavx2 -DSINEW_LIBMVEC -lmvec, one std::sin/std::cos pair at a time otherwise; "
                "sums and products regrouped so the terms ready first go first (docs/codegen.md)");
  sub->add_flag("--check", o->check,
                "parse the written .h and .cpp with libclang and prove them embedded-ready (no "
                "heap, exceptions, recursion, mutable globals, calls outside <cmath> and the "
                "file, unbounded loops) and their operation counts equal to the .json's; a "
                "broken rule is printed as file:line:col and is exit status 1 "
                "(docs/embedded_check.md)");
  sub->add_flag("--mex", o->mex,
                "also write DIR/<model>/<model>_mex.cpp, a MEX gateway for Octave (mkoctfile "
                "--mex) and MATLAB: out = <model>('kernel', q, qd, p) (docs/library.md)");
  sub->add_flag("--progress", o->progress,
                "print each stage with its time and peak memory to stderr (default when "
                "stderr is a terminal)");
  sub->add_option("--max-memory", o->max_memory,
                  "stop with an error when the compile uses more than this many MiB of "
                  "resident memory; 0: no limit (default: 3/4 of the physical memory)")
      ->check(CLI::NonNegativeNumber);
  return {
      sub, [o] {
        const auto t0 = Clock::now();
        const bool terminal = isatty(STDERR_FILENO) != 0;
        Progress progress(o->progress || terminal, terminal, o->max_memory, o->spec);
        CompileOptions opt;
        opt.build.parameters = o->params == "symbolic" ? ParameterMode::Symbolic
                               : o->params == "folded" ? ParameterMode::Folded
                                                       : ParameterMode::Spec;
        opt.build.dynamics = dynamics_mode(o->dynamics);
        opt.build.nlp_derivatives = o->nlp_derivatives;
        opt.build.kernels = o->kernels;
        // compile_spec (compiler/pipeline.cpp), stage by stage
        progress.begin("reading and checking " + o->spec);
        const Mechanism mech = load_mechanism(o->spec, opt.load);
        progress.done("checked " + o->spec + ": " + std::to_string(mech.bodies.size() - 1) +
                      " bodies, " + std::to_string(mech.coords.size()) + " coordinates, " +
                      std::to_string(mech.cables.size()) + " cables, " +
                      std::to_string(mech.loops.size()) + " loops");
        progress.begin("building the symbolic model");
        const SymbolicModel model = build_model(mech, opt.build);
        progress.done("built the symbolic model");
        progress.begin("deriving kernels");
        int derived = 0;
        const KernelSet ks = derive_kernels(model, [&](const std::string& name) {
          progress.detail(std::to_string(++derived) + " so far, the last " + name);
        });
        progress.done("derived " + std::to_string(ks.kernels.size()) + " kernels");
        // write_model (compiler/codegen/codegen.cpp), stage by stage
        progress.begin("lowering (CSE)");
        const codegen::LoweredModel lm =
            codegen::lower_model(ks, [&](int k, int n, const std::string& name) {
              progress.detail(k < n ? std::to_string(k + 1) + "/" + std::to_string(n) +
                                          " kernels: " + name
                                    : "evaluate_all: all " + std::to_string(n) +
                                          " kernels with shared subexpressions");
            },
            codegen::LowerOptions::for_vector_trig(o->vector_trig));
        progress.done("lowered " + std::to_string(ks.kernels.size()) + " kernels and evaluate_all");
        progress.begin("emitting C++");
        EmitOptions emit;
        emit.vector_trig = o->vector_trig;
        const GeneratedFiles files = emit_model(ks, lm, emit);
        write_model_files(files, ks.model, o->out);
        if (o->mex)
          codegen::write_if_changed(o->out + "/" + ks.model + "/" + ks.model + "_mex.cpp",
                                    emit_mex_gateway(ks.model, ks.source));
        progress.done("emitted " + std::to_string(files.source.size() / 1024) + " KiB of C++");
        const double s = seconds_since(t0);
        std::cerr << "sinew: wrote " << o->out << "/" << ks.model << "/ (" << ks.kernels.size()
                  << " kernels, " << s << " s)\n";
        if (!o->check) return 0;
        progress.begin("checking the generated files (libclang)");
        const std::vector<std::string> problems = embedded::check_model_dir(o->out, ks.model);
        progress.done("checked the generated files");
        for (const std::string& p : problems) std::cerr << p << "\n";
        if (!problems.empty()) {
          std::cerr << "sinew: " << o->out << "/" << ks.model << "/ is not embedded-ready ("
                    << problems.size() << " problems)\n";
          return 1;
        }
        std::cerr << "sinew: " << o->out << "/" << ks.model
                  << "/ is embedded-ready (every rule holds; "
                  << (o->vector_trig ? "operation counts not compared: --vector-trig"
                                     : "operation counts equal the .json's")
                  << ")\n";
        return 0;
      }};
}

}  // namespace sinew::cli
