// Linear motors (spec `motors:`, compiler/model/derive_motors.cpp) against the closed forms of
// Chevallereau et al., "Leg design for biped locomotion with mono-articular and bi-articular
// linear actuation" (2021): the mono-articular length and lever arm (eqs 16-17), the
// maximum lever arm min(d_A, d_B) (eq 18) and where it is reached (eq 19, corrected), the
// derivative of the lever arm (eq 34, corrected), the bi-articular lever arms (eqs 22-23;
// the appendix's eqs 46-47 swap them) and the l = 0 reduction noted after eq 43
// (corrected). docs/paper-errata.md records each correction. Parameter derivatives
// (motor_length_dp, motor_length_jacobian_dp) against central differences.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "compiler/mechanism/resolve.h"
#include "compiler/model/derive.h"
#include "compiler/model/symbolic_model.h"
#include "compiler/codegen/jit.h"

namespace sinew {
namespace {

// The paper's leg from the stance foot (the ground) up: calf (ankle q_a, its angle from
// the vertical), thigh (knee q_k). Mk: A on the calf at (d_A, th_A) around the knee, B on
// the thigh at (d_B, th_B) around the knee. Mak: A on the foot at distance e_A, angle
// q_A from the downward vertical ((sin q_A, -cos q_A), the paper's eq 41), B on the thigh at
// e_B, angle q_B from the thigh axis ((-sin q_B, cos q_B)). All design variables symbolic.
const char* kLegSpec = R"(
model: leg_motors
parameters:
  l:   {value: 0.426, symbolic: true, doc: "calf length, ankle to knee"}
  dA:  {value: 0.1, symbolic: true}
  thA: {value: 0.3, symbolic: true}
  dB:  {value: 0.2, symbolic: true}
  thB: {value: 1.9, symbolic: true}
  eA:  {value: 0.08, symbolic: true}
  qA:  {value: 1.2, symbolic: true}
  eB:  {value: 0.1, symbolic: true}
  qB:  {value: -0.7, symbolic: true}
bodies:
  - {name: calf, parent: ground, joint: {name: q_a}, mass: 2.88, com: [0, 0.24], inertia: 0.05}
  - {name: thigh, parent: calf, joint: {name: q_k, at: [0, l]}, mass: 6.2, com: [0, 0.24],
     inertia: 0.116}
motors:
  - name: Mk
    from: {body: calf, at: [0, l], polar: [dA, thA]}
    to: {body: thigh, polar: [dB, thB]}
  - name: Mak
    from: {body: ground, polar: [eA, qA - pi/2]}
    to: {body: thigh, polar: [eB, qB + pi/2]}
)";

enum P { kL, kDA, kThA, kDB, kThB, kEA, kQA, kEB, kQB, kNp };

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

class Motors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    mech_ = new Mechanism(parse_mechanism(kLegSpec, "leg_motors.yaml"));
    ks_ = new KernelSet(derive_kernels(build_model(*mech_)));
    JitOptions jo;
    jo.cache_dir = std::string(SINEW_TEST_CACHE_DIR) + "/jit";
    jo.extra_flags = {"-O0"};
    model_ = jit_compile(*ks_, jo);
  }
  static void TearDownTestSuite() {
    model_.reset();
    delete ks_;
    delete mech_;
  }
  static RowMat eval(const std::string& k, const std::vector<double>& q,
                     const std::vector<double>& p) {
    const int id = model_->require(k);
    RowMat out(model_->shape(id).rows, model_->shape(id).cols);
    const std::vector<double> qd(q.size(), 0.0);
    model_->eval(id, q.data(), qd.data(), p.data(), out.data());
    return out;
  }
  static std::vector<double> defaults() { return model_->p_defaults(); }
  static Mechanism* mech_;
  static KernelSet* ks_;
  static std::shared_ptr<KernelModel> model_;
};
Mechanism* Motors::mech_ = nullptr;
KernelSet* Motors::ks_ = nullptr;
std::shared_ptr<KernelModel> Motors::model_;

// eq 16-17 with q_AB = th_B - th_A (the angle A O_k B at q_k = 0)
double mono_length(double dA, double dB, double qAB, double q) {
  return std::sqrt(dA * dA + dB * dB - 2 * dA * dB * std::cos(qAB + q));
}
double mono_lever(double dA, double dB, double qAB, double q) {
  return dA * dB * std::sin(qAB + q) / mono_length(dA, dB, qAB, q);
}
// eq 43 and eqs 22-23
double bi_length(double dA, double qA, double dB, double qB, double l, double qa, double qk) {
  return std::sqrt(dA * dA + dB * dB + l * l + 2 * dA * dB * std::cos(qA - qa - qB - qk) +
                   2 * l * dA * std::cos(qA - qa) + 2 * l * dB * std::cos(qB + qk));
}
double eq22(double dA, double qA, double dB, double qB, double l, double qa, double qk) {
  return (dA * dB * std::sin(qA - qa - qB - qk) + l * dA * std::sin(qA - qa)) /
         bi_length(dA, qA, dB, qB, l, qa, qk);
}
double eq23(double dA, double qA, double dB, double qB, double l, double qa, double qk) {
  return (dA * dB * std::sin(qA - qa - qB - qk) - l * dB * std::sin(qB + qk)) /
         bi_length(dA, qA, dB, qB, l, qa, qk);
}

TEST_F(Motors, KernelsAndShapes) {
  ASSERT_EQ(model_->np(), kNp);
  ASSERT_EQ(mech_->motors.size(), 2u);
  for (const char* k : {"motor_lengths", "motor_length_jacobian", "motor_attachments",
                        "motor_length_dp", "motor_length_jacobian_dp"})
    EXPECT_GE(model_->find(k), 0) << k;
}

TEST_F(Motors, MonoArticularMatchesEquations16And17) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1.2, 1.2), s(0.7, 1.3);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> p = defaults(), q = {u(rng), u(rng)};
    for (double& x : p) x *= s(rng);
    const double qAB = p[kThB] - p[kThA];
    const RowMat L = eval("motor_lengths", q, p), J = eval("motor_length_jacobian", q, p);
    EXPECT_NEAR(L(0, 0), mono_length(p[kDA], p[kDB], qAB, q[1]), 1e-14);
    EXPECT_NEAR(J(0, 1), mono_lever(p[kDA], p[kDB], qAB, q[1]), 1e-14);
    EXPECT_EQ(J(0, 0), 0.0);  // mono-articular: the ankle does not change its length
  }
}

// eq 18: the largest lever arm is min(d_A, d_B), at cos(q_AB + q) = min(d_A/d_B, d_B/d_A).
// The paper's eq 19 writes max(d_A/d_B, d_B/d_A) >= 1 under the arccos: no angle at all.
TEST_F(Motors, MaximumLeverArmIsTheShorterDistance) {
  for (double dB : {0.11, 0.2, 0.4}) {
    std::vector<double> p = defaults();
    p[kDA] = 0.1;
    p[kDB] = dB;
    const double qAB = p[kThB] - p[kThA];
    double best = 0, at = 0;
    for (int i = 0; i <= 200000; ++i) {
      const double q = -qAB + M_PI * i / 200000.0;  // 0 <= q_AB + q <= pi
      const double j = eval("motor_length_jacobian", {0, q}, p)(0, 1);
      if (j > best) best = j, at = q;
    }
    EXPECT_NEAR(best, std::min(p[kDA], dB), 1e-9) << "d_B = " << dB;
    EXPECT_NEAR(std::cos(qAB + at), std::min(p[kDA] / dB, dB / p[kDA]), 1e-4) << "d_B = " << dB;
    EXPECT_TRUE(std::isnan(std::acos(std::max(p[kDA] / dB, dB / p[kDA]))));  // printed eq 19
  }
}

// Appendix eq 33-35: dJ/dq = d r (-r C^2 + (1 + r^2) C - r) / (1 + r^2 - 2 r C)^(3/2); the
// paper prints (1 + r)^2 C, whose roots are not the extremum C = 1/r of eq 36.
TEST_F(Motors, LeverArmDerivativeIsEquation34Corrected) {
  std::vector<double> p = defaults();
  p[kDA] = 0.1;
  p[kDB] = 0.25;
  const double d = 0.1, r = 2.5, qAB = p[kThB] - p[kThA];
  double worst_printed = 0;
  for (double q = -0.9; q < 0.9; q += 0.1) {
    const double h = 1e-6;
    const double dj = (eval("motor_length_jacobian", {0, q + h}, p)(0, 1) -
                       eval("motor_length_jacobian", {0, q - h}, p)(0, 1)) /
                      (2 * h);
    const double C = std::cos(qAB + q), S = std::pow(1 + r * r - 2 * r * C, 1.5);
    EXPECT_NEAR(dj, d * r * (-r * C * C + (1 + r * r) * C - r) / S, 1e-7) << q;
    worst_printed = std::max(worst_printed,
                             std::abs(dj - d * r * (-r * C * C + (1 + r) * (1 + r) * C - r) / S));
  }
  EXPECT_GT(worst_printed, 0.01);  // the printed form is not the derivative
  // eq 36: the corrected quadratic r C^2 - (1 + r^2) C + r has the root C = 1/r
  EXPECT_NEAR(r / (r * r) - (1 + r * r) / r + r, 0.0, 1e-15);
}

// eqs 22-23 (and 43) for the bi-articular ankle-knee motor. The appendix's eqs 46-47 give
// the same two expressions with the joints swapped: its own eq 45 has the -l d_B term on
// delta q_k, as eq 23 does.
TEST_F(Motors, BiArticularMatchesEquations22And23) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1.2, 1.2), s(0.7, 1.3);
  double swapped = 0;
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> p = defaults(), q = {u(rng), u(rng)};
    for (double& x : p) x *= s(rng);
    const double dA = p[kEA], qA = p[kQA], dB = p[kEB], qB = p[kQB], l = p[kL];
    const RowMat L = eval("motor_lengths", q, p), J = eval("motor_length_jacobian", q, p);
    EXPECT_NEAR(L(1, 0), bi_length(dA, qA, dB, qB, l, q[0], q[1]), 1e-14);
    EXPECT_NEAR(J(1, 0), eq22(dA, qA, dB, qB, l, q[0], q[1]), 1e-14);
    EXPECT_NEAR(J(1, 1), eq23(dA, qA, dB, qB, l, q[0], q[1]), 1e-14);
    swapped = std::max(swapped, std::abs(J(1, 0) - eq23(dA, qA, dB, qB, l, q[0], q[1])));
  }
  EXPECT_GT(swapped, 0.01);  // eq 46 (the knee expression as J_a,ak) is not the ankle's arm
}

// After eq 43: with l = 0 the bi-articular motor is a mono-articular one about the common
// joint, angle q_a + q_k, with q_AB = pi + q_B - q_A (the paper prints "q = pi + q_A - q_B").
TEST_F(Motors, ZeroCalfLengthReducesToMonoArticular) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  double printed = 0;
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<double> p = defaults(), q = {u(rng), u(rng)};
    p[kL] = 0;
    const double dA = p[kEA], qA = p[kQA], dB = p[kEB], qB = p[kQB];
    const RowMat L = eval("motor_lengths", q, p), J = eval("motor_length_jacobian", q, p);
    const double qAB = M_PI + qB - qA, qj = q[0] + q[1];
    EXPECT_NEAR(L(1, 0), mono_length(dA, dB, qAB, qj), 1e-14);
    EXPECT_NEAR(J(1, 0), mono_lever(dA, dB, qAB, qj), 1e-14);
    EXPECT_NEAR(J(1, 1), mono_lever(dA, dB, qAB, qj), 1e-14);
    printed = std::max(printed, std::abs(L(1, 0) - mono_length(dA, dB, M_PI + qA - qB, qj)));
  }
  EXPECT_GT(printed, 1e-3);
}

TEST_F(Motors, ParameterDerivativesAgreeWithDifferences) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<double> p = defaults(), q = {u(rng), u(rng)};
    const RowMat ldp = eval("motor_length_dp", q, p), jdp = eval("motor_length_jacobian_dp", q, p);
    for (int k = 0; k < kNp; ++k) {
      std::vector<double> pa = p, pb = p;
      const double h = 1e-6;
      pa[k] += h;
      pb[k] -= h;
      const RowMat dl = (eval("motor_lengths", q, pa) - eval("motor_lengths", q, pb)) / (2 * h);
      const RowMat dj =
          (eval("motor_length_jacobian", q, pa) - eval("motor_length_jacobian", q, pb)) / (2 * h);
      for (int i = 0; i < 2; ++i) {
        EXPECT_NEAR(ldp(i, k), dl(i, 0), 1e-8) << "dL/dp " << k;
        for (int j = 0; j < 2; ++j) EXPECT_NEAR(jdp(i * 2 + j, k), dj(i, j), 1e-7) << "dJ/dp " << k;
      }
    }
  }
}

// attachments drawn where the spec puts them, and L = |to - from|
TEST_F(Motors, AttachmentsAreTheMotorEnds) {
  const std::vector<double> p = defaults(), q = {0.3, -0.5};
  const RowMat e = eval("motor_attachments", q, p), L = eval("motor_lengths", q, p);
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(std::hypot(e(i, 2) - e(i, 0), e(i, 3) - e(i, 1)), L(i, 0), 1e-14);
  // Mak's A is on the foot: fixed in the world
  EXPECT_NEAR(e(1, 0), p[kEA] * std::sin(p[kQA]), 1e-15);
  EXPECT_NEAR(e(1, 1), -p[kEA] * std::cos(p[kQA]), 1e-15);
}

}  // namespace
}  // namespace sinew
