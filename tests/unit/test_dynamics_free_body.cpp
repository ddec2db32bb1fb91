// The 6-DOF body of specs/vukobratovic_6dof_biped.yaml (one body on a `free` joint):
// its free flight against the rigid-body invariants, the leg wrench's generalized force
// against Newton-Euler, the simulator's event hooks against a closed form, and the support
// switches of the walking body (examples/vukobratovic/body6.h).
#include <gtest/gtest.h>

#include <cmath>

#include "examples/vukobratovic/body6.h"
#include "runtime/dynamics/simulate.h"

namespace sinew {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using vukobratovic::Body6;

const Body6& body() {
  static const Body6 b(vukobratovic::body6_spec_path());
  return b;
}

// Angular velocity (world) of the Z-Y-X Euler rates, written here from the rotation
// R = Rz(yaw) Ry(pitch) Rx(roll) by the matrix identity [w]x = Rdot R^T (differences of R).
Vector3d omega(const VectorXd& q, const VectorXd& qd) {
  const double h = 1e-6;
  const Matrix3d Rd = (Body6::rotation(q + h * qd) - Body6::rotation(q - h * qd)) / (2 * h);
  const Matrix3d W = Rd * Body6::rotation(q).transpose();
  return {W(2, 1), W(0, 2), W(1, 0)};
}

// Angular momentum about the centre of mass, R I R^T w, with I from the spec's numbers.
Vector3d angular_momentum(const VectorXd& q, const VectorXd& qd) {
  const Matrix3d R = Body6::rotation(q);
  const Matrix3d I = Vector3d(6, 5, 2).asDiagonal();  // i_xx, i_yy, i_zz of the spec
  return R * I * R.transpose() * omega(q, qd);
}

VectorXd state(std::initializer_list<double> v) {
  VectorXd x(6);
  int i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

TEST(DynamicsFreeBody, FreeFlightKeepsMomentaAndEnergy) {
  const Body6& b = body();
  const DynamicModel& dm = b.dynamics();
  const double m = b.params().m, g = b.params().g;
  const VectorXd q0 = state({0.1, -0.2, 1.0, 0.3, 0.4, -0.2});
  const VectorXd qd0 = state({0.5, -0.3, 2.0, 1.1, -0.7, 2.3});  // a tumbling throw
  SimulationOptions opt;
  opt.integrator = Integrator::Adams;
  opt.stabilisation = Stabilisation::None;
  opt.rtol = opt.atol = 1e-11;
  std::vector<double> times;
  for (int i = 0; i <= 40; ++i) times.push_back(0.025 * i);
  const Trajectory tr = simulate(dm, q0, qd0, dm.default_params(), {}, times, opt);
  ASSERT_TRUE(tr.completed) << tr.message;
  const Vector3d L0 = angular_momentum(q0, qd0);
  const double E0 = tr.samples.front().energy;
  double dE = 0, dL = 0, dP = 0;
  for (const TrajectorySample& s : tr.samples) {
    dE = std::max(dE, std::abs(s.energy - E0) / std::abs(E0));
    dL = std::max(dL, (angular_momentum(s.q, s.qd) - L0).norm() / L0.norm());
    const Vector3d P = m * s.qd.head<3>();
    const Vector3d P_expected = m * (qd0.head<3>() - Vector3d(0, 0, g * s.t));
    dP = std::max(dP, (P - P_expected).norm() / P_expected.norm());
  }
  // the kinetic energy of the kernels against (m v^2 + w^T R I R^T w) / 2
  const TrajectorySample& e = tr.samples.back();
  const Vector3d w = omega(e.q, e.qd);
  const double T = 0.5 * m * e.qd.head<3>().squaredNorm() + 0.5 * w.dot(angular_momentum(e.q, e.qd));
  EXPECT_NEAR(e.kinetic, T, 1e-8 * T);
  EXPECT_LT(dE, 1e-8);
  EXPECT_LT(dL, 1e-7);
  EXPECT_LT(dP, 1e-9);
}

TEST(DynamicsFreeBody, LegWrenchMovesTheBodyAsNewtonEulerSays) {
  // a force f at the hip and a torque tau: m a = f + m g and dL/dt = (R r) x f + tau
  const Body6& b = body();
  const DynamicModel& dm = b.dynamics();
  const VectorXd p = dm.default_params();
  const double m = b.params().m, g = b.params().g;
  const VectorXd q = state({0.2, 0.1, 0.9, -0.4, 0.25, 0.15});
  const VectorXd qd = state({0.6, 0.2, -0.1, 0.8, -0.5, 0.9});
  const Vector3d f(30, -70, 650), tau(12, -25, 8), r = b.hip_body(1);
  const VectorXd Q = Body6::generalized_force(q, r, f, tau);
  const VectorXd qdd = dm.mass_matrix(q, p).ldlt().solve(Q - dm.bias(q, qd, p));
  EXPECT_LT((m * qdd.head<3>() - f - Vector3d(0, 0, -m * g)).norm(), 1e-9);
  const double h = 1e-5;
  const Vector3d Ldot = (angular_momentum(q + h * qd, qd + h * qdd) -
                         angular_momentum(q - h * qd, qd - h * qdd)) / (2 * h);
  const Vector3d expected = (Body6::rotation(q) * r).cross(f) + tau;
  EXPECT_LT((Ldot - expected).norm(), 1e-5 * expected.norm());
}

TEST(DynamicsFreeBody, LegWrenchBalancesTheMasslessLegAndDoesItsVirtualWork) {
  // at a tilted, moving state with leg 2 in support: the leg is in equilibrium, (foot - hip)
  // x F + M u = tau with the twist M = tau . u; F . u is the leg force F_l; and the
  // generalized force does the virtual work of F at the hip and tau: Q . qd = F . v_hip +
  // tau . omega, v_hip by a difference of the hip's position along qd
  const Body6& b = body();
  const VectorXd q = state({0.3, -0.05, 0.93, 0.05, 0.04, -0.03});
  const VectorXd qd = state({0.5, -0.1, 0.05, 0.2, -0.3, 0.4});
  vukobratovic::Support s;
  s.leg = 1;
  s.foot = Vector3d(0.4, -0.15, 0.0);
  const vukobratovic::LegWrench w = b.control(s, q, qd);
  const Vector3d u = (w.hip - s.foot).normalized();
  EXPECT_LT(((s.foot - w.hip).cross(w.force) + w.torque.dot(u) * u - w.torque).norm(),
            1e-10 * w.torque.norm());
  EXPECT_NEAR(w.force.dot(u), w.F_l, 1e-9 * std::abs(w.F_l));
  EXPECT_GT(w.force.z(), 0);
  auto hip = [&](const VectorXd& x) {
    return Vector3d(x.head<3>() + Body6::rotation(x) * b.hip_body(1));
  };
  const double h = 1e-6;
  const Vector3d v_hip = (hip(q + h * qd) - hip(q - h * qd)) / (2 * h);
  const double power = w.force.dot(v_hip) + w.torque.dot(omega(q, qd));
  EXPECT_NEAR(w.Q.dot(qd), power, 1e-6 * std::abs(power) + 1e-9);
}

TEST(DynamicsFreeBody, HookFindsTheFallTimeAndAppliesItsImpulse) {
  // free fall from z0 at rest: the hook z = z1 fires at sqrt(2 (z0 - z1) / g); its action
  // reverses the vertical velocity, so the body is back at z0 at rest at twice that time
  const Body6& b = body();
  const DynamicModel& dm = b.dynamics();
  const double g = b.params().g, z0 = 1.0, z1 = 0.6;
  SimulationOptions opt;
  opt.integrator = Integrator::Adams;
  opt.stabilisation = Stabilisation::None;
  opt.rtol = opt.atol = 1e-11;
  EventHook bounce;
  bounce.name = "bounce";
  bounce.direction = -1;
  bounce.guard = [&](double, const VectorXd& q, const VectorXd&) { return q[2] - z1; };
  bounce.action = [](double, VectorXd&, VectorXd& qd) {
    qd[2] = -qd[2];
    return true;
  };
  opt.hooks.push_back(bounce);
  const double t1 = std::sqrt(2 * (z0 - z1) / g);
  const Trajectory tr = simulate(dm, state({0, 0, z0, 0, 0, 0}), VectorXd::Zero(6),
                                 dm.default_params(), {}, {0.0, 2 * t1}, opt);
  ASSERT_TRUE(tr.completed) << tr.message;
  ASSERT_EQ(tr.events.size(), 1u);
  EXPECT_EQ(tr.events[0].kind, SimulationEvent::Kind::Hook);
  EXPECT_EQ(tr.events[0].hook, 0);
  EXPECT_NEAR(tr.events[0].t, t1, 1e-9);
  EXPECT_NEAR(tr.samples.back().q[2], z0, 1e-8);
  EXPECT_NEAR(tr.samples.back().qd[2], 0, 1e-8);
  // an action returning false ends the run at the event, with the state there
  opt.hooks[0].action = [](double, VectorXd&, VectorXd&) { return false; };
  const Trajectory st = simulate(dm, state({0, 0, z0, 0, 0, 0}), VectorXd::Zero(6),
                                 dm.default_params(), {}, {0.0, 2 * t1}, opt);
  EXPECT_FALSE(st.completed);
  EXPECT_NEAR(st.samples.back().t, t1, 1e-9);
  EXPECT_NEAR(st.samples.back().q[2], z1, 1e-8);
}

TEST(DynamicsFreeBody, SupportSwitchesAlternateAtTheSwitchDistance) {
  const Body6& b = body();
  const auto& P = b.params();
  const vukobratovic::Walk w = b.walk(8);
  ASSERT_TRUE(w.completed) << w.message;
  ASSERT_EQ(w.steps.size(), 8u);
  for (size_t i = 0; i < w.steps.size(); ++i) {
    const vukobratovic::StepRecord& s = w.steps[i];
    EXPECT_EQ(s.leg, static_cast<int>(i % 2));
    // the switch happened when the centre of mass was d_switch past the foot
    EXPECT_NEAR(s.p_end.x() - s.foot.x(), P.d_switch, 1e-7);
    // foot 1 left of the centre of mass at touchdown, foot 2 right of it
    EXPECT_GT((s.leg == 0 ? 1 : -1) * (s.foot.y() - s.p_start.y()), 0);
    if (i > 0) {
      EXPECT_DOUBLE_EQ(s.t_start, w.steps[i - 1].t_end);
      EXPECT_GT(s.t_end - s.t_start, 0.2);
    }
  }
  EXPECT_GT(w.min_normal, 0);
  EXPECT_LT(w.max_friction, P.mu);
}

}  // namespace
}  // namespace sinew
