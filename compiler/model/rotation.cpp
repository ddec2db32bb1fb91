// Exact rotations. Entries are formed so that GiNaC's automatic simplification leaves a
// rotation about a coordinate axis as the elementary matrix (c + (1 - c) * 1 evaluates to 1).
#include "compiler/model/rotation.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

matrix identity3() {
  matrix r(3, 3);
  for (unsigned i = 0; i < 3; ++i) r(i, i) = 1;
  return r;
}

matrix axis_angle(const Vec& axis, const ex& angle) {
  if (angle.is_zero()) return identity3();
  const ex c = GiNaC::cos(angle), s = GiNaC::sin(angle);
  const ex& x = axis[0];
  const ex& y = axis[1];
  const ex& z = axis[2];
  const ex k = 1 - c;
  matrix r(3, 3);
  r(0, 0) = c + k * x * x;
  r(0, 1) = k * x * y - s * z;
  r(0, 2) = k * x * z + s * y;
  r(1, 0) = k * x * y + s * z;
  r(1, 1) = c + k * y * y;
  r(1, 2) = k * y * z - s * x;
  r(2, 0) = k * x * z - s * y;
  r(2, 1) = k * y * z + s * x;
  r(2, 2) = c + k * z * z;
  return r;
}

matrix elementary_rotation(int axis, const ex& angle) {
  Vec a = {0, 0, 0};
  a[axis] = 1;
  return axis_angle(a, angle);
}

Vec mul(const matrix& r, const Vec& v) {
  Vec out(r.rows());
  for (unsigned i = 0; i < r.rows(); ++i) {
    ex s = 0;
    for (unsigned j = 0; j < r.cols(); ++j) s += r(i, j) * v[j];
    out[i] = s;
  }
  return out;
}

Vec mul_transposed(const matrix& r, const Vec& v) {
  Vec out(r.cols());
  for (unsigned j = 0; j < r.cols(); ++j) {
    ex s = 0;
    for (unsigned i = 0; i < r.rows(); ++i) s += r(i, j) * v[i];
    out[j] = s;
  }
  return out;
}

matrix mul_transposed(const matrix& a, const matrix& b) {
  matrix out(a.cols(), b.cols());
  for (unsigned i = 0; i < a.cols(); ++i)
    for (unsigned j = 0; j < b.cols(); ++j) {
      ex s = 0;
      for (unsigned k = 0; k < a.rows(); ++k) s += a(k, i) * b(k, j);
      out(i, j) = s;
    }
  return out;
}

Vec cross3(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec rotation_vector_part(const matrix& r) {
  return {(r(2, 1) - r(1, 2)) / 2, (r(0, 2) - r(2, 0)) / 2, (r(1, 0) - r(0, 1)) / 2};
}

}  // namespace sinew
