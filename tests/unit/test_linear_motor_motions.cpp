// The desired motions D(t) of the linear-motor leg design (examples/linear_motor/motions.h,
// docs/linear_motor_motions.md): the walking step is periodic (its end is the mirror of its
// start), the swing foot lifts off and lands at rest and clears the ground, the joint ranges
// and peak torques are near the paper's, the torques are M qdd + h and qd, qdd the
// derivatives of q, the squat's half-trunk model agrees with the two-legged human_leg
// model, and the ZMP stays inside the foot.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "examples/common/loaded_model.h"
#include "examples/linear_motor/motions.h"
#include "runtime/dynamics/dynamic_model.h"

namespace sinew::linear_motor {
namespace {

constexpr double kDeg = 180 / M_PI;

const std::vector<Motion>& motions() {
  static const std::vector<Motion> m = desired_motions();
  return m;
}
const Motion& motion(const std::string& name) {
  for (const Motion& m : motions())
    if (m.name == name) return m;
  throw std::runtime_error("no motion " + name);
}
std::string spec(const std::string& model) {
  return std::string(SINEW_SOURCE_DIR) + "/specs/" + model + ".yaml";
}
const LoadedModel& body() {
  static const LoadedModel m = load_model(spec("human_leg"));
  return m;
}
const LoadedModel& half_body() {
  static const LoadedModel m = load_model(spec("human_half_body"));
  return m;
}
Eigen::MatrixXd kernel(const LoadedModel& m, const std::string& name, const Eigen::VectorXd& q,
                       const Eigen::VectorXd& qd = Eigen::VectorXd()) {
  const KernelModel& k = *m.kernels;
  const int id = k.require(name);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(k.shape(id).rows,
                                                                             k.shape(id).cols);
  k.eval(id, q.data(), qd.size() ? qd.data() : nullptr, k.p_defaults().data(), out.data());
  return out;
}
// The six human_leg coordinates of walking sample i, from its stance and swing samples.
void body_state(int i, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) {
  const MotionSample& a = motion("walk_stance").samples[i];
  const MotionSample& b = motion("walk_swing").samples[i];
  q.resize(6);
  qd.resize(6);
  qdd.resize(6);
  q << a.q, -b.q[2], -b.q[1], -b.q[0];
  qd << a.qd, -b.qd[2], -b.qd[1], -b.qd[0];
  qdd << a.qdd, -b.qdd[2], -b.qdd[1], -b.qdd[0];
}
double range_deg(const std::vector<const Motion*>& ms, int j, double* lo = nullptr,
                 double* hi = nullptr) {
  double a = 1e300, b = -1e300;
  for (const Motion* m : ms)
    for (const MotionSample& s : m->samples) {
      a = std::min(a, s.q[j]);
      b = std::max(b, s.q[j]);
    }
  if (lo) *lo = a * kDeg;
  if (hi) *hi = b * kDeg;
  return (b - a) * kDeg;
}
double peak(const Motion& m, int j, double* at_deg = nullptr) {
  double p = 0;
  for (const MotionSample& s : m.samples)
    if (std::abs(s.tau[j]) > p) {
      p = std::abs(s.tau[j]);
      if (at_deg) *at_deg = s.q[j] * kDeg;
    }
  return p;
}

TEST(LinearMotorMotions, ThreeMotionsSampledEvenly) {
  ASSERT_EQ(motions().size(), 3u);
  EXPECT_EQ(motions()[0].name, "walk_stance");
  EXPECT_EQ(motions()[1].name, "walk_swing");
  EXPECT_EQ(motions()[2].name, "squat");
  size_t total = 0;
  for (const Motion& m : motions()) {
    ASSERT_GT(m.samples.size(), 100u) << m.name;
    EXPECT_GT(m.dt, 0);
    for (size_t i = 0; i < m.samples.size(); ++i)
      EXPECT_NEAR(m.samples[i].t, i * m.dt, 1e-12) << m.name << " sample " << i;
    total += m.samples.size();
  }
  const WalkingParams w;
  EXPECT_NEAR(motion("walk_stance").samples.back().t, w.step_time, 1e-12);
  EXPECT_NEAR(motion("squat").samples.back().t, SquatParams{}.duration, 1e-12);
  EXPECT_EQ(motion("walk_stance").samples.size(), motion("walk_swing").samples.size());
  EXPECT_GE(total, 1000u);
  EXPECT_LE(total, 3000u);
  std::printf("samples: %zu + %zu + %zu = %zu, dt %.3f s\n", motions()[0].samples.size(),
              motions()[1].samples.size(), motions()[2].samples.size(), total, motions()[0].dt);
}

// The speed is 2 km/h, and the end of the step is the mirror of its start: the swing leg
// lands where the stance leg began, in the stance leg's configuration and velocity, so the
// next step (legs swapped) repeats this one.
TEST(LinearMotorMotions, WalkingStepIsPeriodic) {
  const WalkingParams w;
  const Motion& st = motion("walk_stance");
  const Motion& sw = motion("walk_swing");
  const MotionSample &st0 = st.samples.front(), &st1 = st.samples.back();
  const MotionSample &sw0 = sw.samples.front(), &sw1 = sw.samples.back();
  const double dq =
      std::max((st1.q - sw0.q).cwiseAbs().maxCoeff(), (sw1.q - st0.q).cwiseAbs().maxCoeff());
  const double dqd =
      std::max((st1.qd - sw0.qd).cwiseAbs().maxCoeff(), (sw1.qd - st0.qd).cwiseAbs().maxCoeff());
  EXPECT_LT(dq, 1e-12);
  EXPECT_LT(dqd, 1e-11);
  // accelerations (and torques) jump at the leg exchange: the ZMP moves from the toe of the
  // back foot to the heel of the front one (the instantaneous double support)
  const double dqdd = std::max((st1.qdd - sw0.qdd).cwiseAbs().maxCoeff(),
                               (sw1.qdd - st0.qdd).cwiseAbs().maxCoeff());
  std::printf("mirror: max |dq| %.1e rad, |dqd| %.1e rad/s; qdd jump %.2f rad/s^2\n", dq, dqd,
              dqdd);

  // the hip advances by the step length: v = L / T = 2 km/h
  Eigen::VectorXd q0, qd0, qdd0, q1, qd1, qdd1;
  body_state(0, q0, qd0, qdd0);
  body_state(static_cast<int>(st.samples.size()) - 1, q1, qd1, qdd1);
  const Eigen::MatrixXd j0 = kernel(body(), "joint_positions", q0),
                        j1 = kernel(body(), "joint_positions", q1);
  const double advance = j1(2, 0) - j0(2, 0);  // row 2: the trunk's joint, the hip
  EXPECT_NEAR(advance, w.step_length, 1e-12);
  EXPECT_NEAR(advance / w.step_time * 3.6, 2.0, 1e-9);
  std::printf("step %.3f m in %.3f s: %.3f m/s = %.2f km/h, cadence %.1f steps/min\n", advance,
              w.step_time, advance / w.step_time, advance / w.step_time * 3.6, 60 / w.step_time);
}

// The swing foot (contacts heel_2, toe_2 of specs/human_leg.yaml) leaves the ground at rest
// a step length behind the stance foot, stays level and above the ground, and lands at rest a
// step length ahead; the trunk stays within a few degrees of upright.
TEST(LinearMotorMotions, SwingFootClearsTheGroundAndLandsAtRest) {
  const WalkingParams w;
  const double L = w.step_length, heel = -0.05, toe = 0.15;
  const int n = static_cast<int>(motion("walk_stance").samples.size());
  double max_height = 0, min_inner = 1e300, trunk_lo = 1e300, trunk_hi = -1e300, tilt = 0;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q, qd, qdd;
    body_state(i, q, qd, qdd);
    const Eigen::MatrixXd c = kernel(body(), "contact_positions", q);  // heel_2, toe_2
    const Eigen::VectorXd cv = kernel(body(), "contact_jacobian", q) * qd;
    tilt = std::max(tilt, std::abs(c(0, 1) - c(1, 1)));
    EXPECT_GE(c(0, 1), -1e-12) << "heel below the ground at sample " << i;
    EXPECT_GE(c(1, 1), -1e-12) << "toe below the ground at sample " << i;
    max_height = std::max(max_height, c(0, 1));
    if (i > 0 && i < n - 1) min_inner = std::min(min_inner, c(0, 1));
    if (i == 0 || i == n - 1) {
      const double x = i == 0 ? -L : L;
      EXPECT_NEAR(c(0, 0), x + heel, 1e-12);
      EXPECT_NEAR(c(1, 0), x + toe, 1e-12);
      EXPECT_NEAR(c(0, 1), 0, 1e-12);
      EXPECT_NEAR(c(1, 1), 0, 1e-12);
      EXPECT_LT(cv.cwiseAbs().maxCoeff(), 1e-12) << "swing foot moving at sample " << i;
    }
    const double trunk = q.head<3>().sum() * kDeg;
    trunk_lo = std::min(trunk_lo, trunk);
    trunk_hi = std::max(trunk_hi, trunk);
  }
  EXPECT_LT(tilt, 1e-12);  // the swing foot stays parallel to the ground
  EXPECT_GT(min_inner, 0);
  EXPECT_NEAR(max_height, w.foot_lift, 1e-9);
  EXPECT_GT(trunk_lo, -10);
  EXPECT_LT(trunk_hi, 0);
  std::printf("swing foot: max height %.3f m, level to %.1e m; trunk %.1f .. %.1f deg\n",
              max_height, tilt, trunk_lo, trunk_hi);
}

// The paper (section 3.1): walking ranges about 40 deg for every joint; squat about 40
// (ankle), 80 (knee) and 100 deg (hip). Bands: 40 +/- 15 % for walking; the squat cannot
// have all three with the CoM over the foot and the paper's knee torque (see
// docs/linear_motor_motions.md), so +/- 15 % for the ankle and 20 % for knee and hip.
TEST(LinearMotorMotions, JointRangesNearThePaper) {
  const Motion &st = motion("walk_stance"), &sw = motion("walk_swing"), &sq = motion("squat");
  const char* names[3] = {"ankle", "knee", "hip"};
  const double squat_target[3] = {40, 80, 100}, squat_band[3] = {0.15, 0.20, 0.20};
  for (int j = 0; j < 3; ++j) {
    double lo, hi, slo, shi;
    const double walk = range_deg({&st, &sw}, j, &lo, &hi);
    const double squat = range_deg({&sq}, j, &slo, &shi);
    std::printf(
        "%-5s walking %5.1f deg [%6.1f, %5.1f] (stance %4.1f, swing %4.1f), squat %5.1f "
        "deg [%6.1f, %5.1f]\n",
        names[j], walk, lo, hi, range_deg({&st}, j), range_deg({&sw}, j), squat, slo, shi);
    EXPECT_NEAR(walk, 40, 0.15 * 40) << names[j];
    EXPECT_NEAR(squat, squat_target[j], squat_band[j] * squat_target[j]) << names[j];
  }
}

// Peak torques of the paper: 92 N m (ankle, in walking), 64 N m (knee, in the squat),
// 47 N m (hip); the ankle's is walking's largest, the knee's largest is in the squat.
TEST(LinearMotorMotions, PeakTorquesNearThePaper) {
  const Motion &st = motion("walk_stance"), &sw = motion("walk_swing"), &sq = motion("squat");
  const char* names[3] = {"ankle", "knee", "hip"};
  double all[3];
  for (int j = 0; j < 3; ++j) {
    double a_st = 0, a_sw = 0, a_sq = 0;
    const double p_st = peak(st, j, &a_st), p_sw = peak(sw, j, &a_sw), p_sq = peak(sq, j, &a_sq);
    all[j] = std::max({p_st, p_sw, p_sq});
    std::printf(
        "%-5s peak |Gamma|: stance %5.1f (at %5.1f deg), swing %5.1f (at %5.1f deg), "
        "squat %5.1f (at %5.1f deg); paper %.1f N m\n",
        names[j], p_st, a_st, p_sw, a_sw, p_sq, a_sq, kPaperPeakTorque[j]);
  }
  EXPECT_NEAR(peak(st, 0), kPaperPeakTorque[0], 0.15 * kPaperPeakTorque[0]);
  EXPECT_NEAR(peak(sq, 1), kPaperPeakTorque[1], 0.15 * kPaperPeakTorque[1]);
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(all[j], kPaperPeakTorque[j], 0.15 * kPaperPeakTorque[j]) << names[j];
  EXPECT_GT(peak(st, 0), std::max(peak(st, 1), peak(st, 2)));  // ankle: walking's largest
  EXPECT_GT(peak(sq, 1), std::max(peak(st, 1), peak(sw, 1)));  // knee: largest in the squat
}

// tau = M(q) qdd + h(q, qd), recomputed here from the human_leg kernels (both legs of the
// walking step at once) and the human_half_body kernels (squat), at random samples.
TEST(LinearMotorMotions, TorquesAreTheInverseDynamics) {
  const DynamicModel full(*body().kernels, dynamic_model_info(*body().kernels));
  const DynamicModel half(*half_body().kernels, dynamic_model_info(*half_body().kernels));
  const Eigen::VectorXd pf = full.default_params(), ph = half.default_params();
  std::mt19937 rng(7);
  const int n_walk = static_cast<int>(motion("walk_stance").samples.size());
  const int n_squat = static_cast<int>(motion("squat").samples.size());
  double worst = 0;
  for (int k = 0; k < 40; ++k) {
    const int i = std::uniform_int_distribution<int>(0, n_walk - 1)(rng);
    Eigen::VectorXd q, qd, qdd;
    body_state(i, q, qd, qdd);
    const Eigen::VectorXd tau = full.mass_matrix(q, pf) * qdd + full.bias(q, qd, pf);
    const Eigen::Vector3d swing(-tau[5], -tau[4], -tau[3]);
    worst = std::max(worst,
                     (tau.head<3>() - motion("walk_stance").samples[i].tau).cwiseAbs().maxCoeff());
    worst = std::max(worst, (swing - motion("walk_swing").samples[i].tau).cwiseAbs().maxCoeff());
    const MotionSample& s =
        motion("squat").samples[std::uniform_int_distribution<int>(0, n_squat - 1)(rng)];
    const Eigen::VectorXd sq_q = s.q, sq_qd = s.qd, sq_qdd = s.qdd;
    const Eigen::VectorXd t2 = half.mass_matrix(sq_q, ph) * sq_qdd + half.bias(sq_q, sq_qd, ph);
    worst = std::max(worst, (t2 - s.tau).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
}

// qd and qdd are the derivatives of q: central differences of the samples (error O(dt^2))
// and of walking_state / squat_state with a small step.
TEST(LinearMotorMotions, RatesAreDerivativesOfTheAngles) {
  for (const Motion& m : motions()) {
    double worst_qd = 0, worst_qdd = 0, scale_qd = 0, scale_qdd = 0;
    for (size_t i = 1; i + 1 < m.samples.size(); ++i) {
      const MotionSample &a = m.samples[i - 1], &b = m.samples[i], &c = m.samples[i + 1];
      worst_qd = std::max(worst_qd, ((c.q - a.q) / (2 * m.dt) - b.qd).cwiseAbs().maxCoeff());
      worst_qdd = std::max(worst_qdd, ((c.qd - a.qd) / (2 * m.dt) - b.qdd).cwiseAbs().maxCoeff());
      scale_qd = std::max(scale_qd, b.qd.cwiseAbs().maxCoeff());
      scale_qdd = std::max(scale_qdd, b.qdd.cwiseAbs().maxCoeff());
    }
    std::printf(
        "%-11s max |qd| %6.2f rad/s, |qdd| %6.1f rad/s^2; central differences of the "
        "samples off by %.1e, %.1e\n",
        m.name.c_str(), scale_qd, scale_qdd, worst_qd, worst_qdd);
    EXPECT_LT(worst_qd, 2e-3 * scale_qd) << m.name;
    EXPECT_LT(worst_qdd, 2e-3 * scale_qdd) << m.name;
  }
  const WalkingParams w;
  const SquatParams sp;
  const double h = 1e-5;
  double worst = 0;
  for (double t = 0.01; t < w.step_time - 0.01; t += 0.013) {
    const BodyState a = walking_state(w, t - h), b = walking_state(w, t),
                    c = walking_state(w, t + h);
    worst = std::max(worst, ((c.q - a.q) / (2 * h) - b.qd).cwiseAbs().maxCoeff());
    worst = std::max(worst, ((c.qd - a.qd) / (2 * h) - b.qdd).cwiseAbs().maxCoeff() / 100);
  }
  for (double t = 0.01; t < sp.duration - 0.01; t += 0.037) {
    const LegState a = squat_state(sp, t - h), b = squat_state(sp, t), c = squat_state(sp, t + h);
    worst = std::max(worst, ((c.q - a.q) / (2 * h) - b.qd).cwiseAbs().maxCoeff());
    worst = std::max(worst, ((c.qd - a.qd) / (2 * h) - b.qdd).cwiseAbs().maxCoeff() / 100);
  }
  EXPECT_LT(worst, 1e-6);
}

// The squat's model, one leg carrying half of the trunk, agrees with specs/human_leg.yaml
// holding both legs alike (leg 2 mirrored onto leg 1, its foot on the ground: contacts
// heel_2, toe_2) when the two legs' torques are required equal: solve
//   M qdd + h = tau + J_c^T lambda,  tau_leg1 = tau_leg2 (one-leg convention)
// for (tau, lambda) and compare leg 1 with the half-body torques.
TEST(LinearMotorMotions, SquatHalfTrunkModelMatchesTwoLegs) {
  const DynamicModel full(*body().kernels, dynamic_model_info(*body().kernels));
  const Eigen::VectorXd pf = full.default_params();
  const Motion& sq = motion("squat");
  double worst = 0, ground = 0;
  for (size_t i = 0; i < sq.samples.size(); i += 50) {
    const MotionSample& s = sq.samples[i];
    Eigen::VectorXd q(6), qd(6), qdd(6);
    q << s.q, -s.q[2], -s.q[1], -s.q[0];
    qd << s.qd, -s.qd[2], -s.qd[1], -s.qd[0];
    qdd << s.qdd, -s.qdd[2], -s.qdd[1], -s.qdd[0];
    const Eigen::MatrixXd c = kernel(body(), "contact_positions", q);
    ground = std::max({ground, std::abs(c(0, 1)), std::abs(c(1, 1)), std::abs(c(0, 0) + 0.05),
                       std::abs(c(1, 0) - 0.15)});
    const Eigen::MatrixXd Jc = kernel(body(), "contact_jacobian", q);  // 4 x 6
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(9, 10);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(9);
    A.block(0, 0, 6, 6).setIdentity();
    A.block(0, 6, 6, 4) = Jc.transpose();
    b.head(6) = full.mass_matrix(q, pf) * qdd + full.bias(q, qd, pf);
    for (int j = 0; j < 3; ++j) {  // tau_j + tau_(5 - j) = 0: Gamma of leg 2 = -tau of its joint
      A(6 + j, j) = 1;
      A(6 + j, 5 - j) = 1;
    }
    const Eigen::VectorXd x = A.completeOrthogonalDecomposition().solve(b);
    EXPECT_LT((A * x - b).norm(), 1e-9);
    worst = std::max(worst, (x.head<3>() - s.tau).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(ground, 1e-12);  // leg 2's foot is on leg 1's
  EXPECT_LT(worst, 1e-8);
  std::printf("squat: half-trunk leg vs two-legged model, max |dGamma| %.1e N m\n", worst);
}

// The ZMP of the flat stance foot stays inside the sole [-0.05, 0.15] m (walking stance, and
// each foot in the squat). The ankle torque it comes from is checked against the rate of
// angular momentum about the ankle, from other kernels: Gamma_a = dL_A/dt + m g x_com.
TEST(LinearMotorMotions, ZmpInsideTheFoot) {
  struct Case {
    const char* name;
    const LoadedModel* model;
  };
  for (const Case& c : {Case{"walk_stance", &body()}, Case{"squat", &half_body()}}) {
    const Motion& m = motion(c.name);
    const int n = static_cast<int>(m.samples.size());
    std::vector<double> zmp(n), LA(n), com_x(n);
    double m_total = 0;
    for (const Body& b : c.model->mech->bodies) m_total += c.model->mech->value_of(b.mass);
    const double h = c.model->mech->params[c.model->mech->find_param("h_foot")].value;
    std::vector<double> ankle(n);
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd q, qd, qdd;
      if (m.name == "squat") {
        q = m.samples[i].q;
        qd = m.samples[i].qd;
        qdd = m.samples[i].qdd;
      } else {
        body_state(i, q, qd, qdd);
      }
      ankle[i] = m.samples[i].tau[0];
      zmp[i] = flat_foot_zmp(*c.model, q, qd, qdd, ankle[i]);
      // L about the ankle A = (0, h): L_O - A x (m c_dot) = L_O + h m c_dot_x
      LA[i] = kernel(*c.model, "angular_momentum", q, qd)(0, 0) +
              h * m_total * kernel(*c.model, "com_velocity", q, qd)(0, 0);
      com_x[i] = kernel(*c.model, "com", q)(0, 0);
    }
    double worst = 0;
    for (int i = 1; i + 1 < n; ++i) {
      const double dL = (LA[i + 1] - LA[i - 1]) / (2 * m.dt);
      worst = std::max(worst, std::abs(dL + m_total * 9.81 * com_x[i] - ankle[i]));
    }
    EXPECT_LT(worst, 0.05) << c.name;
    const auto [lo, hi] = std::minmax_element(zmp.begin(), zmp.end());
    const auto [clo, chi] = std::minmax_element(com_x.begin(), com_x.end());
    std::printf(
        "%-11s ZMP in [%.3f, %.3f] m (sole [-0.05, 0.15]); CoM x in [%.3f, %.3f] m; "
        "ankle torque vs dL/dt off by %.1e N m\n",
        c.name, *lo, *hi, *clo, *chi, worst);
    EXPECT_GT(*lo, -0.05) << c.name;
    EXPECT_LT(*hi, 0.15) << c.name;
  }
}

TEST(LinearMotorMotions, TorqueFigure) {
  const nlohmann::json f = torque_figure(motions());
  EXPECT_EQ(f.at("kind"), "curves");
  ASSERT_EQ(f.at("panels").size(), 3u);
  for (const nlohmann::json& p : f.at("panels")) {
    ASSERT_EQ(p.at("series").size(), 3u);
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(p.at("series")[k].at("x").size(), motions()[k].samples.size());
      EXPECT_EQ(p.at("series")[k].at("y").size(), motions()[k].samples.size());
    }
  }
  // x is the joint angle in degrees, y the torque
  const MotionSample& s = motions()[2].samples[500];
  EXPECT_NEAR(f["panels"][1]["series"][2]["x"][500].get<double>(), s.q[1] * kDeg, 1e-4);
  EXPECT_NEAR(f["panels"][1]["series"][2]["y"][500].get<double>(), s.tau[1], 1e-4);
}

}  // namespace
}  // namespace sinew::linear_motor
