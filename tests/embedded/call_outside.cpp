// expect: 7 call
// A kernel that prints.
#include <cmath>
#include <cstdio>
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd; (void)p;
  std::printf("%g\n", std::sin(q[0]));
  out[0] = std::cos(q[0]);
}
