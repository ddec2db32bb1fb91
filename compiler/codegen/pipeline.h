// The code generation pipeline as a flat list of passes, from a KernelSet to the
// straight-line functions the emitters print:
//   validate -> lower (+ CSE, power lowering, constant folding) [-> direct_angle_sums]
//   [-> reassociate] -> pair_sincos -> schedule
// once per kernel (each kernel function has its own CSE) and once for all kernels together
// (evaluate_all, model-wide CSE).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "compiler/codegen/ir.h"
#include "compiler/model/kernel_set.h"

namespace sinew::codegen {

struct LoweredModel {
  std::vector<Function> kernels;  // one per KernelSet kernel, same order
  Function all;                   // evaluate_all: outputs[k] and sections[k] for kernel k
};

// on_kernel (may be empty) is called before each function is lowered: (k, n, name) for
// kernel k of n, then (n, n, "evaluate_all"). `sinew compile --progress` shows it.
using LowerProgress = std::function<void(int k, int n, const std::string& name)>;

struct LowerOptions {
  // Sines and cosines of sums of coordinates directly instead of by angle addition
  // (compiler/codegen/angle_sums.h): pays only with vectorised sines and cosines, so
  // `sinew compile --vector-trig` and JitOptions set it with EmitOptions::vector_trig.
  bool angle_sums = false;
  // Sums and products regrouped by when their terms are ready (compiler/codegen/
  // reassociate.h): shortens the longest dependency path, changes the rounding by ulps.
  bool reassociate = false;

  // What `sinew compile --vector-trig` and JitOptions::emit.vector_trig lower with: both
  // passes are for kernels timed against the latency of their sines and cosines.
  static LowerOptions for_vector_trig(bool on) { return {on, on}; }
};

LoweredModel lower_model(const KernelSet& ks, const LowerProgress& on_kernel = {},
                         const LowerOptions& options = {});

// Does f read any input of this kind (q, qd or p)?
bool reads(const Function& f, InputKind kind);

}  // namespace sinew::codegen
