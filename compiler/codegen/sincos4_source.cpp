#include "compiler/codegen/sincos4_source.h"

namespace sinew::codegen {

// The AVX2 path, in order:
//  - k = round(x 2/pi) and r = x - k pi/2 by Cody-Waite reduction with pi/2 in three parts
//    (33, 33 and 53 bits, the split of fdlibm's __ieee754_rem_pio2): k (pi/2)_1 is exact
//    and x - k (pi/2)_1 has no rounding error for |x| <= 1e5 (|k| < 2^17); the second part
//    is taken off with one rounding (a fused multiply-add); the third changes r by less
//    than 1.3e-16 absolute, so the polynomials use r without it and only the leading term
//    of sin r, where it matters next to a multiple of pi/2, gets it (off the critical path:
//    one multiply-add less on it); larger arguments,
//    infinities and NaN are redone with std::sin and std::cos after the vector part (one
//    predictable branch).
//  - sin r = r + r z (-1/3! + z/5! - ...), cos r = 1 + z (-1/2! + z/4! - ...), z = r^2:
//    the Taylor series to r^15 and r^16, whose truncation on |r| <= pi/4 is below 5e-17
//    relative, in Estrin's form (pairs, then z^2, then z^4) for a short dependency chain.
//  - quadrant k mod 4 from the integer k: bit 0 swaps sin and cos, bit 1 of k and of k + 1
//    negate sin and cos.
// sin(-0) is +0 (libm gives -0); it does not matter to the kernels.
const char* sincos4_source() {
  return R"(// clang-format off
#if defined(__AVX2__) && defined(__x86_64__)
#include <immintrin.h>
#endif
#if defined(SINEW_LIBMVEC) && defined(__AVX2__) && defined(__x86_64__) && defined(__GLIBC__)
extern "C" __m256d _ZGVdN4v_sin(__m256d);  // glibc's libmvec: link with -lmvec
extern "C" __m256d _ZGVdN4v_cos(__m256d);
#endif

namespace {

#if !defined(SINEW_LIBMVEC) && defined(__AVX2__) && defined(__FMA__) && defined(__x86_64__)
// sin and cos of the four lanes of x (Cody-Waite reduction, Taylor polynomials in Estrin's
// form, quadrant by integer bits; std::sin/std::cos for |x| > 1e5, infinities and NaN):
// compiler/codegen/sincos4_source.cpp says why each step is exact enough
inline void sincos4_avx2(__m256d x, double* sin_out, double* cos_out) noexcept {
  const __m256d k = _mm256_round_pd(_mm256_mul_pd(x, _mm256_set1_pd(0.63661977236758138)),
                                    _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
  const __m256d r_hi = _mm256_fnmadd_pd(k, _mm256_set1_pd(1.5707963267341256), x);
  const __m256d r = _mm256_fnmadd_pd(k, _mm256_set1_pd(6.077100506303966e-11), r_hi);
  // the third part changes r by < 1e-16 relative except next to a multiple of pi/2, where
  // only the leading term of sin r notices it: it is taken off there, off the critical path
  const __m256d r_lo = _mm256_fnmadd_pd(k, _mm256_set1_pd(2.0222662487959506e-21), r);
  const __m256d z = _mm256_mul_pd(r, r);
  const __m256d z2 = _mm256_mul_pd(z, z);
  const __m256d z4 = _mm256_mul_pd(z2, z2);
  const __m256d s01 = _mm256_fmadd_pd(z, _mm256_set1_pd(0.0083333333333333332),
                                      _mm256_set1_pd(-0.16666666666666666));
  const __m256d s23 = _mm256_fmadd_pd(z, _mm256_set1_pd(2.7557319223985893e-06),
                                      _mm256_set1_pd(-0.00019841269841269841));
  const __m256d s45 = _mm256_fmadd_pd(z, _mm256_set1_pd(1.6059043836821613e-10),
                                      _mm256_set1_pd(-2.505210838544172e-08));
  const __m256d s03 = _mm256_fmadd_pd(z2, s23, s01);
  const __m256d s46 = _mm256_fmadd_pd(z2, _mm256_set1_pd(-7.6471637318198164e-13), s45);
  const __m256d sin_r = _mm256_fmadd_pd(_mm256_mul_pd(r, z), _mm256_fmadd_pd(z4, s46, s03), r_lo);
  const __m256d c01 = _mm256_fmadd_pd(z, _mm256_set1_pd(0.041666666666666664),
                                      _mm256_set1_pd(-0.5));
  const __m256d c23 = _mm256_fmadd_pd(z, _mm256_set1_pd(2.4801587301587302e-05),
                                      _mm256_set1_pd(-0.0013888888888888889));
  const __m256d c45 = _mm256_fmadd_pd(z, _mm256_set1_pd(2.08767569878681e-09),
                                      _mm256_set1_pd(-2.7557319223985888e-07));
  const __m256d c67 = _mm256_fmadd_pd(z, _mm256_set1_pd(4.7794773323873853e-14),
                                      _mm256_set1_pd(-1.1470745597729725e-11));
  const __m256d c03 = _mm256_fmadd_pd(z2, c23, c01);
  const __m256d c47 = _mm256_fmadd_pd(z2, c67, c45);
  const __m256d cos_r = _mm256_fmadd_pd(z, _mm256_fmadd_pd(z4, c47, c03), _mm256_set1_pd(1.0));
  const __m256i q = _mm256_cvtepi32_epi64(_mm256_cvtpd_epi32(k));
  const __m256d swap = _mm256_castsi256_pd(_mm256_slli_epi64(q, 63));
  const __m256d sin_sign = _mm256_castsi256_pd(_mm256_slli_epi64(_mm256_srli_epi64(q, 1), 63));
  const __m256d cos_sign = _mm256_castsi256_pd(
      _mm256_slli_epi64(_mm256_srli_epi64(_mm256_add_epi64(q, _mm256_set1_epi64x(1)), 1), 63));
  __m256d sin_v = _mm256_xor_pd(_mm256_blendv_pd(sin_r, cos_r, swap), sin_sign);
  __m256d cos_v = _mm256_xor_pd(_mm256_blendv_pd(cos_r, sin_r, swap), cos_sign);
  const __m256d far = _mm256_cmp_pd(_mm256_andnot_pd(_mm256_set1_pd(-0.0), x),
                                    _mm256_set1_pd(1e5), _CMP_NLE_UQ);  // or NaN
  if (_mm256_movemask_pd(far) != 0) {
    double xs[4], far_sin[4], far_cos[4];
    _mm256_storeu_pd(xs, x);
    for (int i = 0; i < 4; ++i) {
      far_sin[i] = std::sin(xs[i]);
      far_cos[i] = std::cos(xs[i]);
    }
    sin_v = _mm256_blendv_pd(sin_v, _mm256_loadu_pd(far_sin), far);
    cos_v = _mm256_blendv_pd(cos_v, _mm256_loadu_pd(far_cos), far);
  }
  // one unconditional store each: the compiler then reads the lanes from registers instead
  // of reloading them (~3 ns of the chain_7 kernel against storing, and fixing up, in place)
  _mm256_storeu_pd(sin_out, sin_v);
  _mm256_storeu_pd(cos_out, cos_v);
}
#endif

// s[i] = sin(x_i), c[i] = cos(x_i) for i < 4: glibc's libmvec (at most 4 ulp) where this
// file is compiled for AVX2 with SINEW_LIBMVEC defined, an inline polynomial (at most
// 2 ulp measured) where it is compiled for AVX2 and FMA, one std::sin/std::cos pair
// (1 ulp) at a time otherwise.
inline void sincos4(double x0, double x1, double x2, double x3, double* s, double* c) noexcept {
#if defined(SINEW_LIBMVEC) && defined(__AVX2__) && defined(__x86_64__) && defined(__GLIBC__)
  const __m256d v = _mm256_set_pd(x3, x2, x1, x0);
  _mm256_storeu_pd(s, _ZGVdN4v_sin(v));
  _mm256_storeu_pd(c, _ZGVdN4v_cos(v));
#elif !defined(SINEW_LIBMVEC) && defined(__AVX2__) && defined(__FMA__) && defined(__x86_64__)
  sincos4_avx2(_mm256_set_pd(x3, x2, x1, x0), s, c);
#else
  const double x[4] = {x0, x1, x2, x3};
  for (int i = 0; i < 4; ++i) {
    s[i] = std::sin(x[i]);
    c[i] = std::cos(x[i]);
  }
#endif
}

}  // namespace
// clang-format on

)";
}

}  // namespace sinew::codegen
