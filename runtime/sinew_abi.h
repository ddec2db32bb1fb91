/* The calling convention shared by generated kernels and the runtime.
 * Generated headers carry an identical copy of this block under the same guard, so a
 * generated model compiles on its own (embedded targets) and links with the runtime.
 * A test checks the two copies are the same text. Plain C types: no allocation, no
 * exceptions, read-only tables only. */
#ifndef SINEW_ABI_V1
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
