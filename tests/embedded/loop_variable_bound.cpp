// expect: 6 loop
// A kernel whose loop runs p[0] times.
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd;
  double x = q[0];
  for (int i = 0; i < static_cast<int>(p[0]); ++i) x = 0.5 * x;
  out[0] = x;
}
