// expect: ok
// What the checker accepts: a helper of the same file, <cmath>, a loop with a constant bound,
// read-only tables. Counted: good_kernel 3 add (one a negation; -0.25 is a constant), 2 mul,
// 1 div, 1 sincos, 1 sqrt, 1 step; the helper 1 add, 1 sin and 1 cos (different arguments).
#include <cmath>
namespace {
const double k_scale[2] = {0.5, 2.0};
inline void four(const double* x, double* s, double* c) noexcept {
  for (int i = 0; i < 4; ++i) {
    s[i] = std::sin(x[i]);
    c[i] = std::cos(x[i] + 1.0);
  }
}
}  // namespace
extern "C" void good_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd;
  const double t0 = std::sin(q[0]), t1 = std::cos(q[0]);
  const double t2 = k_scale[0] * t0 + t1;
  const double t3 = -t2;
  const double t4 = t3 / p[0] - std::sqrt(p[1]);
  const double t5 = (t4 > 0.0 ? 1.0 : 0.0);
  out[0] = t5 * -0.25;
  double x[4] = {q[0], q[1], t4, t5}, s[4], c[4];
  four(x, s, c);
  out[1] = s[0];
}
