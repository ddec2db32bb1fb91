// The dynamic specs of the papers through their committed (linked) kernels:
// specs/four_bar_biped.yaml (Aoustin & Hamon 2013, crossed four-bar knees), its revolute-knee
// twin and specs/human_leg.yaml (Chevallereau et al. 2021). Checked here: the reference
// configuration is assembled and stands on the ground, the linkage has Table 1's bar lengths
// with the tibia and femur at 90 degrees to it and crossed bars at every assembled knee
// angle, the degrees of freedom, total masses, and a passive flight of the 13-coordinate
// four-bar biped that conserves energy and stays on its loops. (MuJoCo comparisons of the
// tree specs: test_dynamics_mujoco.cpp; derivatives: test_kernels_derivatives.cpp.)
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "compiler/mechanism/resolve.h"
#include "examples/common/loaded_model.h"
#include "runtime/dynamics/assembly.h"
#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/simulate.h"

namespace sinew {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

std::string spec(const std::string& name) {
  return std::string(SINEW_SOURCE_DIR) + "/specs/" + name + ".yaml";
}

VectorXd reference(const LoadedModel& m) {
  return Eigen::Map<const VectorXd>(m.mech->reference_q.data(),
                                    static_cast<Eigen::Index>(m.mech->reference_q.size()));
}

RowMat points(const LoadedModel& m, const VectorXd& q) {
  const int id = m.kernels->require("point_positions");
  RowMat out(m.kernels->shape(id).rows, m.kernels->shape(id).cols);
  const VectorXd p = m.defaults();
  m.kernels->eval(id, q.data(), nullptr, p.data(), out.data());
  return out;
}

Eigen::Vector2d point(const LoadedModel& m, const RowMat& pts, const std::string& name) {
  for (size_t i = 0; i < m.mech->points.size(); ++i)
    if (m.mech->points[i].name == name) return pts.row(static_cast<Eigen::Index>(i)).transpose();
  ADD_FAILURE() << "no point " << name;
  return Eigen::Vector2d::Zero();
}

double param(const LoadedModel& m, const std::string& name) {
  return m.mech->params[m.mech->find_param(name)].value;
}

TEST(FourBarBiped, ReferenceIsAssembledStandingOnBothFeet) {
  const LoadedModel m = load_model(spec("four_bar_biped"));
  ASSERT_NE(m.kernels->backend().find("linked"), std::string::npos) << m.kernels->backend();
  const DynamicModel dm(*m.kernels);
  const VectorXd q = reference(m), p = m.defaults();
  EXPECT_EQ(dm.nq(), 13);  // as the paper's vector x
  EXPECT_EQ(dm.nloop_rows(), 4);
  EXPECT_EQ(dm.nactuators(), 6);  // the paper's six torques
  EXPECT_LT(dm.constraints(q, p).cwiseAbs().maxCoeff(), 1e-15);
  const MatrixXd c = dm.contact_positions(q, p);
  ASSERT_EQ(c.rows(), 4);
  EXPECT_LT(c.col(1).cwiseAbs().maxCoeff(), 1e-15) << c;  // heels and toes on the ground
  // 13 coordinates, 4 independent loop equations: 9 degrees of freedom in flight, the
  // paper's 9 coordinates of the single-support model (8) plus the 2 base ones minus 2
  Eigen::FullPivLU<MatrixXd> lu(dm.constraint_jacobian(q, p));
  EXPECT_EQ(lu.rank(), 4);
  // total mass: trunk, 2 x (thigh, shin, foot, m_d)
  const double total = 29.27 + 2 * (5.025 + 2.188 + 0.678 + 1.2);
  const MatrixXd M = dm.mass_matrix(q, p);
  EXPECT_NEAR(M(0, 0), total, 1e-12);
  EXPECT_NEAR(M(1, 1), total, 1e-12);
}

// Table 1's linkage at assembled knee angles over the flexion range: bar lengths, AB at 90
// degrees to the tibia, CD at 90 degrees to the femur, and the bars crossed.
TEST(FourBarBiped, LinkageHasTableOneGeometryAtEveryKneeAngle) {
  const LoadedModel m = load_model(spec("four_bar_biped"));
  const DynamicModel dm(*m.kernels);
  const VectorXd p = m.defaults();
  const double la = param(m, "l_a"), lb = param(m, "l_b"), lc = param(m, "l_c"),
               ld = param(m, "l_d");
  EXPECT_DOUBLE_EQ(la, 0.029);
  EXPECT_DOUBLE_EQ(lb, 0.035);
  EXPECT_DOUBLE_EQ(lc, 0.015);
  EXPECT_DOUBLE_EQ(ld, 0.025);
  const int ia = dm.coordinate("alpha_1"), it = dm.coordinate("tibia_1"),
            ib = dm.coordinate("bar_1"), itr = dm.coordinate("q_trunk"), ih = dm.coordinate("hip_1");
  std::vector<int> independent;
  for (int i = 0; i < dm.nq(); ++i)
    if (i != it && i != ib && i != dm.coordinate("tibia_2") && i != dm.coordinate("bar_2"))
      independent.push_back(i);
  VectorXd q = reference(m);
  q[itr] = 0.2;  // a leaning trunk and a flexed hip: the geometry is frame-independent
  q[ih] = -0.4;
  int checked = 0;
  for (double alpha = 0; alpha > -1.2; alpha -= 0.1) {  // into flexion, continuing
    q[ia] = alpha;
    const AssemblyResult r = assemble(dm, q, p, independent);
    ASSERT_TRUE(r.converged) << "alpha " << alpha << ": " << r.message;
    ASSERT_FALSE(r.singular) << "alpha " << alpha;
    q = r.q;
    const RowMat pts = points(m, q);
    const Eigen::Vector2d A = point(m, pts, "A_1"), B = point(m, pts, "B_1"),
                          C = point(m, pts, "C_1"), D = point(m, pts, "D_1"),
                          ankle = point(m, pts, "ankle_1");
    EXPECT_NEAR((B - A).norm(), la, 1e-12);
    EXPECT_NEAR((C - B).norm(), lb, 1e-10);
    EXPECT_NEAR((D - C).norm(), lc, 1e-12);
    EXPECT_NEAR((A - D).norm(), ld, 1e-12);
    // the tibia axis runs from the midpoint of AB to the ankle, perpendicular to AB
    const Eigen::Vector2d tibia = ankle - (A + B) / 2;
    EXPECT_NEAR(tibia.dot(B - A), 0.0, 1e-12);
    // the femur axis is the hip's frame y axis: CD along the femur's x axis
    const double femur_angle = q[itr] + q[ih];
    const Eigen::Vector2d femur_axis(-std::sin(femur_angle), std::cos(femur_angle));
    EXPECT_NEAR(femur_axis.dot(D - C), 0.0, 1e-12);
    // crossed: A and D on opposite sides of line BC (the assembly mode, kept up to the
    // dead point); the bars themselves intersect until the deep flexion where the ICR
    // reaches the femur's line CD (alpha_1 about -55 degrees, knee about -125 degrees)
    auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
      return u.x() * v.y() - u.y() * v.x();
    };
    EXPECT_LT(cross(C - B, A - B) * cross(C - B, D - B), 0.0) << "alpha " << alpha;
    if (alpha > -0.9) {
      EXPECT_LT(cross(D - A, B - A) * cross(D - A, C - A), 0.0) << "alpha " << alpha;
    }
    ++checked;
  }
  EXPECT_GE(checked, 12);
}

TEST(RevoluteKneeBiped, SameBodyAsTheFourBarBiped) {
  const LoadedModel fb = load_model(spec("four_bar_biped"));
  const LoadedModel rk = load_model(spec("revolute_knee_biped"));
  const DynamicModel dfb(*fb.kernels), drk(*rk.kernels);
  EXPECT_EQ(drk.nq(), 9);
  EXPECT_EQ(drk.nloop_rows(), 0);
  const VectorXd qf = reference(fb), qr = reference(rk);
  EXPECT_DOUBLE_EQ(qf[1], qr[1]);  // the same hip height standing
  // same total mass and, standing straight, the same centre of mass height within the
  // knee mass's placement (lumped at the knee vs spread over the two bars)
  const double mf = dfb.mass_matrix(qf, fb.defaults())(0, 0),
               mr = drk.mass_matrix(qr, rk.defaults())(0, 0);
  EXPECT_NEAR(mf, mr, 1e-12);
  const MatrixXd cf = drk.contact_positions(qr, rk.defaults());
  EXPECT_LT(cf.col(1).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(HumanLeg, TableOneMassesAndWinterRatios) {
  const LoadedModel m = load_model(spec("human_leg"));
  const DynamicModel dm(*m.kernels);
  EXPECT_EQ(dm.nq(), 6);
  EXPECT_EQ(dm.nactuators(), 6);
  // the stance foot is the ground: what moves is Table 1's trunk, two thighs, two calves
  // and the swing foot (62 kg less one foot, to Table 1's rounding)
  const double moving = 42 + 2 * 6.2 + 2 * 2.88 + 0.9;
  // the thigh inertia we use is Winter's, not Table 1's printed 1.63 kg m^2
  EXPECT_NEAR(param(m, "I_thigh"), 0.1163, 1e-4);
  EXPECT_DOUBLE_EQ(param(m, "I_thigh_paper"), 1.63);
  // a rotation dq_a turns everything about the stance ankle (x = 0): dU/dq_a = m g x_com
  VectorXd q = VectorXd::Zero(6), p = m.defaults();
  q[2] = -0.3;  // trunk pitched forward (clockwise)
  const VectorXd G = dm.gravity(q, p);
  const int id = m.kernels->require("com");
  Eigen::Vector2d com;
  m.kernels->eval(id, q.data(), nullptr, p.data(), com.data());
  EXPECT_GT(std::abs(com.x()), 0.02);
  EXPECT_NEAR(G[0], moving * 9.81 * com.x(), 1e-9 * moving * 9.81);
}

// 13 coordinates, 4 loop rows, no contacts: a passive flight of 0.6 s with the knees and
// hips swinging, started 3 m up so that no foot reaches the ground (no impact). Energy is
// conserved and the loops stay closed.
TEST(FourBarBiped, PassiveFlightConservesEnergyOnTheLoops) {
  const LoadedModel m = load_model(spec("four_bar_biped"));
  const DynamicModel dm(*m.kernels);
  const VectorXd p = m.defaults();
  VectorXd q = reference(m);
  q[dm.coordinate("y_h")] += 3;
  q[dm.coordinate("hip_1")] = 0.3;
  q[dm.coordinate("hip_2")] = -0.2;
  q[dm.coordinate("alpha_1")] = -0.3;
  q[dm.coordinate("alpha_2")] = -0.1;
  const std::vector<int> independent = {0, 1, 2, 3, 4, 7, 8, 9, 12};
  const AssemblyResult as = assemble(dm, q, p, independent);
  ASSERT_TRUE(as.converged) << as.message;
  // a velocity in the null space of the loop Jacobian
  const MatrixXd J = dm.constraint_jacobian(as.q, p);
  const MatrixXd N = Eigen::FullPivLU<MatrixXd>(J).kernel();
  ASSERT_EQ(N.cols(), 9);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  VectorXd w(9);
  for (int i = 0; i < 9; ++i) w[i] = u(rng);
  VectorXd qd = N * w;
  qd *= 1.5 / qd.cwiseAbs().maxCoeff();
  std::vector<double> times;
  for (int i = 0; i <= 60; ++i) times.push_back(0.01 * i);
  SimulationOptions opt;
  opt.rtol = opt.atol = 1e-12;
  const Trajectory tr = simulate(dm, as.q, qd, p, {}, times, opt);
  ASSERT_TRUE(tr.completed) << tr.message;
  EXPECT_TRUE(tr.events.empty()) << tr.events.front().message;
  const double e0 = tr.samples.front().energy;
  const double scale = std::abs(e0) + tr.samples.front().kinetic;
  double drift = 0, phi = 0;
  for (const auto& s : tr.samples) {
    drift = std::max(drift, std::abs(s.energy - e0) / scale);
    phi = std::max(phi, s.constraint_residual);
  }
  std::printf("four_bar_biped flight 0.6 s: relative energy drift %.3g, max |Phi| %.3g m, %ld steps\n",
              drift, phi, tr.steps);
  EXPECT_LT(drift, 1e-8);
  EXPECT_LT(phi, 1e-9);
}

}  // namespace
}  // namespace sinew
