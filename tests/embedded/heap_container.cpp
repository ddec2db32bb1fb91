// expect: 6 heap
// A kernel that keeps its temporaries in a std::vector.
#include <vector>
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd; (void)p;
  std::vector<double> t(3);
  t[0] = q[0] * q[1];
  out[0] = t[0];
}
