/* The self-describing C interface of a generated model: its kernels, the names and units of
 * what they read and write, and where the model came from. A C program, a MEX file or a
 * Python ctypes binding can include this header alone (plain C99, no other includes).
 * Generated headers carry an identical copy of the block below under the same guard, so a
 * generated model compiles on its own (embedded targets) and links with the runtime; a test
 * checks the two copies are the same text, and that the block compiles as C.
 *
 * A model exports one function, <model>_model_info(), returning a pointer to a read-only
 * sinew_model_info. Check abi_version == SINEW_ABI_VERSION before reading anything else.
 * Name tables hold exactly the count beside them and are null when that count is 0. Kernels
 * do not allocate, throw or touch globals; tables are static and never change. */
#ifndef SINEW_ABI_V2
#define SINEW_ABI_V2
#define SINEW_ABI_VERSION 2
/* out: rows*cols doubles, row-major; qd may be null for kernels that do not read it */
typedef void (*sinew_kernel_fn)(const double* q, const double* qd, const double* p, double* out);
/* pc: npc doubles, the values that depend on p alone */
typedef void (*sinew_prepare_fn)(const double* p, double* pc);
/* outs[k]: the out of kernel k, or null to skip it; qd may be null (zero velocities) */
typedef void (*sinew_evaluate_all_fn)(const double* q, const double* qd, const double* p,
                                      double* const* outs);
typedef void (*sinew_evaluate_all_prepared_fn)(const double* q, const double* qd,
                                               const double* p, const double* pc,
                                               double* const* outs);
/* sinew_kernel_info.reads: the inputs a kernel reads besides q (bit flags) */
#define SINEW_READS_QD 1 /* the velocities qd */
#define SINEW_READS_P 2  /* the parameters p */
#define SINEW_READS_PC 4 /* its part of evaluate_all_prepared reads pc (prepare first) */
/* sinew_model_info.cable_kinds */
#define SINEW_CABLE_INEXTENSIBLE 0 /* tension F_<cable> is a parameter (an unknown) */
#define SINEW_CABLE_ELASTIC 1      /* tension from its stiffness; active_<cable> scales it */
typedef struct sinew_kernel_info {
  const char* name; /* C identifier, e.g. "potential_hessian" */
  int rows;
  int cols;
  sinew_kernel_fn fn;
  const char* doc;              /* one line: what it is */
  const char* unit;             /* unit of the entries; "" when they differ or have none */
  const char* const* row_names; /* rows entries, or null when the rows are not named */
  const char* const* col_names; /* cols entries, or null when the columns are not named */
  int reads;                    /* SINEW_READS_* flags */
} sinew_kernel_info;
typedef struct sinew_model_info {
  int abi_version;              /* SINEW_ABI_VERSION of the compiler that wrote the model */
  const char* name;             /* C identifier of the model (spec `model:`) */
  const char* compiler_version; /* version of sinew that generated it */
  const char* spec_hash;        /* FNV-1a 64 of the spec file's bytes, 16 lower-case hex */
  const char* source;           /* the spec file name, as given to the compiler */
  int dim;                      /* 2: planar (x, y); 3: spatial (x, y, z) */
  /* generalized coordinates q (and velocities qd) */
  int nq;
  const char* const* q_names;
  const char* const* q_units; /* "rad" or "m" */
  /* kernel parameters p: the spec's symbolic parameters, then derived inputs */
  int np;
  const char* const* p_names;
  const char* const* p_units; /* "" where the spec gives none */
  const double* p_defaults;
  /* cables, in spec order; cable_params[i]: index in p of F_<cable> (inextensible) or
     active_<cable> (elastic), -1 when it has none */
  int ncables;
  const char* const* cable_names;
  const int* cable_kinds;        /* SINEW_CABLE_* */
  const int* cable_tension_only; /* 1: a slack cable pushes nothing */
  const int* cable_params;
  /* linear motors (rows of motor_lengths), ground contacts (rows of contact_positions),
     loop-closure rows (rows of constraints, e.g. "knee/x"), actuated coordinates (columns
     of actuation_matrix) */
  int nmotors;
  const char* const* motor_names;
  int ncontacts;
  const char* const* contact_names;
  int nloop_rows;
  const char* const* loop_row_names;
  int nactuators;
  const char* const* actuator_names;
  /* planar ground support [x_min, x_max] in m, at the parameter defaults (has_support 0:
     none) */
  int has_support;
  double support_x[2];
  /* the kernels, numbered 0..nkernels-1 */
  int nkernels;
  const sinew_kernel_info* kernels;
  /* all kernels at once, sharing subexpressions */
  sinew_evaluate_all_fn evaluate_all;
  /* the same in two parts: prepare once per parameter set (pc: npc doubles), then
     evaluate_all_prepared per call (outs must not overlap pc) */
  int npc;
  sinew_prepare_fn prepare;
  sinew_evaluate_all_prepared_fn evaluate_all_prepared;
} sinew_model_info;
#endif /* SINEW_ABI_V2 */
