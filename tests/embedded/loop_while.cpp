// expect: 7 loop
// A kernel that iterates until convergence.
#include <cmath>
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd; (void)p;
  double x = q[0];
  while (std::fabs(x) > 1e-12) x = 0.5 * x;
  out[0] = x;
}
