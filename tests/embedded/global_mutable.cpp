// expect: 3 global
// A kernel that counts its calls in a global.
static int calls = 0;
extern "C" void bad_kernel(const double* q, const double* qd, const double* p, double* out) noexcept {
  (void)qd; (void)p;
  ++calls;
  out[0] = q[0];
}
