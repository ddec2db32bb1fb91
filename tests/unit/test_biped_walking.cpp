// Closed-loop walking tools (runtime/gait/walking.h): the tracking feedback around a reference
// with its feedforward torques (a double pendulum driven onto a reference from a perturbed
// start), and the step-to-step map of the hybrid simulator linearised by central differences
// against the closed form of a rimless wheel: from a spoke angle alpha - delta to -alpha the
// energy gives omega_end^2 = omega0^2 + 2 m g l (cos(alpha - delta) - cos alpha) / I_B, the
// impact omega+ = c omega_end with c = (I_c + m l^2 cos 2 alpha) / I_B, so
// d omega+ / d omega0 = c omega0 / omega_end.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "runtime/dynamics/dynamic_model.h"
#include "runtime/gait/walking.h"
#include "tests/support/toy_dynamics.h"

namespace sinew {
namespace {

using Eigen::VectorXd;

TEST(BipedWalking, TrackingControllerDrivesOntoTheReference) {
  toy::PlanarTree tree(toy::double_pendulum(1.0, 0.5, 0.6, 0.4));
  const DynamicModel dm(tree);
  const VectorXd p = dm.default_params();
  auto ref_q = [](double t) {
    VectorXd q(2), qd(2), qdd(2);
    q << -M_PI / 2 + 0.3 * std::sin(2 * t), 0.4 * std::sin(3 * t);
    qd << 0.6 * std::cos(2 * t), 1.2 * std::cos(3 * t);
    qdd << -1.2 * std::sin(2 * t), -3.6 * std::sin(3 * t);
    return std::array<VectorXd, 3>{q, qd, qdd};
  };
  const ReferenceFunction reference = [&](double t, JointReference& r) {
    const auto [q, qd, qdd] = ref_q(t);
    r.q = q;
    r.qd = qd;
    r.u = dm.mass_matrix(q, p) * qdd + dm.bias(q, qd, p);  // B = I: both joints driven
  };
  const Controller c = tracking_controller(dm, p, {0, 1}, reference, VectorXd::Constant(2, 400),
                                           VectorXd::Constant(2, 40));
  const auto [q0, qd0, qdd0] = ref_q(0);
  const VectorXd start = q0 + Eigen::Vector2d(0.05, -0.05);
  SimulationOptions opt;
  opt.stabilisation = Stabilisation::None;
  const Trajectory tr = simulate(dm, start, qd0, p, {}, {0.0, 1.0, 2.0}, opt, c);
  ASSERT_TRUE(tr.completed) << tr.message;
  const auto [q2, qd2, qdd2] = ref_q(2.0);
  EXPECT_LT((tr.samples.back().q - q2).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((tr.samples.back().qd - qd2).cwiseAbs().maxCoeff(), 1e-5);
  EXPECT_THROW(tracking_controller(dm, p, {0}, reference, VectorXd::Constant(2, 1),
                                   VectorXd::Constant(2, 1)),
               std::invalid_argument);
}

TEST(BipedWalking, RimlessWheelStepMapAgainstItsClosedForm) {
  const int spokes = 8;
  const double m = 1, l = 1, Ic = 0.05, g = 9.81, alpha = M_PI / spokes, delta = 0.05;
  toy::TreeConfig c;
  c.name = "toy_rimless_wheel";
  c.floating = true;
  c.base_mass = m;
  c.g = g;
  c.bodies = {{"spokes", toy::kBase, {0, 0}, 0, Ic, {0, 0}}};
  for (int i = 0; i < spokes; ++i) {
    const double phi = -M_PI / 2 + 2 * alpha * i;
    c.contacts.push_back({"spoke" + std::to_string(i), 0, {l * std::cos(phi), l * std::sin(phi)}});
  }
  toy::PlanarTree tree(c);
  const DynamicModel dm(tree);
  const VectorXd p = dm.default_params();
  // spoke 0 on the ground at the origin, ahead of the hub; the wheel rolls forward
  // (clockwise) until spoke 1 lands
  const double theta0 = alpha - delta;
  StepOptions opt;
  opt.end_contacts = {1};
  opt.max_duration = 3;
  const StepMap map = [&](const VectorXd& x, VectorXd& next) {
    const double w = x[0];
    VectorXd q(3), qd(3);
    q << -l * std::sin(theta0), l * std::cos(theta0), theta0;
    qd << -w * l * std::cos(theta0), -w * l * std::sin(theta0), w;
    const StepResult s = simulate_step(dm, q, qd, p, ContactSet{{0}}, opt);
    if (!s.ok) return false;
    EXPECT_EQ(s.contacts.active, std::vector<int>{1}) << s.message;  // spoke 0 took off
    next = VectorXd::Constant(1, s.qd[2]);
    return true;
  };
  const double w0 = -1.6, IB = Ic + m * l * l;
  const double w_end = -std::sqrt(w0 * w0 + 2 * m * g * l * (std::cos(theta0) - std::cos(alpha)) / IB);
  const double cc = (Ic + m * l * l * std::cos(2 * alpha)) / IB;
  const MapLinearisation L = linearise_map(map, VectorXd::Constant(1, w0), 1e-5);
  ASSERT_TRUE(L.ok) << L.message;
  EXPECT_NEAR(L.image[0], cc * w_end, 1e-7);
  EXPECT_NEAR(L.jacobian(0, 0), cc * w0 / w_end, 1e-5);
  EXPECT_NEAR(L.spectral_radius, std::abs(cc * w0 / w_end), 1e-5);
  // too slow to vault over the spoke: it rolls back, spoke 1 never lands
  VectorXd next;
  opt.max_duration = 1;
  EXPECT_FALSE(map(VectorXd::Constant(1, -0.5), next));
}

}  // namespace
}  // namespace sinew
