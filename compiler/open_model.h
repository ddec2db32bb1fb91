// The one way to open a model for an analysis, from a spec:
//   - the generated kernels linked into the program (generated/registry.h) when it links a
//     model of that name whose spec hash (sinew_model_info::spec_hash) is the spec's;
//   - otherwise the spec compiled just in time (cached, compiler/codegen/jit.h). A spec
//     compiled before with the same build options by the same compiler binary is opened
//     from the cache without deriving (jit_cached): milliseconds instead of the seconds of
//     symbolic work. A Mechanism is known by its spec_hash (the file's bytes and the --set
//     overrides), here as for the linked models: code that changes a loaded Mechanism must
//     clear its spec_hash, and then neither linked nor cached kernels are used.
// A linked model of another version of the spec is never used silently: it is recompiled
// with a message, or refused (OpenOptions::stale). The returned KernelModel describes itself
// (KernelModel::description(), read from the ABI): static_model_info(model) and
// dynamic_model_info(model) give the analyses what they need without the Mechanism.
// Without the compiler: open_model(table) and open_model_library(file) in
// runtime/kernel_model.h.
#pragma once

#include <iosfwd>
#include <memory>
#include <string>

#include "compiler/diagnostics.h"
#include "compiler/pipeline.h"
#include "runtime/analysis/static_model.h"

namespace sinew {

struct OpenOptions {
  // --set overrides and build options: any but the default forces a compile, except
  // build.kernels (a linked model has every kernel; a compile derives only those)
  CompileOptions compile;
  // the models linked into the program (sinew::linked_model of generated/registry.h);
  // null: none, always compile
  const sinew_model_info* (*linked)(const std::string& name) = nullptr;
  // a linked model whose spec hash differs from the spec's
  enum class Stale { Recompile, Refuse } stale = Stale::Recompile;
  Backend backend = Backend::Jit;  // of a compiled spec
  bool verbose = false;            // JIT progress to stderr
  std::string cache_dir;           // of the JIT (JitOptions::cache_dir); empty: the default
  std::ostream* messages = nullptr;  // the stale-model notice; null: std::cerr
};

// Throws UserError for a bad spec, and for a stale linked model with Stale::Refuse;
// std::runtime_error when the JIT compile fails.
std::shared_ptr<KernelModel> open_model(const std::string& spec_path,
                                        const OpenOptions& opt = {});
// The same for a spec already loaded (load_mechanism(path, opt.compile.load)).
std::shared_ptr<KernelModel> open_model(const Mechanism& mech, const OpenOptions& opt = {});

// The error for a kernel name the model does not have (`sinew eval`, the Python module): the
// known kernels, and when the model has no dynamics kernels, how to get them (dynamics_hint,
// e.g. "--dynamics on").
UserError unknown_kernel(const KernelModel& model, const std::string& kernel,
                         const std::string& dynamics_hint);

// info with the spec's joint ranges (StaticModelInfo::q_lower / q_upper), which the ABI does
// not carry; unchanged when no coordinate has a range.
StaticModelInfo add_joint_ranges(StaticModelInfo info, const Mechanism& mech);

}  // namespace sinew
