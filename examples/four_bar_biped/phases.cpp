#include "examples/four_bar_biped/phases.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace sinew::biped {

namespace {

constexpr double kForceWeight = 1e-4;

Mat columns(const Mat& J, const std::vector<int>& idx) {
  Mat out(J.rows(), static_cast<Eigen::Index>(idx.size()));
  for (size_t i = 0; i < idx.size(); ++i) out.col(static_cast<Eigen::Index>(i)) = J.col(idx[i]);
  return out;
}

}  // namespace

void complete_state(const BipedKernels& b, const PhaseConstraints& pc, const Vec& target,
                    const Mat& Jtarget, const Vec& guess, State& s, bool rates) {
  const int n = b.n(), nl = b.nloop();
  const int k = nl + static_cast<int>(pc.held.size());
  if (static_cast<int>(pc.dependent.size()) != k)
    throw std::logic_error("complete_state: " + std::to_string(pc.dependent.size()) +
                           " dependent coordinates for " + std::to_string(k) + " constraints");
  const int nP = static_cast<int>(s.Jq.cols());
  for (size_t i = 0; i < pc.dependent.size(); ++i) s.q[pc.dependent[i]] = guess[static_cast<Eigen::Index>(i)];
  Vec goal = Vec::Zero(k);
  goal.tail(k - nl) = target;
  Stack st;
  bool ok = false;
  double res = 0;
  for (int it = 0; it < 60; ++it) {
    st = b.stack(s.q, Vec(), pc.held, false);
    const Vec r = st.phi - goal;
    res = r.lpNorm<Eigen::Infinity>();
    if (res < 1e-12) {
      ok = true;
      break;
    }
    Vec dx = columns(st.J, pc.dependent).partialPivLu().solve(-r);
    // a damped step: far from the solution a full Newton step on the angles can overshoot
    // to another branch of the closure
    const double big = dx.lpNorm<Eigen::Infinity>();
    if (big > 0.2) dx *= 0.2 / big;
    for (size_t i = 0; i < pc.dependent.size(); ++i) s.q[pc.dependent[i]] += dx[static_cast<Eigen::Index>(i)];
    if (!dx.allFinite()) break;
  }
  if (!ok)
    throw std::runtime_error(b.name() + ": the loops and " + std::to_string(pc.held.size()) +
                             " held contact rows cannot be closed here (Newton stopped at a "
                             "residual of " + std::to_string(res) + " m)");
  st = b.stack(s.q, rates ? s.qd : Vec(), pc.held, rates);
  const Mat JD = columns(st.J, pc.dependent), JI = columns(st.J, pc.independent);
  const Eigen::PartialPivLU<Mat> lu(JD);
  auto set_rows = [&](Mat& M, const Mat& rowsD) {
    for (size_t i = 0; i < pc.dependent.size(); ++i)
      M.row(pc.dependent[i]) = rowsD.row(static_cast<Eigen::Index>(i));
  };
  auto indep = [&](const Mat& M) {
    Mat out(static_cast<Eigen::Index>(pc.independent.size()), M.cols());
    for (size_t i = 0; i < pc.independent.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = M.row(pc.independent[i]);
    return out;
  };
  auto indep_v = [&](const Vec& v) {
    Vec out(static_cast<Eigen::Index>(pc.independent.size()));
    for (size_t i = 0; i < pc.independent.size(); ++i) out[static_cast<Eigen::Index>(i)] = v[pc.independent[i]];
    return out;
  };
  // the derivatives only when asked for (nP > 0): a row or block of a matrix without columns
  // is a null pointer plus an offset in Eigen, undefined behaviour (clang's sanitizer says so)
  const bool derivatives = nP > 0;
  if (derivatives) {
    Mat Jt = Mat::Zero(k, nP);
    Jt.bottomRows(k - nl) = Jtarget;
    set_rows(s.Jq, lu.solve(Jt - JI * indep(s.Jq)));
  }
  if (!rates) return;
  // J qd = 0
  const Vec qdD = lu.solve(-JI * indep_v(s.qd));
  for (size_t i = 0; i < pc.dependent.size(); ++i) s.qd[pc.dependent[i]] = qdD[static_cast<Eigen::Index>(i)];
  if (derivatives)
    set_rows(s.Jqd, lu.solve(-(dJv_dq(st.J_dq, k, n, s.qd) * s.Jq + JI * indep(s.Jqd))));
  // J qdd + Jdot qd = 0 (the bias needs the completed qd)
  st = b.stack(s.q, s.qd, pc.held, true);
  const Vec qddD = lu.solve(-(JI * indep_v(s.qdd) + st.bias));
  for (size_t i = 0; i < pc.dependent.size(); ++i) s.qdd[pc.dependent[i]] = qddD[static_cast<Eigen::Index>(i)];
  if (derivatives)
    set_rows(s.Jqdd, lu.solve(-((dJv_dq(st.J_dq, k, n, s.qdd) + st.bias_dq) * s.Jq +
                                st.bias_dqd * s.Jqd + JI * indep(s.Jqdd))));
}

Efforts inverse_dynamics(const BipedKernels& b, const std::vector<ContactRow>& held,
                         const State& s) {
  const int n = b.n(), na = static_cast<int>(b.B().cols());
  const Stack st = b.stack(s.q, Vec(), held, true);
  const int k = st.rows(), nz = na + k;
  // A z = r, A = [B, J^T], r = M qdd + h
  Mat A(n, nz);
  A << b.B(), st.J.transpose();
  const Mat M = b.mass_matrix(s.q), Mdq = b.mass_matrix_dq(s.q);
  const Vec r = M * s.qdd + b.bias(s.q, s.qd);
  const Mat Jr = (dMa_dq(Mdq, n, s.qdd) + b.bias_dq(s.q, s.qd)) * s.Jq +
                 b.bias_dqd(s.q, s.qd) * s.Jqd + M * s.Jqdd;
  Mat K = Mat::Zero(nz + n, nz + n);
  K.topLeftCorner(na, na).setIdentity();
  // a small weight on the constraint forces: where the torques alone leave the internal force
  // between two held feet free (double support), u^T u would buy tiny torque savings with
  // huge squeezing forces; kForceWeight (N m / N)^2 makes 100 N cost what 1 N m does
  K.block(na, na, k, k).diagonal().setConstant(kForceWeight);
  K.topRightCorner(nz, n) = A.transpose();
  K.bottomLeftCorner(n, nz) = A;
  Vec rhs = Vec::Zero(nz + n);
  rhs.tail(n) = r;
  const Eigen::FullPivLU<Mat> lu(K);
  if (lu.rank() < nz + n)
    throw std::runtime_error(b.name() + ": the inverse dynamics of this phase is singular");
  const Vec y = lu.solve(rhs);
  const Vec z = y.head(nz), mu = y.tail(n);
  Efforts e;
  e.u = z.head(na);
  e.lambda = z.tail(k);
  if (s.Jq.cols() == 0) {  // no derivatives asked for (and no blocks of empty matrices)
    e.Ju = Mat(na, 0);
    e.Jlambda = Mat(k, 0);
    return e;
  }
  // d(K) y = [d(A^T) mu; d(A) z]: only the J rows of A depend on q
  Mat dKy = Mat::Zero(nz + n, s.Jq.cols());
  dKy.middleRows(na, k) = dJv_dq(st.J_dq, k, n, mu) * s.Jq;
  dKy.bottomRows(n) = dJtl_dq(st.J_dq, k, n, z.tail(k)) * s.Jq;
  Mat drhs = Mat::Zero(nz + n, s.Jq.cols());
  drhs.bottomRows(n) = Jr;
  const Mat dy = lu.solve(drhs - dKy);
  e.Ju = dy.topRows(na);
  e.Jlambda = dy.middleRows(na, k);
  return e;
}

Impact impact(const BipedKernels& b, const std::vector<ContactRow>& held, const State& s) {
  const int n = b.n();
  const Stack st = b.stack(s.q, Vec(), held, true);
  const int k = st.rows();
  const Mat M = b.mass_matrix(s.q), Mdq = b.mass_matrix_dq(s.q);
  // [M, -J^T; J, 0] [qd+; i] = [M qd-; 0]
  Mat K = Mat::Zero(n + k, n + k);
  K.topLeftCorner(n, n) = M;
  K.topRightCorner(n, k) = -st.J.transpose();
  K.bottomLeftCorner(k, n) = st.J;
  Vec rhs = Vec::Zero(n + k);
  rhs.head(n) = M * s.qd;
  const Eigen::FullPivLU<Mat> lu(K);
  if (lu.rank() < n + k)
    throw std::runtime_error(b.name() + ": the impact's held rows are redundant or singular");
  const Vec y = lu.solve(rhs);
  Impact im;
  im.qd_plus = y.head(n);
  im.impulse = y.tail(k);
  if (s.Jq.cols() == 0) {  // no derivatives asked for (and no blocks of empty matrices)
    im.Jqd_plus = Mat(n, 0);
    im.Jimpulse = Mat(k, 0);
    return im;
  }
  // differentiate: dM qd+ - d(J^T) i + M dqd+ - J^T di = dM qd- + M dqd-;  dJ qd+ + J dqd+ = 0
  Mat d = Mat::Zero(n + k, s.Jq.cols());
  d.topRows(n) = dMa_dq(Mdq, n, s.qd - im.qd_plus) * s.Jq +
                 dJtl_dq(st.J_dq, k, n, im.impulse) * s.Jq + M * s.Jqd;
  d.bottomRows(k) = -dJv_dq(st.J_dq, k, n, im.qd_plus) * s.Jq;
  const Mat dy = lu.solve(d);
  im.Jqd_plus = dy.topRows(n);
  im.Jimpulse = dy.bottomRows(k);
  return im;
}

}  // namespace sinew::biped
