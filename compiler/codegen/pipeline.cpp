#include "compiler/codegen/pipeline.h"

#include "compiler/codegen/angle_sums.h"
#include "compiler/codegen/lower.h"
#include "compiler/codegen/reassociate.h"
#include "compiler/codegen/schedule.h"
#include "compiler/codegen/sincos.h"
#include "compiler/codegen/validate.h"
#include "compiler/diagnostics.h"

namespace sinew::codegen {

bool reads(const Function& f, InputKind kind) {
  for (const Instr& in : f.code)
    if (in.op == Op::Input && in.input == kind) return true;
  return false;
}

static Function lower_and_schedule(const KernelSet& ks, const std::vector<int>& kernels,
                                   const LowerOptions& options) {
  Program prog = lower(ks, kernels);
  if (options.angle_sums) prog = direct_angle_sums(prog);
  if (options.reassociate) prog = reassociate(prog);
  pair_sincos(prog);
  return schedule(prog);
}

LoweredModel lower_model(const KernelSet& ks, const LowerProgress& on_kernel,
                         const LowerOptions& options) {
  validate(ks);
  LoweredModel lm;
  std::vector<int> all;
  const int n = static_cast<int>(ks.kernels.size());
  for (int k = 0; k < n; ++k) {
    if (on_kernel) on_kernel(k, n, ks.kernels[k].name);
    lm.kernels.push_back(lower_and_schedule(ks, {k}, options));
    // a kernel that reads qd while claiming not to would crash callers passing qd = null
    SINEW_ASSERT(ks.kernels[k].uses_qd || !reads(lm.kernels.back(), InputKind::Qd),
                 "model '" + ks.model + "': kernel '" + ks.kernels[k].name +
                     "' reads qd but uses_qd is false");
    all.push_back(k);
  }
  if (on_kernel) on_kernel(n, n, "evaluate_all");
  lm.all = lower_and_schedule(ks, all, options);
  return lm;
}

}  // namespace sinew::codegen
