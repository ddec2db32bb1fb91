// Runtime dynamics: the DynamicModel view, constrained forward dynamics (KKT) against a
// hand-solved double pendulum, redundant constraints, forward/inverse round trips and the
// centre of pressure of static stances.
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/forward_dynamics.h"
#include "runtime/dynamics/inverse_dynamics.h"
#include "runtime/dynamics/kkt.h"
#include "tests/support/toy_dynamics.h"

namespace sinew {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> v) {
  VectorXd x(static_cast<int>(v.size()));
  int i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

// Textbook point-mass double pendulum, angles from the downward vertical.
struct Textbook {
  double m1, m2, l1, l2, g;
  std::pair<double, double> accelerations(double t1, double t2, double w1, double w2) const {
    const double D = t1 - t2, den = 2 * m1 + m2 - m2 * std::cos(2 * D);
    const double a1 = (-g * (2 * m1 + m2) * std::sin(t1) - m2 * g * std::sin(t1 - 2 * t2) -
                       2 * std::sin(D) * m2 * (w2 * w2 * l2 + w1 * w1 * l1 * std::cos(D))) /
                      (l1 * den);
    const double a2 = 2 * std::sin(D) *
                      (w1 * w1 * l1 * (m1 + m2) + g * (m1 + m2) * std::cos(t1) +
                       w2 * w2 * l2 * m2 * std::cos(D)) /
                      (l2 * den);
    return {a1, a2};
  }
};

TEST(DynamicsRuntimeModel, ResolvesKernelsAndChecksShapes) {
  toy::PlanarTree tree(toy::biped());
  DynamicModel m(tree, {2, {"heel1", "toe1", "heel2", "toe2"}, {}});
  EXPECT_EQ(m.nq(), 7);
  EXPECT_EQ(m.ncontacts(), 4);
  EXPECT_EQ(m.nloop_rows(), 0);
  EXPECT_EQ(m.nactuators(), 4);
  EXPECT_EQ(m.contact("toe2"), 3);
  EXPECT_EQ(m.coordinate("q_leg2"), 5);
  try {
    m.contact("knee");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "model 'toy_biped' has no contact 'knee' (contacts: heel1, toe1, heel2, toe2)");
  }
  try {
    m.check(ContactSet{{1, 1}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "model 'toy_biped': contact 'toe1' listed twice in a contact set");
  }
  // a kernel model without the bias kernel is refused with the kernel named
  toy::CartesianDoublePendulum cart(1, 1, 1, 1);
  EXPECT_NO_THROW(DynamicModel{cart});
  EXPECT_THROW(DynamicModel(tree, {2, {"only one"}, {}}), std::runtime_error);
}

TEST(DynamicsRuntimeModel, ToyTreeMatchesTheTextbookDoublePendulum) {
  const double m1 = 1.3, m2 = 0.7, l1 = 0.9, l2 = 0.6, g = 9.81;
  toy::PlanarTree tree(toy::double_pendulum(m1, m2, l1, l2));
  DynamicModel m(tree);
  const VectorXd p = m.default_params();
  const double t1 = 0.4, t2 = -0.9, w1 = 1.1, w2 = -0.3;  // from the vertical
  const VectorXd q = vec({t1 - M_PI / 2, t2 - t1}), qd = vec({w1, w2 - w1});
  const ForwardDynamics fd = forward_dynamics(m, q, qd, VectorXd::Zero(2), p);
  const auto [a1, a2] = Textbook{m1, m2, l1, l2, g}.accelerations(t1, t2, w1, w2);
  EXPECT_NEAR(fd.qdd[0], a1, 1e-12);
  EXPECT_NEAR(fd.qdd[1], a2 - a1, 1e-12);
  // Christoffel matrix: C qd + G = h and Mdot - 2 C skew-symmetric (Mdot by central difference)
  const MatrixXd C = m.coriolis_matrix(q, qd, p);
  EXPECT_LT((C * qd + m.gravity(q, p) - m.bias(q, qd, p)).norm(), 1e-12);
  const double e = 1e-6;
  const MatrixXd Mdot = (m.mass_matrix(q + e * qd, p) - m.mass_matrix(q - e * qd, p)) / (2 * e);
  const MatrixXd S = Mdot - 2 * C;
  EXPECT_LT((S + S.transpose()).norm(), 1e-8);
  EXPECT_NEAR(m.kinetic_energy(q, qd, p), 0.5 * qd.dot(m.mass_matrix(q, p) * qd), 1e-14);
}

TEST(DynamicsRuntimeForward, KktMatchesTheHandSolvedCartesianDoublePendulum) {
  const double m1 = 1.3, m2 = 0.7, l1 = 0.9, l2 = 0.6, g = 9.81;
  toy::CartesianDoublePendulum cart(m1, m2, l1, l2, g);
  DynamicModel m(cart);
  const double t1 = 0.4, t2 = -0.9, w1 = 1.1, w2 = -0.3;
  const Eigen::Vector2d u1(std::sin(t1), -std::cos(t1)), u2(std::sin(t2), -std::cos(t2));
  const Eigen::Vector2d n1(std::cos(t1), std::sin(t1)), n2(std::cos(t2), std::sin(t2));
  VectorXd q(4), qd(4);
  q << l1 * u1, l1 * u1 + l2 * u2;
  qd << l1 * w1 * n1, l1 * w1 * n1 + l2 * w2 * n2;
  const ForwardDynamics fd = forward_dynamics(m, q, qd, VectorXd::Zero(4), m.default_params());

  const auto [a1, a2] = Textbook{m1, m2, l1, l2, g}.accelerations(t1, t2, w1, w2);
  const Eigen::Vector2d acc1 = l1 * (a1 * n1 - w1 * w1 * u1);
  const Eigen::Vector2d acc2 = acc1 + l2 * (a2 * n2 - w2 * w2 * u2);
  EXPECT_LT((fd.qdd.head(2) - acc1).norm(), 1e-12);
  EXPECT_LT((fd.qdd.tail(2) - acc2).norm(), 1e-12);
  // rod tensions by hand: mass 2 feels -T2 u2 and gravity; mass 1 also +T2 u2
  const Eigen::Vector2d gv(0, -g);
  const double T2 = -m2 * (acc2 - gv).dot(u2);
  const double T1 = -(m1 * (acc1 - gv) - T2 * u2).dot(u1);
  EXPECT_GT(T1, 0);
  // Phi = (|p|^2 - l^2)/2 has gradient along the rod: lambda_i = -T_i / l_i
  EXPECT_NEAR(fd.loop_forces[0], -T1 / l1, 1e-11);
  EXPECT_NEAR(fd.loop_forces[1], -T2 / l2, 1e-11);
  EXPECT_EQ(fd.rank, 2);
  EXPECT_EQ(fd.redundant(), 0);
  EXPECT_LT(fd.constraint_residual, 1e-12);
}

TEST(DynamicsRuntimeForward, FlatFootIsRedundantButSolved) {
  toy::PlanarTree tree(toy::biped());
  DynamicModel m(tree);
  const VectorXd p = m.default_params();
  const double a = 0.2;
  const VectorXd q = toy::biped_pose(0, 0.8 * std::cos(a) + 0.08, -a, 0, 0.3, 0.2);
  const ContactSet flat{{0, 1}};
  ASSERT_LT(m.contact_positions(q, p).col(1).head(2).cwiseAbs().maxCoeff(), 1e-15);
  // a velocity the foot allows, and some torques
  const MatrixXd J = m.stack(q, VectorXd(), p, flat).J;
  const Eigen::FullPivLU<MatrixXd> lu(J);
  const VectorXd qd = lu.kernel() * VectorXd::LinSpaced(lu.kernel().cols(), 0.5, -0.7);
  const VectorXd tau = selection_matrix(7, {3, 4, 5, 6}) * vec({5, -2, 3, 1});
  const ForwardDynamics fd = forward_dynamics(m, q, qd, tau, p, flat);
  EXPECT_EQ(fd.constraint_rows, 4);
  EXPECT_EQ(fd.rank, 3);
  EXPECT_EQ(fd.redundant(), 1);
  EXPECT_LT(fd.constraint_residual, 1e-12);
  ASSERT_EQ(fd.contact_forces.size(), 2u);
  // the equations of motion hold with the reported forces
  VectorXd lambda(4);
  lambda << fd.contact_forces[0].force, fd.contact_forces[1].force;
  const VectorXd eom =
      m.mass_matrix(q, p) * fd.qdd + m.bias(q, qd, p) - tau - J.transpose() * lambda;
  EXPECT_LT(eom.norm(), 1e-10);
  // the split of the tangential force between heel and toe is the minimum-norm one: equal
  EXPECT_NEAR(fd.contact_forces[0].tangential[0], fd.contact_forces[1].tangential[0], 1e-9);
  EXPECT_EQ(fd.contact_forces[1].contact, 1);
  EXPECT_EQ(fd.contact_forces[1].normal, fd.contact_forces[1].force[1]);
}

TEST(DynamicsRuntimeInverse, RoundTripsForwardDynamicsOfTheBipedAndFourBar) {
  {
    toy::PlanarTree tree(toy::biped());
    DynamicModel m(tree);
    const VectorXd p = m.default_params();
    const double a = 0.25;
    const VectorXd q = toy::biped_pose(0.1, 0.8 * std::cos(a) + 0.08, -a, 0, 0.4, 0.1);
    const ContactSet flat{{0, 1}};
    const MatrixXd J = m.stack(q, VectorXd(), p, flat).J;
    const Eigen::FullPivLU<MatrixXd> lu(J);
    const VectorXd qd = lu.kernel() * VectorXd::LinSpaced(lu.kernel().cols(), -0.3, 0.8);
    const VectorXd u = vec({12, -4, 7, 2});
    const MatrixXd B = m.actuation_matrix(q, p);
    const ForwardDynamics fd = forward_dynamics(m, q, qd, B * u, p, flat);
    const InverseDynamics id = inverse_dynamics(m, q, qd, fd.qdd, p, B, flat);
    EXPECT_TRUE(id.exact) << id.message;
    EXPECT_LT((id.u - u).norm(), 1e-9);
    EXPECT_EQ(id.unknowns, 8);
    EXPECT_EQ(id.rank, 7);
    for (int i = 0; i < 2; ++i)
      EXPECT_LT((id.contact_forces[i].force - fd.contact_forces[i].force).norm(), 1e-8);
    EXPECT_NE(id.message.find("minimum-norm"), std::string::npos) << id.message;
  }
  {
    toy::PlanarTree tree(toy::four_bar(1.0, 2.5, 2.0, 2.5));
    DynamicModel m(tree);
    const VectorXd p = m.default_params();
    // an assembled configuration: solve the loop for coupler and rocker by circle intersection
    const double q1 = 0.7, a = 1.0, b = 2.5, c = 2.0, d = 2.5;
    const Eigen::Vector2d A(a * std::cos(q1), a * std::sin(q1)), D(d, 0);
    const double dist = (D - A).norm(), x = (b * b - c * c + dist * dist) / (2 * dist);
    const Eigen::Vector2d e = (D - A) / dist, nrm(-e.y(), e.x());
    const Eigen::Vector2d Bp = A + x * e + std::sqrt(b * b - x * x) * nrm;
    const double th2 = std::atan2(Bp.y() - A.y(), Bp.x() - A.x());
    const double th3 = std::atan2(D.y() - Bp.y(), D.x() - Bp.x());
    const VectorXd q = vec({q1, th2 - q1, th3 - th2});
    ASSERT_LT(m.constraints(q, p).norm(), 1e-12);
    const MatrixXd J = m.constraint_jacobian(q, p);
    const VectorXd qd = Eigen::FullPivLU<MatrixXd>(J).kernel() * 1.7;
    const ForwardDynamics fd = forward_dynamics(m, q, qd, vec({3.0, 0, 0}), p);
    EXPECT_EQ(fd.rank, 2);
    const InverseDynamics id = inverse_dynamics(m, q, qd, fd.qdd, p, std::vector<int>{0});
    EXPECT_TRUE(id.exact) << id.message;
    EXPECT_NEAR(id.u[0], 3.0, 1e-9);
    EXPECT_LT((id.loop_forces - fd.loop_forces).norm(), 1e-8);
  }
}

TEST(DynamicsRuntimeInverse, ReportsMotionTheActuatorsCannotProduce) {
  toy::PlanarTree tree(toy::chain({0.5, 0.4, 0.3}, {1, 1, 1}));
  DynamicModel m(tree);
  const VectorXd q = vec({-1.2, 0.3, 0.2}), qd = vec({0.1, 0.2, -0.1}), qdd = vec({1, -2, 3});
  const InverseDynamics id =
      inverse_dynamics(m, q, qd, qdd, m.default_params(), std::vector<int>{0});
  EXPECT_FALSE(id.exact);
  EXPECT_GT(id.residual, 0.1);
  EXPECT_EQ(id.message.rfind("not producible by the actuators and constraints: residual ", 0), 0u)
      << id.message;
  EXPECT_THROW(selection_matrix(3, {3}), std::invalid_argument);
}

// Static stance (qd = qdd = 0): the centre of pressure lies under the centre of mass.
double com_x(const toy::PlanarTree& tree, const VectorXd& q) {
  const auto& c = tree.config();
  double mx = c.base_mass * q[0], mass = c.base_mass;
  for (int b = 0; b < static_cast<int>(c.bodies.size()); ++b) {
    mx += c.bodies[b].mass * tree.point(b, c.bodies[b].com, q).x.x();
    mass += c.bodies[b].mass;
  }
  return mx / mass;
}

TEST(DynamicsRuntimeZmp, SymmetricDoubleStanceHasTheCopUnderTheCom) {
  toy::PlanarTree tree(toy::biped());
  DynamicModel m(tree);
  const VectorXd p = m.default_params();
  const double a = 0.3, mass = 10 + 20 + 2 * 5 + 2 * 1;
  const VectorXd q = toy::biped_pose(0, 0.8 * std::cos(a) + 0.08, a, 0, -a, 0);
  const ContactSet all{{0, 1, 2, 3}};
  const VectorXd zero = VectorXd::Zero(7);
  const InverseDynamics id = inverse_dynamics(m, q, zero, zero, p, m.actuation_matrix(q, p), all);
  ASSERT_TRUE(id.exact) << id.message;
  const GroundWrench both = ground_wrench(m, q, p, id.contact_forces);
  EXPECT_NEAR(both.normal, mass * 9.81, 1e-9);
  EXPECT_NEAR(both.force[0], 0, 1e-9);
  EXPECT_NEAR(both.cop[0], 0, 1e-12);
  EXPECT_NEAR(com_x(tree, q), 0, 1e-15);
  EXPECT_TRUE(both.inside) << both.message;
  // the mirror-symmetric stance loads the feet equally, each with its own CoP at its ankle
  const GroundWrench foot1 = ground_wrench(m, q, p, id.contact_forces, {0, 1});
  const GroundWrench foot2 = ground_wrench(m, q, p, id.contact_forces, {2, 3});
  EXPECT_NEAR(foot1.normal, foot2.normal, 1e-9);
  EXPECT_NEAR(foot1.cop[0], -foot2.cop[0], 1e-9);
}

TEST(DynamicsRuntimeZmp, SingleFlatFootCopFollowsTheComAndFlagsPulling) {
  toy::PlanarTree tree(toy::biped());
  DynamicModel m(tree);
  const VectorXd p = m.default_params();
  const VectorXd zero = VectorXd::Zero(7);
  const ContactSet flat{{0, 1}};
  for (double lean : {0.02, -0.05, 0.4}) {
    const VectorXd q = toy::biped_pose(0, 0.8 * std::cos(lean) + 0.08, -lean, 0, 0.2, 0.1);
    const InverseDynamics id =
        inverse_dynamics(m, q, zero, zero, p, m.actuation_matrix(q, p), flat);
    ASSERT_TRUE(id.exact) << id.message;
    const GroundWrench w = ground_wrench(m, q, p, id.contact_forces);
    EXPECT_NEAR(w.cop[0], com_x(tree, q), 1e-12) << "lean " << lean;
    const Eigen::MatrixXd pos = m.contact_positions(q, p);
    const bool over_foot = com_x(tree, q) >= pos(0, 0) && com_x(tree, q) <= pos(1, 0);
    EXPECT_EQ(w.inside, over_foot) << "lean " << lean << ": " << w.message;
    if (!over_foot) {
      EXPECT_NE(w.message.find("pulls on the ground"), std::string::npos) << w.message;
    }
  }
}

TEST(DynamicsRuntimeKkt, LeastSquaresHandlesEmptyAndRankDeficientSystems) {
  MatrixXd A(3, 2);
  A << 1, 2, 2, 4, 3, 6;  // rank 1
  const LeastSquares ls = solve_least_squares(A, vec({1, 2, 3}));
  EXPECT_EQ(ls.rank, 1);
  EXPECT_LT(ls.residual, 1e-14);
  EXPECT_NEAR(ls.x[0] * 2, ls.x[1], 1e-14);  // minimum norm: along (1, 2)
  const KktSolution k =
      solve_kkt(MatrixXd::Identity(2, 2), MatrixXd(0, 2), vec({1, 2}), VectorXd(0));
  EXPECT_EQ(k.x, vec({1, 2}));
  EXPECT_THROW(solve_kkt(-MatrixXd::Identity(2, 2), MatrixXd(0, 2), vec({1, 2}), VectorXd(0)),
               std::runtime_error);
}

}  // namespace
}  // namespace sinew
