#include "compiler/open_model.h"

#include <dlfcn.h>
#include <limits.h>
#include <stdlib.h>
#include <sys/stat.h>

#include <cmath>
#include <iostream>

#include "compiler/codegen/interpret.h"
#include "compiler/diagnostics.h"
#include "compiler/codegen/jit.h"
#include "compiler/model/derive.h"

namespace sinew {

namespace {

void identity_anchor() {}

// The file the compiler runs from (the sinew program, or the Python module that links it):
// its path, size and modification time. A rebuilt compiler is another file, so its kernels
// are derived afresh even when its version string did not change. "" when it cannot be
// found: then nothing is opened by spec key.
std::string compiler_identity() {
  static const std::string id = [] {
    std::string path;
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&identity_anchor), &info) != 0 && info.dli_fname)
      path = info.dli_fname;
    char real[PATH_MAX];
    struct stat st {};
    if (path.find('/') == std::string::npos || !realpath(path.c_str(), real))
      if (!realpath("/proc/self/exe", real)) return std::string();
    if (stat(real, &st) != 0) return std::string();
    return std::string(real) + "|" + std::to_string(st.st_size) + "|" +
           std::to_string(st.st_mtim.tv_sec) + "." + std::to_string(st.st_mtim.tv_nsec);
  }();
  return id;
}

// Everything the kernels of a compile of mech depend on but the JIT options: the spec (its
// hash covers the file's bytes and the --set overrides), the build options, the ABI and
// the compiler itself. "" when they cannot be identified.
std::string spec_key(const Mechanism& mech, const BuildOptions& b) {
  const std::string compiler = compiler_identity();
  if (compiler.empty() || mech.spec_hash.empty()) return "";
  std::string key = "sinew open_model 1\0" + compiler + "\0abi " +
                    std::to_string(SINEW_ABI_VERSION) + "\0" + mech.spec_hash + "\0" + mech.name;
  key += "\0parameters " + std::to_string(static_cast<int>(b.parameters)) + " dynamics " +
         std::to_string(static_cast<int>(b.dynamics)) + " nlp " +
         std::to_string(b.nlp_derivatives) + " formulation " +
         std::to_string(static_cast<int>(b.formulation)) + " kernels";
  for (const std::string& k : b.kernels) key += " " + k;
  return key;
}

}  // namespace

std::shared_ptr<KernelModel> open_model(const std::string& spec_path, const OpenOptions& opt) {
  return open_model(load_mechanism(spec_path, opt.compile.load), opt);
}

std::shared_ptr<KernelModel> open_model(const Mechanism& mech, const OpenOptions& opt) {
  // overrides and non-default build options change the kernels: only a compile has them.
  // A choice of kernels (BuildOptions::kernels) does not: the linked model has them all.
  const BuildOptions& b = opt.compile.build;
  const bool as_linked = opt.linked && opt.compile.load.set.empty() &&
                         b.parameters == ParameterMode::Spec && b.dynamics == DynamicsMode::Auto &&
                         !b.nlp_derivatives && b.formulation == DynamicsFormulation::Recursive;
  if (const sinew_model_info* linked = as_linked ? opt.linked(mech.name) : nullptr) {
    const char* have = linked->abi_version == SINEW_ABI_VERSION ? linked->spec_hash : "";
    if (mech.spec_hash == have) return open_model(linked);
    const std::string what = "the kernels of model '" + mech.name +
                             "' linked into this program were generated from another version "
                             "of " + mech.file + " (spec hash " + have + ", the spec's " +
                             mech.spec_hash + ")";
    if (opt.stale == OpenOptions::Stale::Refuse)
      throw UserError(SourceLoc{mech.file, 0, 0}, "model '" + mech.name + "'", what,
                      "regenerate them: sinew compile " + mech.file +
                      " -o generated, and rebuild");
    (opt.messages ? *opt.messages : std::cerr)
        << "sinew: " << what << "; compiling the spec instead (regenerate generated/ to "
        << "use the linked kernels again)\n";
  }
  JitOptions jo;
  jo.verbose = opt.verbose;
  jo.cache_dir = opt.cache_dir;
  const std::string key =
      opt.backend == Backend::Jit ? spec_key(mech, opt.compile.build) : std::string();
  if (auto cached = jit_cached(key, mech.name, mech.spec_hash, jo)) return cached;
  const KernelSet ks = derive_kernels(build_model(mech, opt.compile.build));
  if (opt.backend == Backend::Interpreted) return std::make_shared<InterpretedModel>(ks);
  return jit_compile(ks, jo, key);
}

StaticModelInfo add_joint_ranges(StaticModelInfo info, const Mechanism& mech) {
  bool ranged = false;
  for (const Coordinate& c : mech.coords) ranged = ranged || c.has_range;
  if (!ranged) return info;
  const auto n = static_cast<Eigen::Index>(mech.coords.size());
  info.q_lower = Eigen::VectorXd::Constant(n, -HUGE_VAL);
  info.q_upper = Eigen::VectorXd::Constant(n, HUGE_VAL);
  for (Eigen::Index i = 0; i < n; ++i)
    if (mech.coords[i].has_range) {
      info.q_lower[i] = mech.coords[i].range_lo;
      info.q_upper[i] = mech.coords[i].range_hi;
    }
  return info;
}

UserError unknown_kernel(const KernelModel& model, const std::string& kernel,
                         const std::string& dynamics_hint) {
  std::vector<std::string> known;
  for (int i = 0; i < model.nkernels(); ++i) known.push_back(model.kernel_name(i));
  const bool dynamic = model.find("mass_matrix") >= 0;
  return UserError({}, "kernel '" + kernel + "'", "model '" + model.name() + "' has no such kernel",
                   "known kernels: " + join_names(known) +
                       (dynamic ? "" : " (the dynamics kernels, e.g. mass_matrix and bias, with " +
                                           dynamics_hint + ")"));
}

}  // namespace sinew
