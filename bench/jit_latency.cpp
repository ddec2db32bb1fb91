// First-evaluation latency of a generated model, compiled two ways:
//   spawn   the way `jit_compile` does it: the C++ compiler as a child process
//           (-O2 -std=c++17 -shared -fPIC), dlopen, look up <model>_model_info, call a kernel;
//   orc     in process: Clang's driver and frontend (libclang-cpp) emit LLVM IR at -O2,
//           LLVM's ORC LLJIT compiles it to machine code in memory, the same lookup and call.
// The symbolic derivation before either is the same work, so it is not timed here: the
// inputs are the committed generated/<model>/<model>.cpp.
//
//   jit_latency [--repeat N] [--compiler CXX]... MODEL...   (MODEL: a folder of generated/)
//
// Prints one row per model and way: median and minimum wall time of N runs (default 3), and
// the kernel's first output, which must agree between the ways. Not a Google Benchmark: each
// run is seconds long and must start cold (no in-process caches), so it is a plain program.
// Built only on request (`cmake --build build --target jit_latency`): it links libclang-cpp
// and LLVM, which nothing else in Sinew needs.
#include <clang/Basic/DiagnosticOptions.h>
#include <clang/CodeGen/CodeGenAction.h>
#include <clang/Driver/Compilation.h>
#include <clang/Driver/Driver.h>
#include <clang/Driver/Tool.h>
#include <clang/Frontend/CompilerInstance.h>
#include <clang/Frontend/CompilerInvocation.h>
#include <clang/Frontend/TextDiagnosticPrinter.h>
#include <llvm/ExecutionEngine/Orc/ExecutionUtils.h>
#include <llvm/ExecutionEngine/Orc/LLJIT.h>
#include <llvm/Support/Host.h>
#include <llvm/Support/TargetSelect.h>

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/sinew_abi.h"

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
using InfoFn = const sinew_model_info* (*)();

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// The model's first kernel at q = 0.1, qd = 0.2, p = its defaults: the first output entry.
double first_output(const sinew_model_info* info) {
  std::vector<double> q(static_cast<size_t>(info->nq), 0.1), qd(static_cast<size_t>(info->nq), 0.2);
  std::vector<double> p(info->p_defaults, info->p_defaults + info->np);
  const sinew_kernel_info& k = info->kernels[0];
  std::vector<double> out(static_cast<size_t>(k.rows) * static_cast<size_t>(k.cols));
  k.fn(q.data(), qd.data(), p.data(), out.data());
  return out.empty() ? 0 : out[0];
}

// Spawns cxx on the source, loads the shared object and evaluates: the jit_compile path.
double spawn_once(const std::string& cxx, const fs::path& src, const std::string& model,
                  const fs::path& work, double& value) {
  const fs::path so = work / ("lib" + model + ".so");
  fs::remove(so);
  const auto t0 = Clock::now();
  const std::string cmd = cxx + " -O2 -std=c++17 -shared -fPIC -I" + src.parent_path().string() +
                          " -o " + so.string() + " " + src.string();
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("failed: " + cmd);
  void* lib = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) throw std::runtime_error(dlerror());
  auto info = reinterpret_cast<InfoFn>(dlsym(lib, (model + "_model_info").c_str()));
  if (!info) throw std::runtime_error("no " + model + "_model_info in " + so.string());
  value = first_output(info());
  const double t = seconds_since(t0);
  dlclose(lib);
  return t;
}

// Compiles the source in process (driver -> cc1 arguments -> EmitLLVMOnlyAction at -O2) and
// runs it through an LLJIT that resolves libm from this process.
double orc_once(const fs::path& src, const std::string& model, double& value) {
  const auto t0 = Clock::now();
  llvm::IntrusiveRefCntPtr<clang::DiagnosticOptions> diag_opts = new clang::DiagnosticOptions();
  auto* printer = new clang::TextDiagnosticPrinter(llvm::errs(), &*diag_opts);
  llvm::IntrusiveRefCntPtr<clang::DiagnosticIDs> diag_ids(new clang::DiagnosticIDs());
  clang::DiagnosticsEngine diags(diag_ids, &*diag_opts, printer);
  // the driver finds the resource directory and the system headers from clang's own path
  clang::driver::Driver driver(SINEW_CLANGXX, llvm::sys::getProcessTriple(), diags);
  driver.setCheckInputsExist(false);
  const std::string include = "-I" + src.parent_path().string(), file = src.string();
  std::vector<const char*> args = {SINEW_CLANGXX, "-O2",          "-std=c++17", "-fPIC",
                                   "-fsyntax-only", include.c_str(), file.c_str()};
  std::unique_ptr<clang::driver::Compilation> compilation(driver.BuildCompilation(args));
  if (!compilation || compilation->getJobs().size() != 1)
    throw std::runtime_error("clang driver: expected one compile job");
  const auto& cc1 = llvm::cast<clang::driver::Command>(*compilation->getJobs().begin());
  auto invocation = std::make_shared<clang::CompilerInvocation>();
  if (!clang::CompilerInvocation::CreateFromArgs(*invocation, cc1.getArguments(), diags))
    throw std::runtime_error("clang: bad cc1 arguments");
  clang::CompilerInstance clang_instance;
  clang_instance.setInvocation(std::move(invocation));
  clang_instance.createDiagnostics();
  clang::EmitLLVMOnlyAction action;
  if (!clang_instance.ExecuteAction(action)) throw std::runtime_error("clang: compile failed");
  std::unique_ptr<llvm::Module> module = action.takeModule();
  std::unique_ptr<llvm::LLVMContext> context(action.takeLLVMContext());

  auto jit = llvm::cantFail(llvm::orc::LLJITBuilder().create());
  jit->getMainJITDylib().addGenerator(
      llvm::cantFail(llvm::orc::DynamicLibrarySearchGenerator::GetForCurrentProcess(
          jit->getDataLayout().getGlobalPrefix())));
  llvm::cantFail(
      jit->addIRModule(llvm::orc::ThreadSafeModule(std::move(module), std::move(context))));
  auto symbol = llvm::cantFail(jit->lookup(model + "_model_info"));
  value = first_output(reinterpret_cast<InfoFn>(symbol.getAddress())());
  return seconds_since(t0);
}

struct Row {
  std::vector<double> times;
  double value = 0;
};

void print(const std::string& model, const std::string& way, Row& r) {
  std::sort(r.times.begin(), r.times.end());
  std::printf("%-22s %-14s median %7.3f s   min %7.3f s   first output %.17g\n", model.c_str(),
              way.c_str(), r.times[r.times.size() / 2], r.times.front(), r.value);
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  std::vector<std::string> compilers, models;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--compiler" && i + 1 < argc) compilers.push_back(argv[++i]);
    else models.push_back(a);
  }
  if (models.empty()) {
    std::fprintf(stderr, "usage: jit_latency [--repeat N] [--compiler CXX]... MODEL...\n");
    return 2;
  }
  if (compilers.empty()) compilers = {"g++", "clang++"};
  llvm::InitializeNativeTarget();
  llvm::InitializeNativeTargetAsmPrinter();
  const fs::path work = fs::temp_directory_path() / ("sinew-jit-latency-" + std::to_string(getpid()));
  fs::create_directories(work);
  try {
    for (const std::string& model : models) {
      const fs::path src = fs::path(SINEW_SOURCE_DIR) / "generated" / model / (model + ".cpp");
      if (!fs::exists(src)) throw std::runtime_error("no " + src.string());
      for (const std::string& cxx : compilers) {
        Row r;
        for (int k = 0; k < repeat; ++k) r.times.push_back(spawn_once(cxx, src, model, work, r.value));
        print(model, "spawn " + cxx, r);
      }
      Row r;
      for (int k = 0; k < repeat; ++k) r.times.push_back(orc_once(src, model, r.value));
      print(model, "orc (clang)", r);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "jit_latency: %s\n", e.what());
    fs::remove_all(work);
    return 1;
  }
  fs::remove_all(work);
  return 0;
}
