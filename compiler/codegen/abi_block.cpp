#include "compiler/codegen/abi_block.h"

namespace sinew::codegen {

const std::string& abi_block() {
  // keep identical to runtime/sinew_abi.h (tested)
  static const std::string block = R"abi(#ifndef SINEW_ABI_V1
#define SINEW_ABI_V1
typedef void (*sinew_kernel_fn)(const double* q, const double* qd, const double* p, double* out);
typedef struct sinew_kernel_info {
  const char* name;
  int rows;
  int cols;
  sinew_kernel_fn fn;
  const char* doc;
} sinew_kernel_info;
typedef struct sinew_model_info {
  const char* name;
  int nq;
  int np;
  const char* const* q_names;
  const char* const* p_names;
  const double* p_defaults;
  int nkernels;
  const sinew_kernel_info* kernels;
  /* all kernels at once with shared subexpressions; outs[k] may be null (skipped) */
  void (*evaluate_all)(const double* q, const double* qd, const double* p, double* const* outs);
} sinew_model_info;
#endif /* SINEW_ABI_V1 */
)abi";
  return block;
}

}  // namespace sinew::codegen
