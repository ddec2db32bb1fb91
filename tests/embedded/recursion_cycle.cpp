// expect: 6 recursion
// Two helpers that call each other.
#include <cmath>
namespace {
double odd(double x, int n) noexcept;
double even(double x, int n) noexcept { return n == 0 ? x : odd(x * 0.5, n - 1); }
}  // namespace
namespace {
double odd(double x, int n) noexcept { return even(std::sin(x), n - 1); }
}  // namespace
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd; (void)p;
  out[0] = even(q[0], 4);
}
