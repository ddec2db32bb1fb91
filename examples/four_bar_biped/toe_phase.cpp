#include "examples/four_bar_biped/toe_phase.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "examples/four_bar_biped/parametrisation.h"

namespace sinew::biped {

namespace {

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMat kernel(const BipedKernels& b, const char* name, const Vec& q) {
  const KernelModel& km = b.kernels();
  const int k = km.require(name);
  RowMat out(km.shape(k).rows, km.shape(k).cols);
  km.eval(k, q.data(), nullptr, nullptr, out.data());
  return out;
}

}  // namespace

Eigen::Matrix<double, 3, 5> quartic_basis(double s) {
  // the conditions applied to the monomials 1, s, ..., s^4; basis = monomials^T C^-1
  static const Eigen::Matrix<double, 5, 5> Cinv = [] {
    Eigen::Matrix<double, 5, 5> C;
    C << 1, 0, 0, 0, 0,                  //
        0, 1, 0, 0, 0,                   //
        1, 0.5, 0.25, 0.125, 0.0625,     //
        1, 1, 1, 1, 1,                   //
        0, 1, 2, 3, 4;
    return Eigen::Matrix<double, 5, 5>(C.inverse());
  }();
  Eigen::Matrix<double, 3, 5> m = Eigen::Matrix<double, 3, 5>::Zero();
  for (int k = 0; k < 5; ++k) {
    m(0, k) = std::pow(s, k);
    if (k >= 1) m(1, k) = k * std::pow(s, k - 1);
    if (k >= 2) m(2, k) = k * (k - 1) * std::pow(s, k - 2);
  }
  return m * Cinv;
}

Mat integration_matrix(const Vec& nodes, const Vec& at) {
  const Eigen::Index n = nodes.size();
  Vec gx, gw;
  gauss_legendre(static_cast<int>(n), gx, gw);  // exact for the degree n - 1 of L_j
  Mat A = Mat::Zero(at.size(), n);
  for (Eigen::Index k = 0; k < at.size(); ++k)
    for (Eigen::Index g = 0; g < n; ++g) {
      const double x = at[k] * gx[g];
      for (Eigen::Index j = 0; j < n; ++j) {
        double L = 1;
        for (Eigen::Index m = 0; m < n; ++m)
          if (m != j) L *= (x - nodes[m]) / (nodes[j] - nodes[m]);
        A(k, j) += at[k] * gw[g] * L;
      }
    }
  return A;
}

PivotInertia pivot_inertia(const BipedKernels& b, const State& X, const Eigen::Vector2d& pivot) {
  const int n = b.n();
  const Mat M = b.mass_matrix(X.q), Mdq = b.mass_matrix_dq(X.q);
  // r: generalised direction of a rigid rotation of the whole walker about the pivot (the
  // floating base's x, y and pitch are q[0..2]; the joints are relative)
  Vec r = Vec::Zero(n);
  r[0] = -(X.q[1] - pivot.y());
  r[1] = X.q[0] - pivot.x();
  r[2] = 1;
  const Vec Mv = M * X.qd;
  PivotInertia p;
  p.I = r.dot(Mv);
  p.dI = (-Mv[0] * X.Jq.row(1) + Mv[1] * X.Jq.row(0) + r.transpose() * dMa_dq(Mdq, n, X.qd) * X.Jq +
          r.transpose() * M * X.Jqd)
             .transpose();
  // m g_vec from the gravity kernel: gravity(q) = dU/dq = -Jc^T (m g_vec)
  const Mat G = kernel(b, "gravity", X.q);
  const Mat Jc = kernel(b, "com_jacobian", X.q);
  const Eigen::Vector2d mg = -(Jc * Jc.transpose()).ldlt().solve(Jc * G.col(0));
  const Mat c = b.com(X.q);
  const double gx = c(0, 0) - pivot.x(), gy = c(1, 0) - pivot.y();
  p.moment = gx * mg.y() - gy * mg.x();
  p.dmoment = (mg.y() * (Jc.row(0) * X.Jq) - mg.x() * (Jc.row(1) * X.Jq)).transpose();
  return p;
}

ToeEfforts toe_inverse_dynamics(const BipedKernels& b, const std::vector<ContactRow>& held,
                                const State& X, double sdot, const Vec& dsdot) {
  const int n = b.n(), na = static_cast<int>(b.B().cols());
  const Stack st = b.stack(X.q, Vec(), held, true);
  const int k = st.rows();
  if (na + k + 1 != n)
    throw std::logic_error("toe_inverse_dynamics: " + std::to_string(na + k + 1) +
                           " unknowns for " + std::to_string(n) + " equations");
  const Mat M = b.mass_matrix(X.q), Mdq = b.mass_matrix_dq(X.q);
  const Vec qd = X.qd * sdot;  // the rates
  const Vec Mq1 = M * X.qd;
  // A z = r: z = (u, lambda, sddot), A = [B, J^T, -M q'], r = M q'' sdot^2 + h(q, q' sdot)
  Mat A(n, n);
  A << b.B(), st.J.transpose(), -Mq1;
  const Vec r = M * X.qdd * (sdot * sdot) + b.bias(X.q, qd);
  const Eigen::FullPivLU<Mat> lu(A);
  if (lu.rank() < n)
    throw std::runtime_error(b.name() + ": the inverse dynamics of the toe phase is singular");
  const Vec z = lu.solve(r);
  ToeEfforts e;
  e.u = z.head(na);
  e.lambda = z.segment(na, k);
  e.sddot = z[n - 1];
  // dr - dA z
  const Mat dqd = X.Jqd * sdot + X.qd * dsdot.transpose();
  const Mat dr = dMa_dq(Mdq, n, X.qdd * (sdot * sdot)) * X.Jq +
                 M * (X.Jqdd * (sdot * sdot) + X.qdd * (2 * sdot) * dsdot.transpose()) +
                 b.bias_dq(X.q, qd) * X.Jq + b.bias_dqd(X.q, qd) * dqd;
  const Mat dAz = dJtl_dq(st.J_dq, k, n, e.lambda) * X.Jq -
                  e.sddot * (dMa_dq(Mdq, n, X.qd) * X.Jq + M * X.Jqd);
  const Mat dz = lu.solve(dr - dAz);
  e.Ju = dz.topRows(na);
  e.Jlambda = dz.middleRows(na, k);
  e.dsddot = dz.row(n - 1).transpose();
  return e;
}

}  // namespace sinew::biped
