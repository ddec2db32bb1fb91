// Runtime dynamics: plastic impact maps (both outcomes of a heel strike, the checks that
// pick one, energy never increasing) and the assembly of a four-bar's closure.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "runtime/dynamics/assembly.h"
#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/impact.h"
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

TEST(DynamicsRuntimeImpact, FallingPointMassStopsWithACompressiveImpulse) {
  toy::PlanarTree tree(toy::point_mass(2.0));
  DynamicModel m(tree);
  const VectorXd q = vec({0.3, 0}), qd = vec({0.5, -3});
  const ImpactOutcomes o = plastic_impact(m, q, qd, m.default_params(), ContactSet{{0}}, {});
  ASSERT_EQ(o.preferred, 0) << o.message;
  const ImpactResult& r = o.chosen();
  EXPECT_LT(r.qd_plus.norm(), 1e-15);
  ASSERT_EQ(r.contact_impulses.size(), 1u);
  EXPECT_NEAR(r.contact_impulses[0].normal, 6.0, 1e-12);          // m |v_y|
  EXPECT_NEAR(r.contact_impulses[0].tangential[0], -1.0, 1e-12);  // no slip: -m v_x
  EXPECT_NEAR(r.kinetic_before, 0.5 * 2 * (0.25 + 9), 1e-12);
  EXPECT_NEAR(r.kinetic_after, 0, 1e-15);
  EXPECT_EQ(r.message, "consistent");
  EXPECT_EQ(o.message, "outcome 1 of 1 (all stay) consistent");
}

// Single support on the flat foot 1 behind, the heel of foot 2 (ahead, toe up) striking.
struct HeelStrike {
  toy::PlanarTree tree{toy::biped()};
  DynamicModel m{tree};
  VectorXd p = m.default_params(), q;
  ContactSet stance{{0, 1}}, heel2{{2}};

  HeelStrike() {
    const double a = 0.25;
    q = toy::biped_pose(0, 0.8 * std::cos(a) + 0.08, -a, 0, 0.3, 0.3);
    // place the swing heel on the ground by turning the swing leg
    const AssemblyResult as = assemble(m, q, p, {0, 1, 2, 3, 4, 6}, heel2);
    EXPECT_TRUE(as.converged) << as.message;
    q = as.q;
  }
  // the stance-consistent velocity nearest to v
  VectorXd admissible(const VectorXd& v) const {
    const MatrixXd J = m.stack(q, VectorXd(), p, stance).J;
    return v - J.completeOrthogonalDecomposition().solve(VectorXd(J * v));
  }
  double heel2_vy(const VectorXd& qd) const { return (m.contact_jacobian(q, p) * qd)[5]; }
};

void expect_plastic(const DynamicModel& m, const VectorXd& q, const VectorXd& p,
                    const ImpactResult& r) {
  const MatrixXd J = m.stack(q, VectorXd(), p, r.held).J;
  EXPECT_LT((J * r.qd_plus).norm(), 1e-12);
  EXPECT_LT(r.constraint_residual, 1e-12);
  EXPECT_LE(r.kinetic_after, r.kinetic_before * (1 + 1e-13));
}

TEST(DynamicsRuntimeImpact, HeelStrikeOutcomesAreCheckedAndDissipative) {
  HeelStrike h;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0, 1);
  int seen[4] = {0, 0, 0, 0};  // preferred: none, lift-off, partial, stay
  int stay_consistent = 0;
  for (int trial = 0; trial < 200; ++trial) {
    VectorXd v(7);
    for (int i = 0; i < 7; ++i) v[i] = n(rng);
    const VectorXd qd = h.admissible(v);
    if (h.heel2_vy(qd) > -0.05) continue;  // the swing heel must strike
    const ImpactOutcomes o = plastic_impact(h.m, h.q, qd, h.p, h.heel2, h.stance);
    expect_plastic(h.m, h.q, h.p, o.lift_off());
    expect_plastic(h.m, h.q, h.p, o.stay());
    ASSERT_EQ(o.lift_off().contact_impulses.size(), 1u);
    ASSERT_EQ(o.lift_off().takeoff_velocity.size(), 2u);
    ASSERT_EQ(o.stay().contact_impulses.size(), 3u);
    EXPECT_TRUE(o.stay().takeoff_velocity.empty());
    EXPECT_EQ(o.stay().rank, 5);       // flat foot (3) + heel (2)
    EXPECT_EQ(o.stay().redundant, 1);  // heel and toe of the stance foot share one rigid body
    ASSERT_EQ(o.outcomes.size(), 4u);  // heel1 and toe1 each stay or leave
    for (const ImpactResult& r : o.outcomes) {
      expect_plastic(h.m, h.q, h.p, r);
      // the verdicts follow the sign checks exactly
      bool ok = true;
      for (const auto& f : r.contact_impulses) ok = ok && f.normal >= -1e-9;
      for (double vn : r.takeoff_velocity) ok = ok && vn >= -1e-9;
      EXPECT_EQ(r.consistent, ok) << r.message;
    }
    int first = -1;
    for (int i = 3; i >= 0; --i)
      if (o.outcomes[i].consistent) first = i;
    EXPECT_EQ(o.preferred, first);
    stay_consistent += o.stay().consistent;
    ++seen[o.preferred == -1 ? 0 : o.preferred == 0 ? 1 : o.preferred == 3 ? 3 : 2];
    // KE strictly drops: the heel had a velocity into the ground
    if (o.preferred >= 0) {
      EXPECT_LT(o.chosen().kinetic_after, o.chosen().kinetic_before);
    }
  }
  // the old foot lifts off or rolls onto its heel or toe; cases with no consistent outcome
  // (the striking heel itself would pull) are reported, not hidden
  EXPECT_GT(seen[1], 0);
  EXPECT_GT(seen[2], 0);
  EXPECT_GT(seen[1] + seen[2] + seen[3], seen[0]);
  std::cout << "heel strikes: " << seen[1] << " lift-off, " << seen[2] << " partial, " << seen[3]
            << " stay, " << seen[0] << " none; stay consistent " << stay_consistent << "\n";
}

TEST(DynamicsRuntimeImpact, KineticEnergyNeverIncreasesOverRandomVelocities) {
  HeelStrike h;
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0, 1);
  for (int trial = 0; trial < 50; ++trial) {
    VectorXd v(7);
    for (int i = 0; i < 7; ++i) v[i] = n(rng);
    const VectorXd qd = h.admissible(v);
    const ImpactOutcomes o = plastic_impact(h.m, h.q, qd, h.p, h.heel2, h.stance);
    expect_plastic(h.m, h.q, h.p, o.lift_off());
    expect_plastic(h.m, h.q, h.p, o.stay());
  }
  EXPECT_THROW(impact_map(h.m, h.q, VectorXd::Zero(7), h.p, h.stance, ContactSet{{1}}),
               std::invalid_argument);
}

// Four-bar with crank a, coupler b, rocker c, ground d: the coupler-rocker joint by circle
// intersection (upper branch).
Eigen::Vector2d knee(double q1, double a, double b, double c, double d) {
  const Eigen::Vector2d A(a * std::cos(q1), a * std::sin(q1)), D(d, 0);
  const double dist = (D - A).norm(), x = (b * b - c * c + dist * dist) / (2 * dist);
  const Eigen::Vector2d e = (D - A) / dist, nrm(-e.y(), e.x());
  return A + x * e + std::sqrt(std::max(0.0, b * b - x * x)) * nrm;
}

TEST(DynamicsRuntimeAssembly, FourBarClosesOnTheCircleIntersection) {
  const double a = 1.0, b = 2.5, c = 2.0, d = 2.5;
  toy::PlanarTree tree(toy::four_bar(a, b, c, d));
  DynamicModel m(tree);
  const VectorXd p = m.default_params();
  for (double q1 : {0.3, 1.5, 3.0, -2.0}) {
    const VectorXd guess = vec({q1, 1.0 - q1, -1.5});  // rough: coupler up-right, rocker down
    const AssemblyResult r = assemble(m, guess, p, {0});
    ASSERT_TRUE(r.converged) << r.message;
    EXPECT_EQ(r.q[0], q1);
    EXPECT_LT(r.residual, 1e-10);
    EXPECT_EQ(r.rank, 2);
    EXPECT_FALSE(r.singular);
    const Eigen::Vector2d B = tree.point(1, {b, 0}, r.q).x;
    EXPECT_LT((B - knee(q1, a, b, c, d)).norm(), 1e-9) << "q1 = " << q1;
    EXPECT_EQ(r.message.rfind("assembled in ", 0), 0u) << r.message;
  }
}

TEST(DynamicsRuntimeAssembly, ReportsUnreachableAndSingularClosures) {
  {
    // the rocker pivot out of reach: a + b + c < d
    toy::PlanarTree tree(toy::four_bar(1.0, 1.0, 1.0, 4.0));
    DynamicModel m(tree);
    const AssemblyResult r = assemble(m, vec({0.2, 0.1, 0.1}), m.default_params(), {0});
    EXPECT_FALSE(r.converged);
    // the best miss stretches coupler and rocker towards the pivot
    EXPECT_NEAR(r.residual, std::hypot(4.0 - std::cos(0.2), std::sin(0.2)) - 2.0, 1e-3);
    EXPECT_EQ(
        r.message.rfind("closure unreachable: the closest configuration found leaves |Phi| = ", 0),
        0u)
        << r.message;
    EXPECT_NE(r.message.find("worst row 'Phi 0'"), std::string::npos) << r.message;
  }
  {
    // coupler and rocker stretched into one line at q1 = pi: a dead point
    const double a = 1.0, b = 2.0, c = 1.5, d = 2.5;
    toy::PlanarTree tree(toy::four_bar(a, b, c, d));
    DynamicModel m(tree);
    AssemblyOptions opt;
    opt.solver.tol = 1e-9;
    opt.rank_tol = 1e-3;
    const AssemblyResult r =
        assemble(m, vec({M_PI, -M_PI + 0.05, -0.05}), m.default_params(), {0}, {}, opt);
    EXPECT_TRUE(r.converged) << r.message;
    EXPECT_TRUE(r.singular) << r.message;
    EXPECT_NE(r.message.find("the closure is singular there"), std::string::npos) << r.message;
  }
}

TEST(DynamicsRuntimeAssembly, OverDeterminedClosureUsesLeastSquares) {
  // the four-bar with its crank tip also required on the ground line y = 0
  toy::TreeConfig cfg = toy::four_bar(1.0, 2.5, 2.0, 2.5);
  cfg.contacts = {{"crank_tip", 0, {1.0, 0}}};
  toy::PlanarTree tree(cfg);
  DynamicModel m(tree);
  const VectorXd p = m.default_params();
  // nothing held: 3 equations, 3 unknowns, the crank goes flat
  const AssemblyResult sq = assemble(m, vec({0.3, 1.0, -1.5}), p, {}, ContactSet{{0}});
  ASSERT_TRUE(sq.converged) << sq.message;
  EXPECT_EQ(sq.equations, 3);
  EXPECT_EQ(sq.unknowns, 3);
  EXPECT_NEAR(std::sin(sq.q[0]), 0, 1e-10);
  // crank held flat: 3 equations for 2 unknowns, consistent, reported redundant
  const AssemblyResult flat = assemble(m, vec({0.0, 1.0, -1.5}), p, {0}, ContactSet{{0}});
  ASSERT_TRUE(flat.converged) << flat.message;
  EXPECT_NE(flat.message.find("1 redundant closure equations"), std::string::npos) << flat.message;
  // crank held at 1.2 rad: the tip height sin(1.2) is the least-squares miss
  const AssemblyResult over = assemble(m, vec({1.2, 0.5, -1.0}), p, {0}, ContactSet{{0}});
  EXPECT_EQ(over.unknowns, 2);
  EXPECT_FALSE(over.converged);
  EXPECT_NEAR(over.residual, std::sin(1.2), 1e-8);
  EXPECT_NE(over.message.find("worst row 'height of 'contact 0''"), std::string::npos)
      << over.message;
}

}  // namespace
}  // namespace sinew
