// The quail leg's derived geometry against the paper's closed forms (Chevallereau &
// Abourachid 2021, eq 1-2 and 7-9), at random configurations, and the continuity of the
// derived cable length over the whole joint range.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "compiler/mechanism/resolve.h"
#include "compiler/model/symbolic_model.h"

namespace sinew {
namespace {

// the paper's printed parameters (sec 2.1)
constexpr double l_p = 0.0329, l_j = 0.0511, l_c = 0.04, r_d = 0.002, r_c = 0.0047,
                 r_g = 0.0074, L_CoM = 0.0505, l_CoM = 0.0168, L_at = 0.0027, l_at = 0.0215;

// eq 9 with eq 5-6. printed_eq6 = true uses a_4 = atan(U/V) - acos(r_g/l_a) as printed;
// false uses atan(V/U), the orientation of the knee-attachment line that eq 5's geometry
// gives (see docs/paper-errata.md).
double paper_l4(double q4, bool printed_eq6) {
  const double la = std::sqrt(l_c * l_c + L_at * L_at + l_at * l_at -
                              2 * l_c * l_at * std::cos(q4) - 2 * l_c * L_at * std::sin(q4));
  const double U = l_c - l_at * std::cos(q4) - L_at * std::sin(q4);
  const double V = -l_at * std::sin(q4) + L_at * std::cos(q4);
  const double a4 = (printed_eq6 ? std::atan(U / V) : std::atan(V / U)) - std::acos(r_g / la);
  return std::sqrt(la * la - r_g * r_g) + r_g * a4;
}

// eq 7 without l_0
double paper_length(const double* q, bool printed_eq6) {
  return r_d * q[0] - r_c * q[1] + r_g * q[2] + paper_l4(q[3], printed_eq6);
}

struct Quail : ::testing::Test {
  Mechanism mech = load_mechanism(std::string(SINEW_SOURCE_DIR) + "/specs/quail_leg.yaml");
  SymbolicModel m = build_model(mech);

  double eval(const GiNaC::ex& e, const double* q) const {
    GiNaC::exmap v;
    for (size_t i = 0; i < m.q.size(); ++i) v[m.q[i]] = q[i];
    for (size_t i = 0; i < m.p.size(); ++i) v[m.p[i]] = m.p_defaults[i];
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(v))).to_double();
  }
};

TEST_F(Quail, CableLengthEqualsPaperEq7to9UpToAConstant) {
  const double q_meas[4] = {0.0493, -0.5055, 1.1088, -1.4057};
  const double offset = eval(m.cables[0].length, q_meas) - paper_length(q_meas, false);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.6, 0.6);
  for (int trial = 0; trial < 100; ++trial) {
    double q[4];
    for (int i = 0; i < 4; ++i) q[i] = q_meas[i] + u(rng);
    EXPECT_NEAR(eval(m.cables[0].length, q) - paper_length(q, false), offset, 1e-12)
        << "trial " << trial;
  }
}

TEST_F(Quail, PrintedEq6DisagreesWithTheGeometry) {
  // the erratum is real: the printed a_4 changes the q4-dependence of the length
  const double a[4] = {0.0493, -0.5055, 1.1088, -1.4057};
  const double b[4] = {0.0493, -0.5055, 1.1088, -1.0};
  const double derived = eval(m.cables[0].length, b) - eval(m.cables[0].length, a);
  const double printed = paper_length(b, true) - paper_length(a, true);
  EXPECT_GT(std::fabs(derived - printed), 5e-4);  // 0.9 mm over 0.4 rad of hip motion
}

TEST_F(Quail, CentreOfMassEqualsPaperEq1and2) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  for (int trial = 0; trial < 100; ++trial) {
    double q[4];
    for (double& x : q) x = u(rng);
    const double t1 = q[0], t2 = t1 + q[1], t3 = t2 + q[2], t4 = t3 + q[3];
    const double x = -l_p * std::sin(t1) - l_j * std::sin(t2) - l_c * std::sin(t3) -
                     (l_CoM - l_at) * std::sin(t4) + (L_CoM - L_at) * std::cos(t4);
    const double y = r_d + l_p * std::cos(t1) + l_j * std::cos(t2) + l_c * std::cos(t3) +
                     (l_CoM - l_at) * std::cos(t4) + (L_CoM - L_at) * std::sin(t4);
    EXPECT_NEAR(eval(m.com[0], q), x, 1e-14);
    EXPECT_NEAR(eval(m.com[1], q), y, 1e-14);
  }
}

TEST_F(Quail, CableLengthIsContinuousOverTheJointRange) {
  // walk each joint through +-(pi - 0.3) rad around the reference (the wrap angles there
  // are 1.8, 0.95 and 2.0 rad) in small steps: a branch cut of atan2/asin would show up as
  // a jump far larger than the largest moment arm times the step
  const double q_ref[4] = {0.0493, -0.5055, 1.1088, -1.4057};
  const double step = 1e-3;
  for (int joint = 0; joint < 3; ++joint) {
    double q[4] = {q_ref[0], q_ref[1], q_ref[2], q_ref[3]};
    q[joint] = q_ref[joint] - 0.8;
    double prev = eval(m.cables[0].length, q);
    for (double t = -0.8 + step; t <= 0.8; t += step) {
      q[joint] = q_ref[joint] + t;
      const double l = eval(m.cables[0].length, q);
      ASSERT_LT(std::fabs(l - prev), 0.02 * step) << "joint " << joint << " at " << q[joint];
      prev = l;
    }
  }
  // the hip: the attachment circles the knee pulley; the tangent exists for every q4
  double q[4] = {q_ref[0], q_ref[1], q_ref[2], q_ref[3] - 2.5};
  double prev = eval(m.cables[0].length, q);
  for (double t = -2.5 + step; t <= 2.5; t += step) {
    q[3] = q_ref[3] + t;
    const double l = eval(m.cables[0].length, q);
    ASSERT_LT(std::fabs(l - prev), 0.05 * step) << "hip at " << q[3];
    prev = l;
  }
}

}  // namespace
}  // namespace sinew
