#include "examples/four_bar_biped/parametrisation.h"

#include <cmath>

namespace sinew::biped {

Hermite hermite(double s, double q0, double v0, double q1, double v1, double h) {
  const double s2 = s * s, s3 = s2 * s;
  // basis on [0, 1] and its first and second derivatives in s
  const double b[4] = {2 * s3 - 3 * s2 + 1, s3 - 2 * s2 + s, -2 * s3 + 3 * s2, s3 - s2};
  const double b1[4] = {6 * s2 - 6 * s, 3 * s2 - 4 * s + 1, -6 * s2 + 6 * s, 3 * s2 - 2 * s};
  const double b2[4] = {12 * s - 6, 6 * s - 4, -12 * s + 6, 6 * s - 2};
  Hermite r;
  const double P = b[0] * q0 + b[2] * q1, V = b[1] * v0 + b[3] * v1;
  const double P1 = b1[0] * q0 + b1[2] * q1, V1 = b1[1] * v0 + b1[3] * v1;
  const double P2 = b2[0] * q0 + b2[2] * q1, V2 = b2[1] * v0 + b2[3] * v1;
  r.q = P + h * V;
  r.qd = P1 / h + V1;
  r.qdd = P2 / (h * h) + V2 / h;
  r.d << b[0], h * b[1], b[2], h * b[3], V,                                  //
      b1[0] / h, b1[1], b1[2] / h, b1[3], -P1 / (h * h),                   //
      b2[0] / (h * h), b2[1] / h, b2[2] / (h * h), b2[3] / h, -2 * P2 / (h * h * h) - V2 / (h * h);
  return r;
}

void gauss_legendre(int n, Eigen::VectorXd& x, Eigen::VectorXd& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(M_PI * (i + 0.75) / (n + 0.5)), dp = 0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1, p1 = 0;
      for (int j = 0; j < n; ++j) {
        const double p2 = p1;
        p1 = p0;
        p0 = ((2 * j + 1) * z * p1 - j * p2) / (j + 1);
      }
      dp = n * (z * p0 - p1) / (z * z - 1);
      const double dz = p0 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-16) break;
    }
    x[n - 1 - i] = (1 + z) / 2;
    w[n - 1 - i] = 1 / ((1 - z * z) * dp * dp);
  }
}

}  // namespace sinew::biped
