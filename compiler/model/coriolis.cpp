// The Coriolis matrix differentiated through the recursive bias (recursive_dynamics.h).
#include "compiler/model/recursive_dynamics.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

// h = qd^T Gamma_i qd + dU/dq with Gamma_i symmetric, so dh/dqd = 2 C (Christoffel C).
// It costs more than M, G and h together, so it is derived only when asked for.
matrix coriolis(const SymbolicModel& m, const std::vector<ex>& bias, Let& let) {
  const size_t n = m.q.size();
  std::vector<ex> h_let(n);
  for (size_t i = 0; i < n; ++i) h_let[i] = let(bias[i]);
  matrix c(n, n);
  for (size_t j = 0; j < n; ++j)
    for (size_t i = 0; i < n; ++i) c(i, j) = let.diff(h_let[i], m.qd[j]) / 2;
  return c;
}

}  // namespace sinew
