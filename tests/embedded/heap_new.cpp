// expect: 5 heap
// A kernel that allocates its scratch space.
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd; (void)p;
  double* scratch = new double[2];
  scratch[0] = q[0];
  out[0] = scratch[0];
  delete[] scratch;
}
