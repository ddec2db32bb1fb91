// expect: 5 exceptions
// A kernel that throws on a bad input.
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) {
  (void)qd; (void)p;
  if (q[0] < 0.0) throw 1;
  out[0] = q[0];
}
