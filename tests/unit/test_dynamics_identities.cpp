// Identities of the dynamics kernels, on hand-built planar and spatial trees:
//   M symmetric positive definite, T = 1/2 qd^T M qd, Mdot - 2C skew (Mdot by central
//   differences along qd), h = C qd + dU/dq, h = d/dt(M qd) - dT/dq + dU/dq by differences,
//   com_velocity = com_jacobian qd, com_bias, angular_momentum_bias and the angular momentum
//   rates by differences along a trajectory, total_mass, momentum conservation without gravity, and the generated (JIT)
//   code against the interpreted GiNaC evaluation to 1e-12.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chrono>

#include "compiler/codegen/interpret.h"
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

Eigen::VectorXd as_vector(const Vecd& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), v.size());
}
Vecd axpy(const Vecd& x, double a, const Vecd& y) {  // x + a y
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

struct Compiled {
  Mechanism mech;
  KernelSet ks;
  std::shared_ptr<KernelModel> gen;
};

std::unique_ptr<Compiled> compile(const TestModel& t) {
  auto c = std::make_unique<Compiled>();
  c->mech = to_mechanism(t);
  c->ks = dynamics_kernels(c->mech);
  JitOptions jo;
  jo.cache_dir = std::string(SINEW_TEST_CACHE_DIR) + "/jit";
  jo.extra_flags = {"-O0"};  // the kernels are checked, not timed: compile quickly
  c->gen = jit_compile(c->ks, jo);
  return c;
}

// d/dt of kernel f along q(t) = q + t qd + t^2/2 qdd, qd(t) = qd + t qdd, at t = 0
Mat rate(const KernelModel& m, const std::string& f, const Vecd& q, const Vecd& qd, const Vecd& qdd,
         double h = 1e-5) {
  const Vecd qp = axpy(axpy(q, h, qd), h * h / 2, qdd), qm = axpy(axpy(q, -h, qd), h * h / 2, qdd);
  return (eval(m, f, qp, axpy(qd, h, qdd)) - eval(m, f, qm, axpy(qd, -h, qdd))) / (2 * h);
}

void draw(std::mt19937& rng, size_t n, Vecd& q, Vecd& qd, Vecd& qdd) {
  q.resize(n);
  qd.resize(n);
  qdd.resize(n);
  for (size_t i = 0; i < n; ++i) {
    q[i] = uniform(rng, -1.2, 1.2);
    qd[i] = uniform(rng, -1.5, 1.5);
    qdd[i] = uniform(rng, -1, 1);
  }
}

void check_identities(const TestModel& t, unsigned seed) {
  const std::unique_ptr<Compiled> c = compile(t);
  const KernelModel& m = *c->gen;
  const size_t n = c->mech.coords.size();
  const int dw = t.dim == 2 ? 1 : 3;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    Vecd q, qd, qdd;
    draw(rng, n, q, qd, qdd);
    const Eigen::VectorXd v = as_vector(qd), a = as_vector(qdd);
    const Mat mass = eval(m, "mass_matrix", q, qd);
    EXPECT_EQ((mass - mass.transpose()).cwiseAbs().maxCoeff(), 0.0) << "M exactly symmetric";
    EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat>(mass).eigenvalues().minCoeff(), 0) << "M > 0";
    expect_close(eval(m, "kinetic_energy", q, qd), Mat::Constant(1, 1, 0.5 * v.dot(mass * v)),
                 1e-12, "T = 1/2 qd' M qd");

    const Mat mdot = rate(m, "mass_matrix", q, qd, qdd);
    const Mat coriolis = eval(m, "coriolis_matrix", q, qd);
    const Mat skew = mdot - 2 * coriolis;
    expect_close(skew + skew.transpose(), Mat::Zero(n, n), 1e-7, "Mdot - 2C skew");
    EXPECT_LE(std::abs(v.dot(skew * v)), 1e-7 * (1 + mass.norm())) << "qd' (Mdot - 2C) qd";

    const Mat h = eval(m, "bias", q, qd);
    const Mat grad_u = eval(m, "potential_gradient", q, qd);
    expect_close(h, coriolis * v + grad_u, 1e-11, "h = C qd + dU/dq");
    if (t.springs.empty()) expect_close(eval(m, "gravity", q, qd), grad_u, 1e-12, "G = dU/dq");
    // h by differences: d/dt(M qd) along qdd = 0, dT/dq, dU/dq
    Mat dt_dq(n, 1);
    for (size_t i = 0; i < n; ++i) {
      Vecd e(n, 0.0);
      e[i] = 1;
      dt_dq(i, 0) = (eval(m, "kinetic_energy", axpy(q, 1e-6, e), qd)(0, 0) -
                     eval(m, "kinetic_energy", axpy(q, -1e-6, e), qd)(0, 0)) /
                    2e-6;
    }
    expect_close(h, mdot * v - dt_dq + grad_u, 1e-7, "h by differences of T and M");

    const Mat jc = eval(m, "com_jacobian", q, qd);
    expect_close(eval(m, "com_velocity", q, qd), jc * v, 1e-12, "com_velocity");
    expect_close(rate(m, "com_velocity", q, qd, qdd), jc * a + eval(m, "com_bias", q, qd), 1e-7,
                 "com acceleration = J qdd + com_bias");
    expect_close(rate(m, "com", q, qd, qdd), jc * v, 1e-7, "d com/dt");
    const Mat lo = eval(m, "angular_momentum", q, qd),
              lg = eval(m, "centroidal_angular_momentum", q, qd);
    expect_close(eval(m, "angular_momentum_jacobian", q, qd) * v, lo, 1e-12, "A_O qd = L_O");
    expect_close(eval(m, "centroidal_angular_momentum_jacobian", q, qd) * v, lg, 1e-12, "A_G qd");
    expect_close(rate(m, "angular_momentum", q, qd, qdd),
                 eval(m, "angular_momentum_jacobian", q, qd) * a +
                     eval(m, "angular_momentum_bias", q, qd),
                 1e-7, "dL_O/dt = A_O qdd + angular_momentum_bias");
    // L_O = L_G + M c x cdot
    const Mat com = eval(m, "com", q, qd), vc = jc * v;
    double mtot = 0;
    for (const TestBody& b : t.bodies) mtot += b.mass;
    Mat cxv(dw, 1);
    if (t.dim == 2) {
      cxv(0, 0) = com(0, 0) * vc(1, 0) - com(1, 0) * vc(0, 0);
    } else {
      const Eigen::Vector3d cc = Eigen::Vector3d(com(0, 0), com(1, 0), com(2, 0))
                                     .cross(Eigen::Vector3d(vc(0, 0), vc(1, 0), vc(2, 0)));
      cxv = Mat(cc.transpose()).transpose();
    }
    expect_close(lo, lg + mtot * cxv, 1e-12, "L_O = L_G + M c x cdot");
    expect_close(eval(m, "total_mass", q, qd), Mat::Constant(1, 1, mtot), 1e-12, "total_mass");
  }
}

// free motion of a floating model, M qdd = -h: the CoM falls with g and the angular momentum
// about the origin changes by the moment of gravity, dL/dt = m_total c x g
void check_free_fall(const TestModel& t, unsigned seed) {
  const std::unique_ptr<Compiled> c = compile(t);
  const KernelModel& m = *c->gen;
  const size_t n = c->mech.coords.size();
  double mtot = 0;
  for (const TestBody& b : t.bodies) mtot += b.mass;
  std::mt19937 rng(seed);
  for (int trial = 0; trial < 5; ++trial) {
    Vecd q, qd, qdd;
    draw(rng, n, q, qd, qdd);
    const Mat mass = eval(m, "mass_matrix", q, qd), h = eval(m, "bias", q, qd);
    const Eigen::VectorXd acc = mass.ldlt().solve(-Eigen::Map<const Eigen::VectorXd>(h.data(), n));
    const Vecd a(acc.data(), acc.data() + n);
    const Mat com = eval(m, "com", q, qd);
    Mat g = Mat::Zero(t.dim, 1), moment(t.dim == 2 ? 1 : 3, 1);
    g(t.dim - 1, 0) = -t.g;
    if (t.dim == 2)
      moment(0, 0) = mtot * (com(0, 0) * g(1, 0) - com(1, 0) * g(0, 0));
    else
      moment =
          mtot *
          Mat(Eigen::Vector3d(com(0, 0), com(1, 0), com(2, 0)).cross(Eigen::Vector3d(0, 0, -t.g)));
    expect_close(rate(m, "angular_momentum", q, qd, a), moment, 1e-7, "dL/dt = m c x g");
    expect_close(rate(m, "com_velocity", q, qd, a), g, 1e-7, "d vcom/dt = g");
    const Mat jc = eval(m, "com_jacobian", q, qd), bias = eval(m, "com_bias", q, qd);
    expect_close(jc * acc + bias, g, 1e-9, "com_jacobian qdd + com_bias = g");
    expect_close(eval(m, "angular_momentum_jacobian", q, qd) * acc +
                     eval(m, "angular_momentum_bias", q, qd),
                 moment, 1e-9, "A_O qdd + angular_momentum_bias = m c x g");
  }
}

// every kernel, generated vs interpreted, at one state
void check_backends(const TestModel& t, unsigned seed) {
  const std::unique_ptr<Compiled> c = compile(t);
  const InterpretedModel interp(c->ks);
  std::mt19937 rng(seed);
  Vecd q, qd, qdd;
  draw(rng, c->mech.coords.size(), q, qd, qdd);
  for (int k = 0; k < interp.nkernels(); ++k) {
    const std::string& name = interp.kernel_name(k);
    expect_close(eval(*c->gen, name, q, qd), eval(interp, name, q, qd), 1e-12, name);
  }
}

// the models (and seeds) of test_dynamics_mujoco.cpp, so the JIT cache serves both tests
TEST(DynamicsIdentities, PlanarChain) {
  std::mt19937 rng(1);
  const TestModel t = planar_chain(rng, 5);
  check_identities(t, 1);
  check_backends(t, 2);
}

TEST(DynamicsIdentities, PlanarChainWithSpring) {
  std::mt19937 rng(22);
  TestModel t = planar_chain(rng, 4);
  Spring s;
  s.name = "s";
  s.from = point_ref(1, {0.05, 0.1, 0}, 2);
  s.to = point_ref(3, {-0.02, 0.2, 0}, 2);
  s.stiffness = 40;
  s.rest_length = 0.3;
  t.springs.push_back(s);
  check_identities(t, 2);
}

TEST(DynamicsIdentities, PlanarFloating) {
  std::mt19937 rng(2);
  const TestModel t = planar_floating_chain(rng, 3);
  check_identities(t, 3);
  check_free_fall(t, 4);
  check_backends(t, 5);
}

TEST(DynamicsIdentities, SpatialTree) {
  std::mt19937 rng(3);
  const TestModel t = spatial_tree(rng);
  check_identities(t, 5);
  check_backends(t, 6);
}

TEST(DynamicsIdentities, SpatialFloating) {
  std::mt19937 rng(4);
  const TestModel t = spatial_floating_tree(rng);
  check_identities(t, 6);
  check_free_fall(t, 7);  // generated vs interpreted: SpatialTree (the interpreter is slow here)
}

// the four-bar biped's size (13 coordinates): derivation time and the identities
TEST(DynamicsIdentities, ThirteenCoordinates) {
  std::mt19937 rng(27);
  const TestModel t = planar_biped(rng);
  const auto start = std::chrono::steady_clock::now();
  const Mechanism mech = to_mechanism(t);
  const KernelSet ks = dynamics_kernels(mech);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("planar biped, n = %zu: build + derive %.2f s\n", mech.coords.size(), seconds);
  EXPECT_EQ(mech.coords.size(), 13u);
  check_identities(t, 11);
}

}  // namespace
}  // namespace sinew::testing
