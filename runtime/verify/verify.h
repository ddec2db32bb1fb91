// Verification of a model's kernels at random states, for users (`sinew verify`, and
// runtime/verify/testing.h in a user's GoogleTest): each kernel against a reference model
// (the interpreted GiNaC path), each derivative kernel against central differences of its
// primitive, and the identities of docs/dynamics.md (Hessian symmetry, M symmetric positive
// definite, T = 1/2 qd'Mqd, h(q, 0) = dU/dq, C qd = h(q, qd) - h(q, 0), C from the
// Christoffel symbols of M, Mdot - 2C skew, com_velocity = com_jacobian qd, the bias terms
// against differences along qd). docs/verify.md lists every check with its tolerance.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/kernel_model.h"

namespace sinew {

struct VerifyOptions {
  int states = 8;     // random states (q, qd)
  uint64_t seed = 1;  // of the random states (std::mt19937_64)
  // per coordinate, rad or m: the box q is drawn from (the joint ranges); empty: each
  // coordinate within +-q_span of reference_q
  std::vector<double> q_lo, q_hi;
  std::vector<double> reference_q;         // nq; empty: zeros
  double q_span = 0.5;                     // rad or m, where a coordinate has no range
  double qd_span = 1.0;                    // qd uniform in [-qd_span, qd_span], rad/s or m/s
  std::vector<double> p;                   // np parameters; empty: the model's defaults
  const KernelModel* reference = nullptr;  // e.g. the interpreted model; null: not compared
  double reference_tol = 1e-9;             // |a - b| / (1 + max |b|) against the reference
  double derivative_tol = 1e-6;            // the same against central differences
  double identity_tol = 1e-9;              // the same for the identities
  double step = 1e-6;                      // central-difference step, rad or m (times 1 + |q_i|)
};

// One row of the table: the largest error of one check of one kernel over the states.
struct VerifyRow {
  std::string kernel, check;  // check: "reference", "d/dq", "symmetric", ...
  double max_error = 0;       // scaled as the tolerance says (0 when no state had a value)
  double tol = 0;
  int states = 0;  // states at which it was evaluated (non-finite values skip one)
  bool pass() const { return max_error <= tol; }
};

struct VerifyReport {
  std::string model;
  int states = 0;
  uint64_t seed = 0;
  std::vector<VerifyRow> rows;
  bool ok() const;
  std::string table() const;    // aligned text table, one row per kernel and check
  nlohmann::json json() const;  // {model, states, seed, ok, rows[{kernel, check, ...}]}
};

VerifyReport verify_model(const KernelModel& model, const VerifyOptions& options = {});

}  // namespace sinew
