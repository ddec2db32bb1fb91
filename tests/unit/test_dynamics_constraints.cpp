// Loop constraints, contacts and the actuation matrix on hand-built mechanisms:
//   - a planar four-bar (crank, coupler, rocker; the coupler's end closes on the rocker):
//     Phi = 0 at an assembled configuration computed here by intersecting two circles,
//     J_Phi against central differences, constraint_bias against the rate of J qd along a
//     trajectory; an orientation (weld) loop against the sum of joint angles;
//   - contacts: positions against hand-written forward kinematics, Jacobian and bias;
//   - a spatial loop with orientation: |Phi_position| = distance of the two points, J, bias;
//   - Auto mode emits the dynamics kernels for a mechanism with loops.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "compiler/codegen/jit.h"
#include "test_dynamics_models.h"

namespace sinew::testing {
namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vecd = std::vector<double>;

Mat eval(const KernelModel& m, const std::string& k, const Vecd& q, const Vecd& qd) {
  const int id = m.require(k);
  Mat out(m.shape(id).rows, m.shape(id).cols);
  m.eval(id, q.data(), qd.data(), nullptr, out.data());
  return out;
}

Vecd axpy(const Vecd& x, double a, const Vecd& y) {
  Vecd r = x;
  for (size_t i = 0; i < r.size(); ++i) r[i] += a * y[i];
  return r;
}

void expect_close(const Mat& a, const Mat& b, double tol, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  if (b.size() == 0) return;
  const double scale = 1 + b.cwiseAbs().maxCoeff();
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol * scale) << what << "\n" << a << "\nvs\n" << b;
}

std::shared_ptr<KernelModel> jit(const KernelSet& ks) {
  JitOptions jo;
  jo.cache_dir = std::string(SINEW_TEST_CACHE_DIR) + "/jit";
  jo.extra_flags = {"-O0"};  // the kernels are checked, not timed: compile quickly
  return jit_compile(ks, jo);
}

// d f/dq by central differences (f a column kernel)
Mat fd_jacobian(const KernelModel& m, const std::string& f, const Vecd& q, const Vecd& qd) {
  const Mat f0 = eval(m, f, q, qd);
  Mat j(f0.size(), q.size());
  for (size_t k = 0; k < q.size(); ++k) {
    Vecd e(q.size(), 0.0);
    e[k] = 1e-6;
    const Mat d = (eval(m, f, axpy(q, 1, e), qd) - eval(m, f, axpy(q, -1, e), qd)) / 2e-6;
    j.col(k) = Eigen::Map<const Eigen::VectorXd>(d.data(), d.size());
  }
  return j;
}

// J, and Jdot qd as the rate of J(q(t)) qd(t) minus J qdd along a trajectory
void check_derivatives(const KernelModel& m, const std::string& f, const std::string& jac,
                       const std::string& bias, const Vecd& q, const Vecd& qd, const Vecd& qdd) {
  const Mat j = eval(m, jac, q, qd);
  expect_close(j, fd_jacobian(m, f, q, qd), 1e-8, jac);
  const double h = 1e-5;
  const Vecd qp = axpy(axpy(q, h, qd), h * h / 2, qdd), qm = axpy(axpy(q, -h, qd), h * h / 2, qdd);
  const Eigen::VectorXd vp = Eigen::Map<const Eigen::VectorXd>(axpy(qd, h, qdd).data(), q.size());
  const Eigen::VectorXd vm = Eigen::Map<const Eigen::VectorXd>(axpy(qd, -h, qdd).data(), q.size());
  const Mat rate = (eval(m, jac, qp, qd) * vp - eval(m, jac, qm, qd) * vm) / (2 * h);
  const Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(qdd.data(), q.size());
  expect_close(rate, j * a + eval(m, bias, q, qd), 1e-7, bias);
}

// ---- the four-bar ------------------------------------------------------------------------

const double l1 = 0.3, l2 = 0.8, l3 = 0.6, ground_length = 0.7;

TestModel four_bar() {
  TestModel t;
  t.name = "four_bar";
  auto link = [&](const std::string& name, int parent, V3 at, double length) {
    TestBody b;
    b.name = name;
    b.parent = parent;
    b.at = at;
    b.mass = 1;
    b.com = {length / 2, 0, 0};
    b.inertia[8] = length * length / 12;
    t.bodies.push_back(b);
  };
  link("crank", 0, {0, 0, 0}, l1);
  link("coupler", 1, {l1, 0, 0}, l2);
  link("rocker", 0, {ground_length, 0, 0}, l3);
  Loop loop;
  loop.name = "close";
  loop.a = point_ref(2, {l2, 0, 0}, 2);
  loop.b = point_ref(3, {l3, 0, 0}, 2);
  t.loops.push_back(loop);
  Contact tip;
  tip.name = "tip";
  tip.point = point_ref(2, {0.5 * l2, 0.1, 0}, 2);
  t.contacts.push_back(tip);
  t.actuated = {"crank"};
  return t;
}

// crank angle -> assembled (crank, coupler, rocker) angles, the elbow-up branch
Vecd assemble(double crank) {
  const Eigen::Vector2d a(l1 * std::cos(crank), l1 * std::sin(crank)), d(ground_length, 0);
  const double dist = (d - a).norm();
  const double along = (l2 * l2 - l3 * l3 + dist * dist) / (2 * dist);
  const double up = std::sqrt(l2 * l2 - along * along);
  const Eigen::Vector2d u = (d - a) / dist, nrm(-u.y(), u.x());
  const Eigen::Vector2d b = a + along * u + up * nrm;
  const double coupler = std::atan2(b.y() - a.y(), b.x() - a.x());
  return {crank, coupler - crank, std::atan2(b.y() - d.y(), b.x() - d.x())};
}

TEST(DynamicsConstraints, FourBar) {
  const Mechanism mech = to_mechanism(four_bar());
  BuildOptions opt;  // Auto: loops make it a dynamic model
  const KernelSet ks = derive_kernels(build_model(mech, opt));
  ASSERT_NE(ks.find("mass_matrix"), nullptr);
  ASSERT_NE(ks.find("constraints"), nullptr);
  EXPECT_EQ(ks.find("constraints")->rows(), 2);
  EXPECT_EQ(ks.find("constraint_jacobian")->cols(), 3);
  EXPECT_TRUE(ks.find("constraint_bias")->uses_qd);
  EXPECT_FALSE(ks.find("constraint_jacobian")->uses_qd);
  const auto m = jit(ks);
  std::mt19937 rng(5);
  for (double crank : {-2.0, -0.7, 0.1, 0.9, 2.4}) {
    const Vecd q = assemble(crank);
    const Vecd qd = {uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)};
    const Vecd qdd = {uniform(rng, -2, 2), uniform(rng, -2, 2), uniform(rng, -2, 2)};
    EXPECT_LE(eval(*m, "constraints", q, qd).cwiseAbs().maxCoeff(), 1e-14) << crank;
    // off the constraint manifold too
    check_derivatives(*m, "constraints", "constraint_jacobian", "constraint_bias", q, qd, qdd);
    const Vecd off = {q[0] + 0.2, q[1] - 0.3, q[2] + 0.1};
    check_derivatives(*m, "constraints", "constraint_jacobian", "constraint_bias", off, qd, qdd);

    // contact: hand-written forward kinematics of the tip
    const double a1 = q[0], a2 = q[0] + q[1];
    Mat tip(1, 2);
    tip << l1 * std::cos(a1) + 0.5 * l2 * std::cos(a2) - 0.1 * std::sin(a2),
        l1 * std::sin(a1) + 0.5 * l2 * std::sin(a2) + 0.1 * std::cos(a2);
    expect_close(eval(*m, "contact_positions", q, qd), tip, 1e-14, "contact_positions");
    check_derivatives(*m, "contact_positions", "contact_jacobian", "contact_bias", off, qd, qdd);
  }
  Mat b(3, 1);
  b << 1, 0, 0;
  expect_close(eval(*m, "actuation_matrix", {0, 0, 0}, {0, 0, 0}), b, 0, "actuation_matrix");
}

TEST(DynamicsConstraints, PlanarOrientationLoop) {
  std::mt19937 rng(6);
  TestModel t = planar_chain(rng, 4);  // q2 has offset 0.3, q3 turns about -z
  Loop weld;
  weld.name = "weld";
  weld.a = point_ref(1, {0.1, 0.2, 0}, 2);
  weld.b = point_ref(4, {0, 0.3, 0}, 2);
  weld.orientation = true;
  weld.angle_offset = 0.25;
  t.loops.push_back(weld);
  const Mechanism mech = to_mechanism(t);
  const auto m = jit(dynamics_kernels(mech, DynamicsMode::Off));
  for (int trial = 0; trial < 5; ++trial) {
    Vecd q(4), qd(4), qdd(4);
    for (int i = 0; i < 4; ++i) {
      q[i] = uniform(rng, -1, 1);
      qd[i] = uniform(rng, -1, 1);
      qdd[i] = uniform(rng, -1, 1);
    }
    const Mat phi = eval(*m, "constraints", q, qd);
    ASSERT_EQ(phi.rows(), 3);
    // theta_4 - theta_1 = (q2 + 0.3) - q3 + q4
    EXPECT_NEAR(phi(2, 0), q[1] + 0.3 - q[2] + q[3] - 0.25, 1e-14);
    check_derivatives(*m, "constraints", "constraint_jacobian", "constraint_bias", q, qd, qdd);
  }
}

TEST(DynamicsConstraints, SpatialLoopWithOrientation) {
  std::mt19937 rng(7);
  TestModel t = spatial_tree(rng);
  // r4 ends on the r1-r2-s3 branch, r7 on the r1-r5-w6 branch: common ancestor r1
  const V3 at_a = {0.1, -0.2, 0.3}, at_b = {0.2, 0.1, -0.1};
  Loop loop;
  loop.name = "ring";
  loop.a = point_ref(4, at_a, 3);
  loop.b = point_ref(7, at_b, 3);
  loop.orientation = true;
  t.loops.push_back(loop);
  for (const auto& [name, body, at] :
       {std::make_tuple("ca", 4, at_a), std::make_tuple("cb", 7, at_b)}) {
    Contact c;
    c.name = name;
    c.point = point_ref(body, at, 3);
    t.contacts.push_back(c);
  }
  const Mechanism mech = to_mechanism(t);
  const auto m = jit(dynamics_kernels(mech, DynamicsMode::Off));  // constraints only: quick JIT
  const size_t n = mech.coords.size();
  for (int trial = 0; trial < 5; ++trial) {
    Vecd q(n), qd(n), qdd(n);
    for (size_t i = 0; i < n; ++i) {
      q[i] = uniform(rng, -1, 1);
      qd[i] = uniform(rng, -1, 1);
      qdd[i] = uniform(rng, -1, 1);
    }
    const Mat phi = eval(*m, "constraints", q, qd), pos = eval(*m, "contact_positions", q, qd);
    ASSERT_EQ(phi.rows(), 6);
    EXPECT_NEAR(phi.topRows(3).norm(), (pos.row(1) - pos.row(0)).norm(), 1e-14);
    EXPECT_LE(phi.bottomRows(3).norm(), 1 + 1e-14);  // sin(angle) * unit axis
    check_derivatives(*m, "constraints", "constraint_jacobian", "constraint_bias", q, qd, qdd);
    check_derivatives(*m, "contact_positions", "contact_jacobian", "contact_bias", q, qd, qdd);
  }
  // the same point and orientation: the identical body closes on itself
  TestModel self = spatial_tree(rng);
  loop.a = point_ref(4, at_a, 3);
  loop.b = point_ref(4, at_a, 3);
  self.loops = {loop};
  const Mechanism mech_self = to_mechanism(self);
  const KernelSet ks_self = dynamics_kernels(mech_self);
  for (unsigned r = 0; r < 6; ++r) EXPECT_TRUE(ks_self.find("constraints")->value(r, 0).is_zero());
}

}  // namespace
}  // namespace sinew::testing
