// The pipeline as one flat list of stages (DESIGN.md):
//   load_mechanism (parse + resolve) -> build_model -> derive_kernels -> emit / interpret / jit
// This file only strings them together for the CLI, the examples and the tests.
#pragma once

#include <memory>
#include <string>

#include "compiler/mechanism/mechanism.h"
#include "compiler/mechanism/resolve.h"
#include "compiler/model/kernel_set.h"
#include "compiler/model/symbolic_model.h"
#include "runtime/kernel_model.h"

namespace sinew {

struct CompileOptions {
  LoadOptions load;      // --set overrides
  BuildOptions build;    // symbolic / folded parameters
};

// A compiled spec: the mechanism (kept alive: later stages point into it) and its kernels.
struct CompiledSpec {
  std::unique_ptr<Mechanism> mech;
  KernelSet kernels;
};

CompiledSpec compile_spec(const std::string& path, const CompileOptions& opt = {});

enum class Backend { Jit, Interpreted };

// The kernels of a compiled spec as a runtime model: JIT-compiled generated code (cached
// shared object) or the interpreted GiNaC evaluation.
std::shared_ptr<KernelModel> make_model(const CompiledSpec& spec, Backend backend,
                                        bool verbose = false);

}  // namespace sinew
