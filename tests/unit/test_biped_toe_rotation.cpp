// The toe-rotation phase of the four-bar biped (runtime/gait/toe_rotation.h, Aoustin & Hamon
// 2013 eqs 18-29), through the committed kernels of specs/four_bar_biped.yaml:
//  - the new kernels: angular_momentum_bias against central differences of
//    angular_momentum_jacobian along qd, total_mass against Table 1's sum;
//  - the momentum about the toe, sigma = sum_i I_i(q) qd_i, three ways: from its Jacobian, from
//    the angular_momentum and com_velocity kernels (L_O - P x m v_G), and from the mass
//    matrix (sigma_P = xi_P^T M qd, xi_P the rigid rotation of the whole biped about P);
//  - the path derivatives dq/ds, d2q/ds2 and dI/ds against central differences in s; the
//    gravity moment against -m g (x_G - x_P);
//  - sdot and sddot of eqs 28-29 against a direct simulation of the phase: the constrained
//    dynamics (mass matrix, bias, loops, the pinned toe) with the actuated joints and the
//    trunk held on their polynomials by computed torques, s(t) integrated by RK4 in time;
//    and the inverse dynamics of the reduced motion, exact with the six motors.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <random>

#include "examples/common/loaded_model.h"
#include "runtime/dynamics/assembly.h"
#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/inverse_dynamics.h"
#include "runtime/gait/toe_rotation.h"

namespace sinew {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMat kernel(const KernelModel& km, const std::string& name, const VectorXd& q,
              const VectorXd* qd, const VectorXd& p) {
  const int k = km.require(name);
  RowMat out(km.shape(k).rows, km.shape(k).cols);
  km.eval(k, q.data(), qd ? qd->data() : nullptr, p.data(), out.data());
  return out;
}

// A biped (four-bar or revolute knees) on the toe of foot 1 at P, trunk, hips, knee motors
// and ankles on quartics in s.
struct ToeFixture {
  explicit ToeFixture(const std::string& spec = "four_bar_biped");
  LoadedModel m;
  DynamicModel dm;
  VectorXd p = m.defaults();
  std::vector<int> independent;
  MatrixXd coef;  // 7 x 5: q_i(s) = sum_k coef(i, k) s^k
  Eigen::Vector2d P{0.3, 0.0};
  VectorXd guess;
  int toe = dm.contact("toe_1");

  PathFunction path() const;
};

ToeFixture::ToeFixture(const std::string& spec)
    : m(load_model(std::string(SINEW_SOURCE_DIR) + "/specs/" + spec + ".yaml")),
      dm(*m.kernels, dynamic_model_info(*m.kernels)) {
  const bool four_bar = dm.nloop_rows() > 0;  // knee motor alpha_i, or the revolute knee_i
  for (const char* c : {"q_trunk", "hip_1", four_bar ? "alpha_1" : "knee_1", "ankle_1", "hip_2",
                        four_bar ? "alpha_2" : "knee_2", "ankle_2"})
    independent.push_back(dm.coordinate(c));
  // stance leg 1 behind, swing leg 2 ahead and flexed; the whole biped turns forward
  // (clockwise) about the toe as the trunk angle decreases, the swing leg swinging on
  coef = MatrixXd::Zero(7, 5);
  coef.col(0) << 0.1, -0.3, -0.2, 0.2, 0.25, -0.6, 0.1;
  coef.col(1) << -0.4, 0.0, 0.0, 0.0, 0.2, 0.3, -0.1;
  coef.col(2) << 0.05, -0.04, 0.06, -0.05, 0.03, 0.1, 0.02;
  coef.col(3) << -0.02, 0.03, -0.03, 0.02, -0.04, -0.05, 0.03;
  coef.col(4) << 0.01, -0.01, 0.02, -0.01, 0.02, 0.02, -0.02;
  guess = Eigen::Map<const VectorXd>(m.mech->reference_q.data(), dm.nq());
  guess[0] = P.x() - 0.1;
}

PathFunction ToeFixture::path() const {
  return [this](double s, PathPoint& out) {
    out.q = out.dq = out.ddq = VectorXd::Zero(7);
    for (int k = 0; k < 5; ++k) {
      out.q += coef.col(k) * std::pow(s, k);
      if (k >= 1) out.dq += k * coef.col(k) * std::pow(s, k - 1);
      if (k >= 2) out.ddq += k * (k - 1) * coef.col(k) * std::pow(s, k - 2);
    }
  };
}

TEST(BipedToeRotation, AngularMomentumBiasAndTotalMassKernels) {
  ToeFixture f;
  const KernelModel& km = *f.m.kernels;
  const double total = 29.27 + 2 * (5.025 + 2.188 + 0.678 + 1.2);
  EXPECT_NEAR(kernel(km, "total_mass", f.guess, nullptr, f.p)(0, 0), total, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 5; ++trial) {
    VectorXd q = f.guess, qd(f.dm.nq());
    for (int i = 0; i < q.size(); ++i) {
      q[i] += 0.5 * u(rng);
      qd[i] = 2 * u(rng);
    }
    // d/dt (J_L(q) qd) at fixed qd = (dJ_L/dq . qd) qd, central differences along qd
    const double h = 1e-6;
    const VectorXd qp = q + h * qd, qm = q - h * qd;
    const double fd = (kernel(km, "angular_momentum_jacobian", qp, nullptr, f.p).row(0).dot(qd) -
                       kernel(km, "angular_momentum_jacobian", qm, nullptr, f.p).row(0).dot(qd)) /
                      (2 * h);
    const double b = kernel(km, "angular_momentum_bias", q, &qd, f.p)(0, 0);
    EXPECT_NEAR(b, fd, 1e-6 * (1 + std::abs(fd))) << "trial " << trial;
  }
}

TEST(BipedToeRotation, MomentumAboutTheToeThreeWays) {
  ToeFixture f;
  const KernelModel& km = *f.m.kernels;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = f.dm.nq();
  for (int trial = 0; trial < 5; ++trial) {
    VectorXd q = f.guess, qd(n);
    for (int i = 0; i < n; ++i) {
      q[i] += 0.5 * u(rng);
      qd[i] = 2 * u(rng);
    }
    const Eigen::Vector2d P(u(rng), 0.2 * u(rng));
    const PivotMomentum pm = pivot_momentum(f.dm, q, qd, f.p, P);
    // sigma = sum_i I_i(q) qd_i
    EXPECT_NEAR(pm.sigma, pm.jacobian.dot(qd), 1e-12);
    // L_O - P x (m v_G) from the value kernels
    const double LO = kernel(km, "angular_momentum", q, &qd, f.p)(0, 0);
    const RowMat vG = kernel(km, "com_velocity", q, &qd, f.p);
    const double mv_x = pm.mass * vG(0, 0), mv_y = pm.mass * vG(1, 0);
    EXPECT_NEAR(pm.sigma, LO - (P.x() * mv_y - P.y() * mv_x), 1e-10 * (1 + std::abs(LO)));
    // xi_P^T M qd: the base (x_h, y_h) at the hip, q_trunk the base angle, the joints
    // relative: a rigid rotation about P turns q_trunk and moves the hip along z x (h - P)
    VectorXd xi = VectorXd::Zero(n);
    xi[0] = -(q[1] - P.y());
    xi[1] = q[0] - P.x();
    xi[2] = 1;
    const double sigma_M = xi.dot(f.dm.mass_matrix(q, f.p) * qd);
    EXPECT_NEAR(pm.sigma, sigma_M, 1e-10 * (1 + std::abs(sigma_M))) << "trial " << trial;
    // gravity moment about P: -m g (x_G - x_P), g = 9.81 in the spec
    EXPECT_NEAR(pm.gravity_moment, -pm.mass * 9.81 * (pm.com.x() - P.x()), 1e-9);
  }
}

TEST(BipedToeRotation, PathDerivativesAgainstDifferencesInS) {
  ToeFixture f;
  const ToeRotation toe(f.dm, f.p, f.independent, f.toe, f.P);
  const PathFunction path = f.path();
  const double h = 1e-5;
  for (double s : {0.1, 0.5, 0.9}) {
    const ToePoint a = toe.at(s, path, f.guess);
    ASSERT_TRUE(a.assembly.converged) << a.assembly.message;
    const ToePoint lo = toe.at(s - h, path, a.q), hi = toe.at(s + h, path, a.q);
    // the pin and the loops hold
    EXPECT_LT((f.dm.contact_positions(a.q, f.p).row(f.toe).transpose() - f.P).norm(), 1e-10);
    EXPECT_LT(f.dm.constraints(a.q, f.p).norm(), 1e-10);
    const VectorXd dq = (hi.q - lo.q) / (2 * h), ddq = (hi.q - 2 * a.q + lo.q) / (h * h);
    EXPECT_LT((a.dq_ds - dq).cwiseAbs().maxCoeff(), 1e-7) << "s " << s;
    EXPECT_LT((a.d2q_ds2 - ddq).cwiseAbs().maxCoeff(), 1e-3) << "s " << s;
    const double dI = (hi.I - lo.I) / (2 * h);
    EXPECT_NEAR(a.dI_ds, dI, 1e-6 * (1 + std::abs(dI))) << "s " << s;
    EXPECT_LT(a.I, 0);  // turning clockwise about the toe
  }
}

// sddot by computed torque: unknowns qdd (n), the loop and toe multipliers, the actuator
// torques and sddot, from M qdd + h = B u + J^T lambda, J qdd = -Jdot qd, and the trunk and
// actuated joints on the path: qdd_i = q_i'' sdot^2 + q_i' sddot.
double sddot_by_dynamics(const ToeFixture& f, const ToeRotation& toe, const ToePoint& pt,
                         double sdot) {
  const int n = f.dm.nq(), m = f.dm.nloop_rows() + 2, na = f.dm.nactuators(),
            ni = static_cast<int>(f.independent.size());
  const VectorXd qd = pt.dq_ds * sdot;
  MatrixXd J(m, n);
  J.topRows(m - 2) = f.dm.constraint_jacobian(pt.q, f.p);
  J.bottomRows(2) = f.dm.contact_jacobian(pt.q, f.p).middleRows(2 * toe.pivot_contact(), 2);
  VectorXd b(m);
  b.head(m - 2) = f.dm.constraint_bias(pt.q, qd, f.p);
  b.tail(2) = f.dm.contact_bias(pt.q, qd, f.p).segment(2 * toe.pivot_contact(), 2);
  const int N = n + m + na + 1;
  MatrixXd A = MatrixXd::Zero(n + m + ni, N);
  VectorXd rhs(n + m + ni);
  A.block(0, 0, n, n) = f.dm.mass_matrix(pt.q, f.p);
  A.block(0, n, n, m) = -J.transpose();
  A.block(0, n + m, n, na) = -f.dm.actuation_matrix(pt.q, f.p);
  rhs.head(n) = -f.dm.bias(pt.q, qd, f.p);
  A.block(n, 0, m, n) = J;
  rhs.segment(n, m) = -b;
  for (int i = 0; i < ni; ++i) {
    const int c = f.independent[i];
    A(n + m + i, c) = 1;
    A(n + m + i, N - 1) = -pt.dq_ds[c];
    rhs[n + m + i] = pt.d2q_ds2[c] * sdot * sdot;
  }
  EXPECT_EQ(A.rows(), A.cols());
  return A.fullPivLu().solve(rhs)[N - 1];
}

TEST(BipedToeRotation, ReductionAgreesWithTheConstrainedDynamics) {
  ToeFixture f;
  const ToeRotation toe(f.dm, f.p, f.independent, f.toe, f.P);
  const PathFunction path = f.path();
  const double sdot0 = 2.0;
  const ToePhase ph = toe.integrate(path, sdot0, f.guess);
  ASSERT_TRUE(ph.ok) << ph.message;
  std::cout << ph.message << "; I " << ph.samples.front().I << " .. " << ph.samples.back().I
            << ", x_G - x_P " << ph.samples.front().com_x << " .. " << ph.samples.back().com_x
            << "\n";
  ASSERT_EQ(ph.samples.size(), 41u);
  EXPECT_NEAR(ph.samples.front().sdot, sdot0, 1e-14);
  EXPECT_GT(ph.duration, 0.2);
  // eq 29 at the samples = the computed-torque dynamics at the same (s, sdot)
  for (size_t k = 0; k < ph.samples.size(); k += 8) {
    const ToePoint& pt = ph.samples[k];
    const double dyn = sddot_by_dynamics(f, toe, pt, pt.sdot);
    EXPECT_NEAR(pt.sddot, dyn, 1e-8 * (1 + std::abs(dyn))) << "s " << pt.s;
  }
  // the samples' (q, qd, qdd) are producible by the six motors with the toe pinned: the
  // unactuated rotation about the toe is what eqs 28-29 solve for; a wrong sddot is not
  for (size_t k = 0; k < ph.samples.size(); k += 10) {
    const ToePoint& pt = ph.samples[k];
    const MatrixXd B = f.dm.actuation_matrix(pt.q, f.p);
    const InverseDynamics id =
        inverse_dynamics(f.dm, pt.q, pt.qd, pt.qdd, f.p, B, ContactSet{{f.toe}});
    EXPECT_TRUE(id.exact) << "s " << pt.s << ": " << id.message;
    const VectorXd off = pt.qdd + 0.01 * pt.dq_ds;  // sddot + 0.01
    EXPECT_FALSE(inverse_dynamics(f.dm, pt.q, pt.qd, off, f.p, B, ContactSet{{f.toe}}).exact);
  }
  // eq 28 against a simulation in time: RK4 on (s, sdot) with sddot from the dynamics
  VectorXd q = f.guess;
  auto accel = [&](double s, double sd) {
    const ToePoint pt = toe.at(s, path, q);
    q = pt.q;
    return sddot_by_dynamics(f, toe, pt, sd);
  };
  double t = 0, s = 0, sd = sdot0;
  const double dt = 2e-3;
  size_t next = 10;  // compare sdot at samples 10, 20, 30 when s passes them
  while (s < 1) {
    const double k1s = sd, k1v = accel(s, sd);
    const double k2s = sd + dt / 2 * k1v, k2v = accel(s + dt / 2 * k1s, k2s);
    const double k3s = sd + dt / 2 * k2v, k3v = accel(s + dt / 2 * k2s, k3s);
    const double k4s = sd + dt * k3v, k4v = accel(s + dt * k3s, k4s);
    const double s1 = s + dt / 6 * (k1s + 2 * k2s + 2 * k3s + k4s);
    const double sd1 = sd + dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    // crossing a sample s or s = 1: cubic Hermite in time, one Newton step is enough at dt
    const double target = next < 40 ? ph.samples[next].s : 1.0;
    if (s1 >= target) {
      const double tau = (target - s) / sd;  // first guess, then refine on the Hermite cubic
      double th = tau / dt;
      for (int it = 0; it < 20; ++it) {
        const double h00 = 2 * th * th * th - 3 * th * th + 1, h10 = th * th * th - 2 * th * th + th,
                     h01 = -2 * th * th * th + 3 * th * th, h11 = th * th * th - th * th;
        const double sv = h00 * s + h10 * dt * sd + h01 * s1 + h11 * dt * sd1;
        const double dsv = ((6 * th * th - 6 * th) * s + (3 * th * th - 4 * th + 1) * dt * sd +
                            (-6 * th * th + 6 * th) * s1 + (3 * th * th - 2 * th) * dt * sd1) /
                           dt;
        th -= (sv - target) / (dsv * dt);
      }
      const double sd_at = (1 - th) * sd + th * sd1;  // linear: for the comparison only
      if (next < 40) {
        EXPECT_NEAR(sd_at, ph.samples[next].sdot, 2e-3 * std::abs(sd_at)) << "s " << target;
        next += 10;
        continue;  // redo the step from the same state, the next target further on
      }
      const double t_end = t + th * dt;
      EXPECT_NEAR(t_end, ph.duration, 1e-7 * ph.duration);
      EXPECT_NEAR(sd_at, ph.samples.back().sdot, 2e-3 * std::abs(sd_at));
      break;
    }
    s = s1;
    sd = sd1;
    t += dt;
  }
}

// The revolute-knee twin (no loops: the dependent coordinates are the hip position only).
TEST(BipedToeRotation, RevoluteKneeReductionAgreesWithTheConstrainedDynamics) {
  ToeFixture f("revolute_knee_biped");
  ASSERT_EQ(f.dm.nloop_rows(), 0);
  const ToeRotation toe(f.dm, f.p, f.independent, f.toe, f.P);
  ToePhaseOptions opt;
  opt.steps = 20;
  const ToePhase ph = toe.integrate(f.path(), 2.0, f.guess, opt);
  ASSERT_TRUE(ph.ok) << ph.message;
  for (size_t k = 0; k < ph.samples.size(); k += 5) {
    const ToePoint& pt = ph.samples[k];
    const double dyn = sddot_by_dynamics(f, toe, pt, pt.sdot);
    EXPECT_NEAR(pt.sddot, dyn, 1e-8 * (1 + std::abs(dyn))) << "s " << pt.s;
    const InverseDynamics id = inverse_dynamics(f.dm, pt.q, pt.qd, pt.qdd, f.p,
                                                f.dm.actuation_matrix(pt.q, f.p),
                                                ContactSet{{f.toe}});
    EXPECT_TRUE(id.exact) << "s " << pt.s << ": " << id.message;
  }
}

TEST(BipedToeRotation, Sdot0ForADurationAndTheFailureMessages) {
  ToeFixture f;
  const ToeRotation toe(f.dm, f.p, f.independent, f.toe, f.P);
  const PathFunction path = f.path();
  ToePhaseOptions opt;
  opt.steps = 10;
  const ToePhase ref = toe.integrate(path, 2.0, f.guess, opt);
  ASSERT_TRUE(ref.ok) << ref.message;
  const double sdot0 = toe.sdot0_for_duration(path, ref.duration, f.guess, opt);
  EXPECT_NEAR(sdot0, 2.0, 1e-8);
  // turning backwards (counter-clockwise) lifts the centre of mass, ahead of the toe at
  // s = 0, over it: too slow to get there, or not moving at all
  ToeFixture back;
  back.coef(0, 1) = 0.4;
  const ToePhase slow = toe.integrate(back.path(), 0.05, f.guess, opt);
  EXPECT_FALSE(slow.ok);
  EXPECT_NE(slow.message.find("does not reach s = 1"), std::string::npos) << slow.message;
  EXPECT_FALSE(toe.integrate(path, 0, f.guess, opt).ok);
  EXPECT_THROW(ToeRotation(f.dm, f.p, {2, 3}, f.toe, f.P), std::invalid_argument);
}

}  // namespace
}  // namespace sinew
