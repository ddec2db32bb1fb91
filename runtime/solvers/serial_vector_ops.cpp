#include "runtime/solvers/serial_vector_ops.h"

#include <cmath>

namespace sinew {
namespace {

using Real = sunrealtype;

sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
Real* data(N_Vector v) { return NV_DATA_S(v); }

// N_VLinearSum_Serial's special cases round as a x + b y does, except a (x + y) for
// a = b and a (x - y) for a = -b (a not +-1), which it computes so
void linear_sum(Real a, N_Vector x, Real b, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  const sunindextype n = len(x);
  const bool unit = a == 1 || a == -1 || b == 1 || b == -1;
  if (!unit && a == b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] + yd[i]);
  } else if (!unit && a == -b) {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * (xd[i] - yd[i]);
  } else {
    for (sunindextype i = 0; i < n; ++i) zd[i] = a * xd[i] + b * yd[i];
  }
}

void constant(Real c, N_Vector z) {
  Real* zd = data(z);
  const sunindextype n = len(z);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c;
}

void prod(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  const sunindextype n = len(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] * yd[i];
}

void divide(N_Vector x, N_Vector y, N_Vector z) {
  const Real *xd = data(x), *yd = data(y);
  Real* zd = data(z);
  const sunindextype n = len(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] / yd[i];
}

void scale(Real c, N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const sunindextype n = len(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = c * xd[i];
}

void absolute(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const sunindextype n = len(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = std::abs(xd[i]);
}

void inv(N_Vector x, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const sunindextype n = len(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = 1 / xd[i];
}

void add_const(N_Vector x, Real b, N_Vector z) {
  const Real* xd = data(x);
  Real* zd = data(z);
  const sunindextype n = len(x);
  for (sunindextype i = 0; i < n; ++i) zd[i] = xd[i] + b;
}

Real wsqr_sum(N_Vector x, N_Vector w) {
  const Real *xd = data(x), *wd = data(w);
  const sunindextype n = len(x);
  Real sum = 0;
  for (sunindextype i = 0; i < n; ++i) {
    const Real p = xd[i] * wd[i];
    sum += p * p;
  }
  return sum;
}

Real wrms_norm(N_Vector x, N_Vector w) {
  return std::sqrt(wsqr_sum(x, w) / static_cast<Real>(len(x)));
}

// z = sum_j c_j X_j; z may be one of the X_j (each element is read before it is written)
// (N_VLinearCombination_Serial: one vector is a scaling, two a linear sum)
int linear_combination(int nv, Real* c, N_Vector* X, N_Vector z) {
  if (nv == 1) {
    scale(c[0], X[0], z);
    return 0;
  }
  if (nv == 2) {
    linear_sum(c[0], X[0], c[1], X[1], z);
    return 0;
  }
  Real* zd = data(z);
  const sunindextype n = len(z);
  for (sunindextype i = 0; i < n; ++i) {
    Real s = c[0] * data(X[0])[i];
    for (int j = 1; j < nv; ++j) s += c[j] * data(X[j])[i];
    zd[i] = s;
  }
  return 0;
}

// Z_j = a_j x + Y_j
int scale_add_multi(int nv, Real* a, N_Vector x, N_Vector* Y, N_Vector* Z) {
  const Real* xd = data(x);
  const sunindextype n = len(x);
  for (int j = 0; j < nv; ++j) {
    const Real* yd = data(Y[j]);
    Real* zd = data(Z[j]);
    for (sunindextype i = 0; i < n; ++i) zd[i] = a[j] * xd[i] + yd[i];
  }
  return 0;
}

int linear_sum_array(int nv, Real a, N_Vector* X, Real b, N_Vector* Y, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) linear_sum(a, X[j], b, Y[j], Z[j]);
  return 0;
}

int scale_array(int nv, Real* c, N_Vector* X, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) scale(c[j], X[j], Z[j]);
  return 0;
}

int const_array(int nv, Real c, N_Vector* Z) {
  for (int j = 0; j < nv; ++j) constant(c, Z[j]);
  return 0;
}

int wrms_norm_array(int nv, N_Vector* X, N_Vector* W, Real* nrm) {
  for (int j = 0; j < nv; ++j) nrm[j] = wrms_norm(X[j], W[j]);
  return 0;
}

}  // namespace

void use_compiled_serial_ops(N_Vector v) {
  N_Vector_Ops ops = v->ops;
  ops->nvlinearsum = linear_sum;
  ops->nvconst = constant;
  ops->nvprod = prod;
  ops->nvdiv = divide;
  ops->nvscale = scale;
  ops->nvabs = absolute;
  ops->nvinv = inv;
  ops->nvaddconst = add_const;
  ops->nvwrmsnorm = wrms_norm;
  ops->nvwsqrsumlocal = wsqr_sum;
  ops->nvlinearcombination = linear_combination;
  ops->nvscaleaddmulti = scale_add_multi;
  ops->nvlinearsumvectorarray = linear_sum_array;
  ops->nvscalevectorarray = scale_array;
  ops->nvconstvectorarray = const_array;
  ops->nvwrmsnormvectorarray = wrms_norm_array;
}

}  // namespace sinew
