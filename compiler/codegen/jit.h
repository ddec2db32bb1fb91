// Just-in-time compilation of a KernelSet: emit the model (compiler/codegen/codegen.h),
// compile it into a shared object in a cache directory, dlopen it and return its function
// table as a KernelModel. The cache key hashes the generated text, the compiler and the
// flags, so an unchanged model loads without compiling.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "compiler/codegen/codegen.h"
#include "compiler/model/kernel_set.h"
#include "runtime/kernel_model.h"

namespace sinew {

struct JitOptions {
  // Where compiled models live: cache_dir/<hash>/. Empty: $XDG_CACHE_HOME/sinew, else
  // $HOME/.cache/sinew, else /tmp/sinew-cache.
  std::string cache_dir;
  // Print "compiling <model> kernels (cached: no|yes)" to stderr.
  bool verbose = false;
  // C++ compiler; empty: the CMake cache's SINEW_JIT_CXX (clang++ where installed), else "c++".
  std::string compiler;
  // Added after the fixed flags -O2 -std=c++17 -shared -fPIC -Wall -Wextra -Werror.
  std::vector<std::string> extra_flags;
  // Added after the source file (libraries: -lmvec for EmitOptions::vector_trig).
  std::vector<std::string> libs;
  // How the source is emitted (compiler/codegen/codegen.h).
  EmitOptions emit;
};

// Throws std::runtime_error with the compiler's output when compilation fails, and when
// the shared object cannot be loaded. The returned model keeps the library loaded; its
// backend() is "generated (jit: <path of the .so>)". spec_key, when not empty, records the
// shared object under that key (and opts) for jit_cached.
std::shared_ptr<KernelModel> jit_compile(const KernelSet& ks, const JitOptions& opts = {},
                                         const std::string& spec_key = "");

// The model jit_compile recorded under spec_key and the same opts, without deriving or
// emitting anything: what lets `sinew` open a spec it has compiled before in milliseconds
// instead of seconds of symbolic work. spec_key must identify everything the kernels depend
// on (compiler/open_model.cpp makes it from the spec hash, the build options and the
// compiler's own binary). Null when nothing is recorded, the file is gone, or it is not
// model `model` of the spec with hash spec_hash.
std::shared_ptr<KernelModel> jit_cached(const std::string& spec_key, const std::string& model,
                                        const std::string& spec_hash, const JitOptions& opts = {});

}  // namespace sinew
