// The gait impacts (runtime/gait/gait_impact.h, Aoustin & Hamon 2013 eqs 12-17):
//  - closed forms: a rimless wheel of two spokes (a point mass at the hub, spokes at +-alpha
//    from the vertical) landing on its front spoke, whose rear spoke takes off with
//    omega+ = omega (I_c + m l^2 cos 2 alpha) / (I_c + m l^2); a uniform bar pivoting on its
//    heel landing flat, which stops dead with the impulses -m omega L / 6 (heel) and
//    -m omega L / 3 (toe), the take-off of the heel being inconsistent;
//  - the four-bar biped of specs/four_bar_biped.yaml at its two gait impacts (the heel strike
//    closing the toe phase, the toe strike closing the double support), every outcome
//    checked for consistency with the loops and the new contacts, the sign verdicts
//    recomputed, and the centre of pressure of a flat landing (eq 17).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <iostream>
#include <random>

#include "examples/common/loaded_model.h"
#include "runtime/dynamics/assembly.h"
#include "runtime/gait/gait_impact.h"
#include "tests/support/toy_dynamics.h"

namespace sinew {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

TEST(BipedImpacts, RimlessWheelRearSpokeTakesOffClosedForm) {
  const double m = 3, l = 0.9, alpha = 0.3, Ic = 0.2, omega = -1.5;
  toy::TreeConfig c;
  c.name = "toy_rimless";
  c.floating = true;
  c.base_mass = m;
  c.bodies = {{"spokes", toy::kBase, {0, 0}, 0, Ic, {0, 0}}};
  const double sa = l * std::sin(alpha), ca = l * std::cos(alpha);
  c.contacts = {{"rear", 0, {-sa, -ca}}, {"front", 0, {sa, -ca}}};
  toy::PlanarTree tree(c);
  const DynamicModel dm(tree);
  VectorXd q(3), qd(3);
  q << 0, ca, 0;
  qd << -omega * ca, omega * sa, omega;  // rotating about the rear foot at the origin - sa
  ASSERT_LT((dm.contact_jacobian(q, dm.default_params()).topRows(2) * qd).norm(), 1e-14);
  GaitImpactOptions opt;
  opt.friction = 0.8;
  const GaitImpact g = gait_impact(dm, q, qd, dm.default_params(), ContactSet{{1}},
                                   ContactSet{{0}}, ContactSet{}, opt);
  ASSERT_EQ(g.outcomes.outcomes.size(), 2u);
  EXPECT_EQ(g.expected, 0);
  EXPECT_TRUE(g.expected_consistent) << g.message;
  const ImpactResult& r = g.result();
  const double omega_plus = omega * (Ic + m * l * l * std::cos(2 * alpha)) / (Ic + m * l * l);
  EXPECT_NEAR(r.qd_plus[2], omega_plus, 1e-12);
  ASSERT_EQ(r.takeoff_velocity.size(), 1u);
  EXPECT_NEAR(r.takeoff_velocity[0], -2 * sa * omega_plus, 1e-12);
  // the impulse at the front spoke: m (v+ - v-) of the hub
  const Eigen::Vector2d v_minus(qd[0], qd[1]), v_plus(r.qd_plus[0], r.qd_plus[1]);
  ASSERT_EQ(r.contact_impulses.size(), 1u);
  EXPECT_LT((r.contact_impulses[0].force - m * (v_plus - v_minus)).norm(), 1e-12);
  EXPECT_NEAR(g.margin, std::min({r.contact_impulses[0].normal, r.takeoff_velocity[0],
                                  0.8 * r.contact_impulses[0].normal -
                                      std::abs(r.contact_impulses[0].tangential[0])}),
              1e-14);
  EXPECT_TRUE(g.expected_in_cone) << g.message;
  // a slippery floor: the same impact leaves the cone
  opt.friction = 0.01;
  const GaitImpact slip = gait_impact(dm, q, qd, dm.default_params(), ContactSet{{1}},
                                      ContactSet{{0}}, ContactSet{}, opt);
  EXPECT_FALSE(slip.expected_in_cone);
  EXPECT_LT(slip.margin, 0);
  EXPECT_NE(slip.message.find("outside the friction cone"), std::string::npos) << slip.message;
}

TEST(BipedImpacts, BarLandingFlatStopsDeadClosedForm) {
  const double m = 0.7, L = 0.21, omega = -2.0;
  toy::TreeConfig c;
  c.name = "toy_foot";
  c.floating = true;
  c.bodies = {toy::bar("foot", toy::kBase, {0, 0}, L, m)};
  c.contacts = {{"heel", 0, {0, 0}}, {"toe", 0, {L, 0}}};
  toy::PlanarTree tree(c);
  const DynamicModel dm(tree);
  VectorXd q = VectorXd::Zero(3), qd(3);
  qd << 0, 0, omega;  // about the heel at the base point, the toe coming down
  const GaitImpact g = gait_impact(dm, q, qd, dm.default_params(), ContactSet{{1}},
                                   ContactSet{{0}}, ContactSet{{0}});
  ASSERT_EQ(g.expected, 1);  // all stay
  EXPECT_TRUE(g.expected_consistent) << g.message;
  ASSERT_EQ(g.consistent.size(), 1u) << g.message;  // the heel cannot take off
  EXPECT_FALSE(g.outcomes.lift_off().consistent);
  const ImpactResult& r = g.result();
  EXPECT_LT(r.qd_plus.norm(), 1e-12);
  ASSERT_EQ(r.contact_impulses.size(), 2u);
  for (const ContactForce& f : r.contact_impulses) {
    const double expected = f.contact == 0 ? -m * omega * L / 6 : -m * omega * L / 3;
    EXPECT_NEAR(f.normal, expected, 1e-12) << f.contact;
    EXPECT_NEAR(f.tangential[0], 0, 1e-12);
  }
  // centre of pressure of the impulses: L (1/3) / (1/6 + 1/3) = 2 L / 3 from the heel
  EXPECT_NEAR(impulse_centre_of_pressure(dm, q, dm.default_params(), r, ContactSet{{0, 1}}),
              2 * L / 3, 1e-12);
  EXPECT_THROW(impulse_centre_of_pressure(dm, q, dm.default_params(), g.outcomes.lift_off(),
                                          ContactSet{{0}}),
               std::invalid_argument);
  EXPECT_THROW(gait_impact(dm, q, qd, dm.default_params(), ContactSet{{1}}, ContactSet{{0}},
                           ContactSet{{1}}),
               std::invalid_argument);
}

// The four-bar biped with a swing contact touching down: a configuration with the stance
// contacts and the touching one on the ground, a velocity that keeps the stance contacts and
// loops and brings the touching contact down.
struct BipedTouchdown {
  LoadedModel m = load_model(std::string(SINEW_SOURCE_DIR) + "/specs/four_bar_biped.yaml");
  DynamicModel dm{*m.kernels, dynamic_model_info(*m.kernels)};
  VectorXd p = m.defaults(), q, qd;

  // on_ground: contacts put on the ground (stance and touching); stance: held before;
  // free: coordinates the assembly may move
  BipedTouchdown(const ContactSet& on_ground, const ContactSet& stance, const ContactSet& touching,
                 const std::vector<std::pair<std::string, double>>& pose, int seed) {
    q = Eigen::Map<const VectorXd>(m.mech->reference_q.data(), dm.nq());
    for (const auto& [name, v] : pose) q[dm.coordinate(name)] = v;
    std::vector<int> independent;
    for (const char* c : {"q_trunk", "hip_1", "alpha_1", "hip_2", "alpha_2"})
      independent.push_back(dm.coordinate(c));
    // x_h, y_h, the ankles and the passive knee joints close the loops and the ground rows
    const AssemblyResult as = assemble(dm, q, p, independent, on_ground);
    EXPECT_TRUE(as.converged) << as.message;
    q = as.q;
    // a velocity with the stance held and the loops closed, the touching contact descending:
    // the walk's forward (clockwise) turn about the rearmost stance contact, plus a random
    // joint motion in the null space of the stance rows
    const ConstraintStack st = dm.stack(q, VectorXd(), p, stance);
    const MatrixXd N = Eigen::FullPivLU<MatrixXd>(st.J).kernel();
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-1, 1);
    const MatrixXd Jc = dm.contact_jacobian(q, p), pos = dm.contact_positions(q, p);
    const int pivot = stance.active.back();
    VectorXd turn = VectorXd::Zero(dm.nq());  // rigid rotation about the pivot, -1 rad/s
    turn[0] = (q[1] - pos(pivot, 1));
    turn[1] = -(q[0] - pos(pivot, 0));
    turn[2] = -1;
    for (int tries = 0; tries < 100; ++tries) {
      VectorXd w(N.cols());
      for (int i = 0; i < w.size(); ++i) w[i] = u(rng);
      const VectorXd joints = N * w;
      qd = turn + 0.2 * joints / joints.cwiseAbs().maxCoeff();
      // onto the null space (the rigid turn already is, with one stance contact)
      qd = N * (N.transpose() * N).ldlt().solve(N.transpose() * qd);
      bool down = true;
      for (int c : touching.active) down = down && (Jc.row(2 * c + 1) * qd)(0) < -0.05;
      if (down) return;
    }
    ADD_FAILURE() << "no descending velocity found";
  }

  // every outcome: loops and held contacts at rest after, energy not increasing, and the
  // consistency verdict recomputed from the impulses and the take-off velocities
  void check_outcomes(const GaitImpact& g) const {
    const MatrixXd Jc = dm.contact_jacobian(q, p);
    for (const ImpactResult& r : g.outcomes.outcomes) {
      EXPECT_LT((dm.constraint_jacobian(q, p) * r.qd_plus).norm(), 1e-10);
      for (int c : r.held.active) EXPECT_LT((Jc.middleRows(2 * c, 2) * r.qd_plus).norm(), 1e-10);
      EXPECT_LE(r.kinetic_after, r.kinetic_before + 1e-12);
      bool ok = true;
      for (const ContactForce& f : r.contact_impulses) ok = ok && f.normal >= -1e-9;
      for (size_t i = 0; i < r.released.active.size(); ++i) {
        const double vn = (Jc.row(2 * r.released.active[i] + 1) * r.qd_plus)(0);
        EXPECT_NEAR(vn, r.takeoff_velocity[i], 1e-12);
        ok = ok && vn >= -1e-9;
      }
      EXPECT_EQ(ok, r.consistent) << r.message;
      // eq 12: M (qd+ - qd-) = J^T impulses
      const ConstraintStack st = dm.stack(q, VectorXd(), p, r.held);
      VectorXd mu(st.rows());
      mu.head(dm.nloop_rows()) = r.loop_impulses;
      for (size_t i = 0; i < r.contact_impulses.size(); ++i)
        mu.segment(dm.nloop_rows() + 2 * static_cast<int>(i), 2) = r.contact_impulses[i].force;
      const VectorXd res = dm.mass_matrix(q, p) * (r.qd_plus - qd) - st.J.transpose() * mu;
      EXPECT_LT(res.norm(), 1e-9 * (1 + qd.norm()));
    }
  }
};

TEST(BipedImpacts, FourBarBipedHeelStrikeEndingTheToePhase) {
  // rear foot 1 on its toe, front foot 2 landing on its heel, toe up
  BipedTouchdown b(ContactSet{{1, 2}}, ContactSet{{1}}, ContactSet{{2}},
                   {{"q_trunk", 0.05}, {"hip_1", -0.35}, {"alpha_1", -0.1}, {"hip_2", 0.3},
                    {"alpha_2", -0.15}, {"ankle_1", 0.25}, {"ankle_2", 0.1}},
                   5);
  const int heel2 = b.dm.contact("heel_2"), toe1 = b.dm.contact("toe_1");
  // the gait: the rear toe stays (double support on the rear toe and the front heel)
  const GaitImpact stay = gait_impact(b.dm, b.q, b.qd, b.p, ContactSet{{heel2}},
                                      ContactSet{{toe1}}, ContactSet{{toe1}});
  const GaitImpact lift = gait_impact(b.dm, b.q, b.qd, b.p, ContactSet{{heel2}},
                                      ContactSet{{toe1}}, ContactSet{});
  ASSERT_EQ(stay.outcomes.outcomes.size(), 2u);
  EXPECT_EQ(stay.expected, 1);
  EXPECT_EQ(lift.expected, 0);
  b.check_outcomes(stay);
  // the two views of one impact agree on which outcomes are consistent
  EXPECT_EQ(stay.consistent, lift.consistent);
  EXPECT_EQ(stay.expected_consistent, stay.outcomes.stay().consistent);
  EXPECT_EQ(lift.expected_consistent, lift.outcomes.lift_off().consistent);
  EXPECT_FALSE(stay.consistent.empty()) << stay.message;
}

TEST(BipedImpacts, FourBarBipedToeStrikeEndingTheDoubleSupport) {
  // front foot 1 on its heel, toe coming down; rear foot 2 on its toe, expected to take off
  BipedTouchdown b(ContactSet{{0, 1, 3}}, ContactSet{{0, 3}}, ContactSet{{1}},
                   {{"q_trunk", 0.0}, {"hip_1", 0.3}, {"alpha_1", -0.1}, {"hip_2", -0.3},
                    {"alpha_2", -0.2}, {"ankle_1", -0.3}, {"ankle_2", 0.3}},
                   9);
  const int heel1 = b.dm.contact("heel_1"), toe1 = b.dm.contact("toe_1"),
            toe2 = b.dm.contact("toe_2");
  GaitImpactOptions opt;
  opt.friction = 0.7;
  const GaitImpact g = gait_impact(b.dm, b.q, b.qd, b.p, ContactSet{{toe1}},
                                   ContactSet{{heel1, toe2}}, ContactSet{{heel1}}, opt);
  ASSERT_EQ(g.outcomes.outcomes.size(), 4u);
  b.check_outcomes(g);
  const ImpactResult& r = g.result();
  ASSERT_EQ(r.released.active, std::vector<int>{toe2});
  // the margin is the smallest of the checks
  double margin = r.takeoff_velocity[0];
  for (const ContactForce& f : r.contact_impulses)
    margin = std::min({margin, f.normal, 0.7 * f.normal - std::abs(f.tangential[0])});
  EXPECT_NEAR(g.margin, margin, 1e-14);
  // the flat front foot's impulsive centre of pressure lies between its heel and toe when
  // both impulses push
  const double cop = impulse_centre_of_pressure(b.dm, b.q, b.p, r, ContactSet{{heel1, toe1}});
  const MatrixXd pos = b.dm.contact_positions(b.q, b.p);
  bool pushing = true;
  for (const ContactForce& f : r.contact_impulses) pushing = pushing && f.normal > 0;
  if (pushing) {
    EXPECT_GE(cop, pos(heel1, 0) - 1e-12);
    EXPECT_LE(cop, pos(toe1, 0) + 1e-12);
  }
  std::cout << "toe strike: " << g.message << "\n";
}

}  // namespace
}  // namespace sinew
