// Lift-off (wrap: when_touching) on the two-link finger of tests/specs/finger.yaml: the
// kernels against an independent construction of the taut path (tangents to circles, a
// clearance test for the pulleys the cable has left), the moment arms against the torques
// of a unit tension (virtual work), continuity of the length and of its gradient at both
// switches by one-sided differences, and the candidate conditions summing to 1.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <functional>
#include <sstream>
#include <cmath>
#include <random>

#include "compiler/codegen/interpret.h"
#include "compiler/codegen/pipeline.h"
#include "compiler/mechanism/resolve.h"
#include "compiler/model/derive.h"
#include "compiler/pipeline.h"
#include "tests/unit/ir_evaluate.h"

namespace sinew {
namespace {

using P2 = std::array<double, 2>;

// the finger's geometry (tests/specs/finger.yaml)
constexpr double kR = 0.008, kL1 = 0.05, kL2 = 0.04;
const P2 kAnchor = {kR, -0.03};

P2 rot(double a, const P2& v) {
  return {std::cos(a) * v[0] - std::sin(a) * v[1], std::sin(a) * v[0] + std::cos(a) * v[1]};
}
P2 operator+(const P2& a, const P2& b) { return {a[0] + b[0], a[1] + b[1]}; }
P2 operator-(const P2& a, const P2& b) { return {a[0] - b[0], a[1] - b[1]}; }
P2 operator*(double s, const P2& a) { return {s * a[0], s * a[1]}; }
double cross(const P2& a, const P2& b) { return a[0] * b[1] - a[1] * b[0]; }
double norm(const P2& a) { return std::hypot(a[0], a[1]); }
P2 right_of(const P2& u) { return {u[1], -u[0]}; }  // the cable runs on the pulleys' right

// A point of the path: where the cable leaves or meets a body, and which body (0 ground,
// 1 proximal, 2 distal) the tension acts on there.
struct Node {
  P2 x;
  int body;
};

struct TautPath {
  bool touch0 = false, touch1 = false;
  double length = 0;
  std::vector<std::pair<Node, Node>> pieces;  // straight pieces, in order
};

struct Circle {
  P2 c;
  int body;
};

// The candidate path from the anchor to the tip over the given pulleys (the cable on their
// right, turning counter-clockwise), or false when a touched pulley would have a wrap <= 0
// or an untouched one intrudes on a straight piece (its centre closer than r on the left).
bool candidate(const std::vector<Circle>& over, const std::vector<Circle>& clear, const P2& tip,
               TautPath& out) {
  // directions of the straight pieces: point -> circle, circle -> circle, circle -> point
  std::vector<Node> from = {{kAnchor, 0}}, to;
  std::vector<P2> dir;
  P2 start = kAnchor;
  for (size_t i = 0; i <= over.size(); ++i) {
    const bool from_circle = i > 0, to_circle = i < over.size();
    P2 u;
    if (from_circle && to_circle) {
      const P2 d = over[i].c - over[i - 1].c;
      u = (1 / norm(d)) * d;
    } else if (to_circle) {
      const P2 d = over[i].c - start;
      const double a = std::atan2(d[1], d[0]) - std::asin(kR / norm(d));
      u = {std::cos(a), std::sin(a)};
    } else if (from_circle) {
      const P2 d = tip - over[i - 1].c;
      const double a = std::atan2(d[1], d[0]) + std::asin(kR / norm(d));
      u = {std::cos(a), std::sin(a)};
    } else {
      const P2 d = tip - start;
      u = (1 / norm(d)) * d;
    }
    dir.push_back(u);
    const P2 a = from_circle ? over[i - 1].c + kR * right_of(u) : kAnchor;
    const P2 b = to_circle ? over[i].c + kR * right_of(u) : tip;
    out.pieces.push_back({{a, from_circle ? over[i - 1].body : 0}, {b, to_circle ? over[i].body : 2}});
    out.length += norm(b - a);
  }
  for (size_t i = 0; i < over.size(); ++i) {
    const double turn = std::atan2(cross(dir[i], dir[i + 1]),
                                   dir[i][0] * dir[i + 1][0] + dir[i][1] * dir[i + 1][1]);
    if (!(turn > 0)) return false;
    out.length += kR * turn;
  }
  for (const Circle& c : clear)
    for (const auto& [a, b] : out.pieces) {
      const P2 u = (1 / norm(b.x - a.x)) * (b.x - a.x);
      const double along = (c.c - a.x)[0] * u[0] + (c.c - a.x)[1] * u[1];
      if (along > 0 && along < norm(b.x - a.x) && cross(u, c.c - a.x) < kR) return false;
    }
  return true;
}

// The physical path at q: the one candidate that passes its checks.
TautPath taut_path(double q1, double q2) {
  const Circle p0 = {{0, 0}, 0}, p1 = {rot(q1, {0, kL1}), 1};
  const P2 tip = p1.c + rot(q1 + q2, {kR, kL2});
  int found = 0;
  TautPath result;
  for (int mask = 0; mask < 4; ++mask) {
    std::vector<Circle> over, clear;
    (mask & 1 ? over : clear).push_back(p0);
    (mask & 2 ? over : clear).push_back(p1);
    TautPath t;
    if (!candidate(over, clear, tip, t)) continue;
    t.touch0 = mask & 1;
    t.touch1 = mask & 2;
    result = t;
    ++found;
  }
  EXPECT_EQ(found, 1) << "q = (" << q1 << ", " << q2 << ")";
  return result;
}

// dl/dq_j = -(torque about joint j of a unit tension on the bodies beyond it)
std::array<double, 2> virtual_work_moment_arms(const TautPath& t, double q1) {
  const P2 joint[2] = {{0, 0}, rot(q1, {0, kL1})};
  std::array<double, 2> arm = {0, 0};
  for (const auto& [a, b] : t.pieces) {
    const P2 u = (1 / norm(b.x - a.x)) * (b.x - a.x);  // pulls a towards b, b towards a
    for (int j = 0; j < 2; ++j) {
      if (a.body > j) arm[j] -= cross(a.x - joint[j], u);
      if (b.body > j) arm[j] -= cross(b.x - joint[j], -1.0 * u);
    }
  }
  return arm;
}

class LiftOff : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = new CompiledSpec(compile_spec(std::string(SINEW_SOURCE_DIR) + "/tests/specs/finger.yaml"));
    lowered_ = new codegen::LoweredModel(codegen::lower_model(spec_->kernels));
  }
  static void TearDownTestSuite() {
    delete lowered_;
    delete spec_;
  }
  // a kernel through the lowered IR (what the generated C++ prints)
  static std::vector<double> eval(const std::string& kernel, double q1, double q2) {
    const KernelSet& ks = spec_->kernels;
    for (size_t k = 0; k < ks.kernels.size(); ++k)
      if (ks.kernels[k].name == kernel)
        return codegen::ir_outputs(lowered_->kernels[k], {q1, q2}, {0, 0}, ks.in.p_defaults);
    ADD_FAILURE() << "no kernel " << kernel;
    return {};
  }
  static double length(double q1, double q2) { return eval("cable_lengths", q1, q2)[0]; }
  static CompiledSpec* spec_;
  static codegen::LoweredModel* lowered_;
};
CompiledSpec* LiftOff::spec_ = nullptr;
codegen::LoweredModel* LiftOff::lowered_ = nullptr;

TEST_F(LiftOff, LengthAndMomentArmsAreThoseOfTheTautPathInEveryState) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-0.9, 0.9);
  int seen[4] = {0, 0, 0, 0};
  for (int n = 0; n < 200; ++n) {
    const double q1 = u(rng), q2 = u(rng);
    const std::vector<double> angles = eval("cable_wrap_angles", q1, q2);
    ASSERT_EQ(angles.size(), 2u);
    if (std::fabs(angles[0]) < 1e-3 || std::fabs(angles[1]) < 1e-3) continue;  // on a switch
    const TautPath t = taut_path(q1, q2);
    ++seen[t.touch0 + 2 * t.touch1];
    EXPECT_EQ(angles[0] > 0, t.touch0) << q1 << ", " << q2;
    EXPECT_EQ(angles[1] > 0, t.touch1) << q1 << ", " << q2;
    EXPECT_NEAR(length(q1, q2), t.length, 1e-12) << q1 << ", " << q2;
    const std::vector<double> jac = eval("cable_length_jacobian", q1, q2);
    const std::array<double, 2> arm = virtual_work_moment_arms(t, q1);
    EXPECT_NEAR(jac[0], arm[0], 1e-12) << q1 << ", " << q2;
    EXPECT_NEAR(jac[1], arm[1], 1e-12) << q1 << ", " << q2;
    // the Hessian kernel by central differences of the Jacobian, on the state's own branch
    const double h = 1e-6;
    const std::vector<double> hess = eval("cable_length_hessian", q1, q2);
    const std::vector<double> jp = eval("cable_length_jacobian", q1 + h, q2),
                              jm = eval("cable_length_jacobian", q1 - h, q2);
    EXPECT_NEAR(hess[0], (jp[0] - jm[0]) / (2 * h), 1e-6);
    EXPECT_NEAR(hess[2], (jp[1] - jm[1]) / (2 * h), 1e-6);
  }
  for (int s = 0; s < 4; ++s) EXPECT_GT(seen[s], 10) << "state " << s << " hardly sampled";
  // all touching: the papers' linear form l(0) + r (q1 + q2)
  EXPECT_NEAR(length(0.4, 0.5), 0.03 + kL1 + kL2 + kR * 0.9, 1e-15);
  // both left: the straight line from the anchor to the tip
  const P2 tip = rot(-0.5, {0, kL1}) + rot(-0.9, {kR, kL2});
  EXPECT_NEAR(length(-0.5, -0.4), norm(tip - kAnchor), 1e-15);
}

// One-sided differences of second order on both sides of a switch: the slopes agree (C1)
// and equal the Jacobian kernel there; the curvatures differ (the length is not C2).
void expect_c1_not_c2(const std::function<double(double)>& l, double slope_kernel,
                      const std::string& what) {
  const double h = 1e-4;
  const double l0 = l(0);
  const double right = (-3 * l0 + 4 * l(h) - l(2 * h)) / (2 * h);
  const double left = (3 * l0 - 4 * l(-h) + l(-2 * h)) / (2 * h);
  EXPECT_NEAR(right, left, 1e-9) << what;
  EXPECT_NEAR(right, slope_kernel, 1e-9) << what;
  EXPECT_NEAR(l(1e-9) - l0, l0 - l(-1e-9), 1e-16) << what;  // continuous
  const double curv_right = (l0 - 2 * l(h) + l(2 * h)) / (h * h);
  const double curv_left = (l0 - 2 * l(-h) + l(-2 * h)) / (h * h);
  EXPECT_GT(std::fabs(curv_right - curv_left), 1e-4) << what << ": curvature does not jump?";
}

TEST_F(LiftOff, LengthIsC1AtBothSwitches) {
  // p0: wrap angle q1 while touching, switch at q1 = 0
  expect_c1_not_c2([](double d) { return length(d, 0.3); },
                   eval("cable_length_jacobian", 0, 0.3)[0], "p0 at q = (0, 0.3)");
  // p1: wrap angle q2 while touching, switch at q2 = 0
  expect_c1_not_c2([](double d) { return length(0.3, d); },
                   eval("cable_length_jacobian", 0.3, 0)[1], "p1 at q = (0.3, 0)");
  // p1 with p0 already left: the switch of p1 is where the line from the anchor, tangent to
  // p1, leaves p1 towards the tip without turning; find it by bisection on the wrap angle
  double lo = -1, hi = 1;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (eval("cable_wrap_angles", -0.4, mid)[1] > 0 ? hi : lo) = mid;
  }
  const double q2s = 0.5 * (lo + hi);
  EXPECT_GT(q2s, 0.0);  // leaving p0 tilts the incoming cable: p1 leaves later than q2 = 0
  expect_c1_not_c2([&](double d) { return length(-0.4, q2s + d); },
                   eval("cable_length_jacobian", -0.4, q2s)[1], "p1 with p0 left");
}

TEST_F(LiftOff, InterpretedAndLoweredKernelsAgreeAndTheStatesSumToOne) {
  InterpretedModel interp(spec_->kernels);
  const SymbolicModel m = build_model(*spec_->mech);
  for (const auto& q : std::vector<std::array<double, 2>>{
           {0.3, 0.3}, {-0.3, 0.3}, {0.3, -0.3}, {-0.3, -0.3}, {-6, 0.1}, {0.2, 0.05}}) {
    // (not on a switch: there the two backends may round the wrap angle to either side, and
    // the drawing kernel shows either of the two coinciding paths)
    for (const char* kernel : {"cable_lengths", "cable_length_jacobian", "cable_wrap_angles",
                               "cable_segments", "potential_gradient"}) {
      const int k = interp.find(kernel);
      std::vector<double> out(interp.shape(k).size());
      interp.eval(k, q.data(), nullptr, spec_->kernels.in.p_defaults.data(), out.data());
      const std::vector<double> low = eval(kernel, q[0], q[1]);
      ASSERT_EQ(out.size(), low.size());
      for (size_t i = 0; i < out.size(); ++i)
        EXPECT_NEAR(out[i], low[i], 1e-13) << kernel << " " << i << " at " << q[0] << ", " << q[1];
    }
    GiNaC::exmap at = {{m.q[0], q[0]}, {m.q[1], q[1]}};
    const GiNaC::ex s = GiNaC::evalf(m.cables[0].states.subs(at));
    EXPECT_DOUBLE_EQ(GiNaC::ex_to<GiNaC::numeric>(s).to_double(), 1.0);
  }
  // a full turn of the finger brings the cable back: no winding up on a pulley it can leave
  EXPECT_NEAR(length(0.3 - 2 * M_PI, 0.2), length(0.3, 0.2), 1e-14);
}

TEST_F(LiftOff, ThePapersLinearWrapIsKeptWithWrapAlways) {
  std::string yaml;
  {
    std::ifstream f(std::string(SINEW_SOURCE_DIR) + "/tests/specs/finger.yaml");
    std::stringstream s;
    s << f.rdbuf();
    yaml = s.str();
  }
  for (const char* p : {"p0", "p1"}) {
    const std::string from = std::string("{pulley: ") + p + ", side: right}";
    yaml.replace(yaml.find(from), from.size(),
                 std::string("{pulley: ") + p + ", side: right, wrap: always}");
  }
  const Mechanism mech = parse_mechanism(yaml, "finger_always.yaml");
  const KernelSet ks = derive_kernels(build_model(mech));
  for (const Kernel& k : ks.kernels) EXPECT_NE(k.name, "cable_wrap_angles");
  InterpretedModel interp(ks);
  const int k = interp.find("cable_lengths");
  for (const auto& q : std::vector<std::array<double, 2>>{{-6, 0}, {-0.3, 0.2}, {0.4, 0.5}}) {
    double l = 0;
    interp.eval(k, q.data(), nullptr, ks.in.p_defaults.data(), &l);
    EXPECT_NEAR(l, 0.03 + kL1 + kL2 + kR * (q[0] + q[1]), 1e-14);
  }
}

}  // namespace
}  // namespace sinew
