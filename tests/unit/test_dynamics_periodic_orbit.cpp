// runtime/analysis/periodic_orbit: the variational sensitivity matrix against finite
// differences of the flow, Newton's orbit against a closed form (a forced unstable
// oscillator), and a half-step orbit of the compensating-mass biped: its symmetry residual
// re-measured by an independent integration, and its monodromy eigenvalues. The samples of
// a flow (CVodeGetDky) against the closed form and against flows that end there, and the
// compiled serial vector operations (runtime/solvers/serial_vector_ops.h) against SUNDIALS'
// own, bit for bit.
#include <gtest/gtest.h>
#include <nvector/nvector_serial.h>  // linked through sinew_runtime's SUNDIALS::nvecserial

#include <cmath>
#include <random>
#include <stdexcept>

#include "examples/vukobratovic/gait.h"
#include "runtime/analysis/periodic_orbit.h"
#include "runtime/solvers/serial_vector_ops.h"

namespace sinew {
namespace {

// x'' = k^2 x + cos(t): unstable; its only 2 pi-periodic solution is x = -cos(t)/(1 + k^2)
VectorField forced_saddle(double k) {
  VectorField f;
  f.n = 2;
  f.eval = [k](double t, const Eigen::VectorXd& x, Eigen::VectorXd& xd, Eigen::MatrixXd* J) {
    xd.resize(2);
    xd << x[1], k * k * x[0] + std::cos(t);
    if (J) *J = (Eigen::Matrix2d() << 0, 1, k * k, 0).finished();
    return true;
  };
  return f;
}

TEST(PeriodicOrbit, ForcedSaddleClosedForm) {
  const double k = 0.7;
  const Orbit o = find_orbit(forced_saddle(k), 0, 2 * M_PI, Eigen::Matrix2d::Identity(),
                             Eigen::Vector2d(0.3, 0.2));
  ASSERT_TRUE(o.converged) << o.message;
  EXPECT_NEAR(o.x0[0], -1 / (1 + k * k), 1e-9);
  EXPECT_NEAR(o.x0[1], 0, 1e-9);
  // monodromy of a linear saddle: e^{+-2 pi k}
  EXPECT_NEAR(std::abs(o.eigenvalues[0]), std::exp(2 * M_PI * k), 1e-6 * std::exp(2 * M_PI * k));
  EXPECT_NEAR(std::abs(o.eigenvalues[1]), std::exp(-2 * M_PI * k), 1e-8);
}

TEST(PeriodicOrbit, SamplesComeFromTheFinalFlow) {
  const double k = 0.7, c = 1 / (1 + k * k);
  OrbitOptions opt;
  for (int i = 0; i <= 8; ++i) opt.sample_times.push_back(2 * M_PI * i / 8);
  const Orbit o = find_orbit(forced_saddle(k), 0, 2 * M_PI, Eigen::Matrix2d::Identity(),
                             Eigen::Vector2d(0.3, 0.2), opt);
  ASSERT_TRUE(o.converged) << o.message;
  ASSERT_EQ(o.samples.size(), opt.sample_times.size());
  EXPECT_EQ(o.samples.front().x, o.x0);
  EXPECT_EQ(o.samples.back().x, o.xT);
  for (const FlowSample& s : o.samples) {  // on the orbit x = -c cos t, x' = c sin t
    EXPECT_NEAR(s.x[0], -c * std::cos(s.t), 1e-8) << s.t;
    EXPECT_NEAR(s.x[1], c * std::sin(s.t), 1e-8) << s.t;
  }
}

TEST(PeriodicOrbit, SamplesLeaveTheStepsAsTheyAre) {
  VectorField f = forced_saddle(0.7);
  f.breaks = {1.0};  // a restart inside, with a sample on it
  const Eigen::Vector2d x0(0.3, -0.1);
  const std::vector<double> times = {0, 0.25, 1.0, 1.5, 2.0};
  const Flow plain = integrate_flow(f, 0, 2, x0, true);
  const Flow sampled = integrate_flow(f, 0, 2, x0, true, {}, times);
  ASSERT_TRUE(plain.ok && sampled.ok);
  EXPECT_EQ(plain.x, sampled.x);  // the same steps: the same bits
  EXPECT_EQ(plain.S, sampled.S);
  EXPECT_EQ(plain.steps, sampled.steps);
  ASSERT_EQ(sampled.samples.size(), times.size());
  for (size_t i = 1; i < times.size(); ++i) {  // against a flow that stops there
    const Flow to = integrate_flow(f, 0, times[i], x0, false);
    EXPECT_EQ(sampled.samples[i].t, times[i]);
    EXPECT_LT((sampled.samples[i].x - to.x).lpNorm<Eigen::Infinity>(), 1e-9) << times[i];
  }
  FlowOptions few;
  few.max_steps = 5;
  const Flow stopped = integrate_flow(f, 0, 2, x0, false, few);
  EXPECT_FALSE(stopped.ok);
  EXPECT_NE(stopped.message.find("max_steps"), std::string::npos) << stopped.message;
  EXPECT_LE(stopped.steps, 5);
}

// Each replaced operation on the same inputs as the library's own N_V*_Serial, including
// the special cases of its linear sum (a = b, a = -b, unit coefficients, z aliasing x or y)
TEST(SerialVectorOps, SameBitsAsTheLibrary) {
  SUNContext ctx = nullptr;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  const sunindextype n = 7;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  auto fresh = [&](bool compiled) {
    N_Vector v = N_VNew_Serial(n, ctx);
    if (compiled) use_compiled_serial_ops(v);
    return v;
  };
  std::vector<N_Vector> lib, ours;  // x, y, z, w (w > 0: weights and divisors)
  for (int k = 0; k < 4; ++k) {
    lib.push_back(fresh(false));
    ours.push_back(N_VClone(fresh(true)));  // clones keep the compiled table
  }
  auto fill = [&] {
    for (int k = 0; k < 4; ++k)
      for (sunindextype i = 0; i < n; ++i)
        NV_Ith_S(lib[k], i) = NV_Ith_S(ours[k], i) = k == 3 ? 0.5 + std::abs(u(rng)) : u(rng);
  };
  auto same = [&](int k, const char* what) {
    for (sunindextype i = 0; i < n; ++i)
      ASSERT_EQ(NV_Ith_S(lib[k], i), NV_Ith_S(ours[k], i)) << what << " element " << i;
  };
  const double c = u(rng);
  const std::pair<double, double> coef[] = {{c, c}, {c, -c}, {1, c}, {c, 1}, {-1, c},
                                            {c, -1}, {1, 1}, {1, -1}, {-1, 1}, {c, 0.3}};
  for (const auto& [a, b] : coef)
    for (int out : {2, 0, 1}) {  // z separate, z = x, z = y
      fill();
      N_VLinearSum_Serial(a, lib[0], b, lib[1], lib[out]);
      N_VLinearSum(a, ours[0], b, ours[1], ours[out]);
      same(out, "linear sum");
    }
  fill();
  N_VScale_Serial(c, lib[0], lib[2]);
  N_VScale(c, ours[0], ours[2]);
  same(2, "scale");
  N_VProd_Serial(lib[0], lib[1], lib[2]);
  N_VProd(ours[0], ours[1], ours[2]);
  same(2, "prod");
  N_VDiv_Serial(lib[0], lib[3], lib[2]);
  N_VDiv(ours[0], ours[3], ours[2]);
  same(2, "div");
  N_VAbs_Serial(lib[0], lib[2]);
  N_VAbs(ours[0], ours[2]);
  same(2, "abs");
  N_VInv_Serial(lib[3], lib[2]);
  N_VInv(ours[3], ours[2]);
  same(2, "inv");
  N_VAddConst_Serial(lib[0], c, lib[2]);
  N_VAddConst(ours[0], c, ours[2]);
  same(2, "add const");
  N_VConst_Serial(c, lib[2]);
  N_VConst(c, ours[2]);
  same(2, "const");
  EXPECT_EQ(N_VWrmsNorm_Serial(lib[0], lib[3]), N_VWrmsNorm(ours[0], ours[3]));
  double cs[3] = {c, 0.7, -1.3};
  N_Vector lX[3] = {lib[0], lib[1], lib[3]}, oX[3] = {ours[0], ours[1], ours[3]};
  for (int nv : {1, 2, 3}) {  // z may be X[0], no other X[j]
    fill();
    N_VLinearCombination_Serial(nv, cs, lX, lib[2]);
    N_VLinearCombination(nv, cs, oX, ours[2]);
    same(2, "linear combination");
    N_VLinearCombination_Serial(nv, cs, lX, lib[0]);
    N_VLinearCombination(nv, cs, oX, ours[0]);
    same(0, "linear combination in place");
  }
  fill();
  N_Vector lY[2] = {lib[1], lib[2]}, oY[2] = {ours[1], ours[2]};
  N_VScaleAddMulti_Serial(2, cs, lib[0], lY, lY);
  N_VScaleAddMulti(2, cs, ours[0], oY, oY);
  same(1, "scale add multi");
  same(2, "scale add multi");
  for (int k = 0; k < 4; ++k) {
    N_VDestroy(lib[k]);
    N_VDestroy(ours[k]);
  }
  SUNContext_Free(&ctx);
}

class BipedOrbit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    biped_ = new vukobratovic::Biped(vukobratovic::biped_spec_path());
  }
  static void TearDownTestSuite() { delete biped_; }
  static vukobratovic::Biped* biped_;
};
vukobratovic::Biped* BipedOrbit::biped_ = nullptr;

TEST_F(BipedOrbit, SensitivityMatrixMatchesFiniteDifferences) {
  const double T = 0.7, am = 0.3;
  const VectorField f = biped_->half_step(T, am);
  const Eigen::VectorXd x0 = vukobratovic::forcing_guess(*biped_, T, am) * 0.5;
  const Flow flow = integrate_flow(f, 0, T, x0, true);
  ASSERT_TRUE(flow.ok) << flow.message;
  Eigen::MatrixXd fd(4, 4);
  // central differences: 1e-6 is below the flow tolerances' noise (error 1.8e-3), 1e-3
  // has truncation error 2.5e-3; 1e-5 and 1e-4 agree with S to 3e-4 of |S|
  const double h = 1e-5;
  for (int k = 0; k < 4; ++k) {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(4);
    e[k] = h;
    const Flow a = integrate_flow(f, 0, T, x0 + e, false), b = integrate_flow(f, 0, T, x0 - e, false);
    fd.col(k) = (a.x - b.x) / (2 * h);
  }
  // the flow with sensitivities and without agree on x(T)
  const Flow plain = integrate_flow(f, 0, T, x0, false);
  EXPECT_LT((plain.x - flow.x).lpNorm<Eigen::Infinity>(), 1e-8);
  EXPECT_GT(flow.S.norm(), 2.0);  // unstable: S is far from the identity
  EXPECT_LT((flow.S - fd).lpNorm<Eigen::Infinity>(), 1e-5 * flow.S.lpNorm<Eigen::Infinity>()) << flow.S << "\n\n" << fd;
}

// The field's right-hand side (scratch buffers per thread) against the public acceleration
TEST_F(BipedOrbit, FieldMatchesAcceleration) {
  const double T = 0.7, am = 0.3;
  const VectorField f = biped_->half_step(T, am);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (double t : {0.1, 0.5}) {  // both supports
    const Eigen::Vector4d x(u(rng), u(rng), u(rng), u(rng));
    Eigen::VectorXd xd, qdd;
    Eigen::MatrixXd J, dq, dqd;
    ASSERT_TRUE(f.eval(t, x, xd, &J));
    ASSERT_TRUE(biped_->reduced().acceleration(t, x.head(2), x.tail(2),
                                               biped_->params(T, am, t), qdd, &dq, &dqd));
    EXPECT_EQ(xd.head(2), x.tail(2));
    EXPECT_EQ(xd.tail(2), qdd);
    EXPECT_EQ(J.bottomLeftCorner(2, 2), dq);
    EXPECT_EQ(J.bottomRightCorner(2, 2), dqd);
    EXPECT_EQ(J.topRightCorner(2, 2), Eigen::Matrix2d::Identity());
    EXPECT_EQ(J.topLeftCorner(2, 2), Eigen::Matrix2d::Zero());
  }
  EXPECT_THROW(biped_->reduced().field([](double, Eigen::VectorXd& p) { p.resize(1); }),
               std::invalid_argument);
}

// The support foot's moment: angular_momentum_rate against central differences in time of
// the angular_momentum kernel along a flow, and its tipping components against the balance
// (no moment at a point foot: L'_O,xy is gravity's moment about the foot, m g (-c_y, c_x))
TEST_F(BipedOrbit, SupportMomentIsTheRateOfAngularMomentum) {
  const double T = 0.7, am = 0.3;
  const ReducedModel& r = biped_->reduced();
  const int L = r.kernels().require("angular_momentum"), com = r.kernels().require("com");
  const Eigen::Vector4d x0(0, -0.07, 0.5, 0);
  auto kernel = [&](int id, double t, const Eigen::VectorXd& x) {
    Eigen::VectorXd p = biped_->params(T, am, t), q, qd;
    r.full_state(t, x.head(2), x.tail(2), p, q, qd);
    Eigen::Vector3d out;
    r.kernels().eval(id, q.data(), qd.data(), p.data(), out.data());
    return out;
  };
  const double h = 1e-4;
  for (double t : {0.2, 0.5}) {  // both supports
    const Flow f = integrate_flow(biped_->half_step(T, am), 0, T, x0, false, {},
                                  {t - h, t, t + h});
    ASSERT_TRUE(f.ok) << f.message;
    const Eigen::VectorXd x = f.samples[1].x;
    const Eigen::VectorXd p = biped_->params(T, am, t);
    Eigen::VectorXd qdd;
    ASSERT_TRUE(r.acceleration(t, x.head(2), x.tail(2), p, qdd));
    const Eigen::Vector3d rate = r.angular_momentum_rate(t, x.head(2), x.tail(2), qdd, p);
    const Eigen::Vector3d fd =
        (kernel(L, t + h, f.samples[2].x) - kernel(L, t - h, f.samples[0].x)) / (2 * h);
    EXPECT_LT((rate - fd).lpNorm<Eigen::Infinity>(), 1e-5 * rate.norm()) << rate << "\n" << fd;
    const Eigen::Vector3d c = kernel(com, t, x);
    const double mg = biped_->total_mass() * biped_->gravity();
    EXPECT_NEAR(rate[0], -mg * c[1], 1e-8 * mg);
    EXPECT_NEAR(rate[1], mg * c[0], 1e-8 * mg);
    EXPECT_GT(std::abs(rate[2]), 1e-3);  // the yaw moment is not zero
  }
}

TEST_F(BipedOrbit, HalfStepSymmetryAndUnstableMonodromy) {
  const double T = 0.7, am = 0.3;
  const Eigen::MatrixXd D = vukobratovic::Biped::mirror();
  const Orbit o = find_orbit(biped_->half_step(T, am), 0, T, D,
                             vukobratovic::forcing_guess(*biped_, T, am));
  ASSERT_TRUE(o.converged) << o.message;
  EXPECT_LT(o.residual, 1e-8);
  // independent re-integration (no sensitivities, tighter tolerances)
  FlowOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-13;
  const Flow again = integrate_flow(biped_->half_step(T, am), 0, T, o.x0, false, tight);
  ASSERT_TRUE(again.ok);
  EXPECT_LT((again.x - D * o.x0).lpNorm<Eigen::Infinity>(), 1e-7);
  // psi and theta' start at zero on the symmetric orbit (time-reversal symmetry)
  EXPECT_LT(std::abs(o.x0[0]), 1e-6);
  EXPECT_LT(std::abs(o.x0[3]), 1e-6);
  // the repeatable step is unstable: a real eigenvalue beyond 1, and the half-step map is
  // volume preserving (the reduced system is Lagrangian): det(D S) = det(D) det(S) = 1
  EXPECT_GT(std::abs(o.eigenvalues[0]), 1.5);
  EXPECT_NEAR(std::abs(o.monodromy.determinant()), 1.0, 1e-6);
  // the gait keeps the foot loaded and needs some friction
  const vukobratovic::GaitMeasures g = vukobratovic::measure(*biped_, T, am, o.x0, 41);
  EXPECT_GT(g.min_normal, 0);
  EXPECT_GT(g.friction, 0.01);
  EXPECT_LT(g.friction, 2);
  EXPECT_NEAR(g.speed, 2 * 0.8 * std::sin(am / 2) / T, 1e-12);
  EXPECT_GT(g.yaw_torque, 0);
  EXPECT_GT(g.yaw_arm, 0);
}

}  // namespace
}  // namespace sinew
