// expect: 5 global
// A kernel that caches a value in a static local.
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd; (void)p;
  static double last = 0.0;
  out[0] = q[0] - last;
  last = q[0];
}
