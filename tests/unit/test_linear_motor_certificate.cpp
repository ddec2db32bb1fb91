// examples/linear_motor/certificate.h: the lever-arm geometry the branch and bound uses is the
// generated kernels' (identity at random points), its interval bound holds at random points
// of random boxes, the branch and bound's result brackets a dense scan on a small D, and the
// two global searches on a reduced budget stay at or above the bounds and polish their points.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>

#include "examples/linear_motor/certificate.h"
#include "examples/linear_motor/motions.h"
#include "generated/registry.h"
#include "tests/unit/doc_quotes.h"
#include "tests/unit/linear_motor_synthetic.h"

namespace sinew::linear_motor {
namespace {

const KernelModel& leg() {
  static const FunctionTableModel m(linked_model("human_leg_motors"), "linked");
  return m;
}

std::vector<DesignSample> synthetic_motion(double dt = 0.01) { return testing::synthetic_cycle(dt); }

void expect_doc_quotes_the_certificate(const nlohmann::json& c, size_t samples);

TEST(LinearMotorCertificate, LeverArmGeometryIsTheKernels) {
  const LegDesigner d(leg(), synthetic_motion());
  const int jac = leg().require("motor_length_jacobian");
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::Matrix<double, 5, 3, Eigen::RowMajor> J;
  const double qd[3] = {0, 0, 0};
  for (int trial = 0; trial < 50; ++trial) {
    Eigen::VectorXd p = d.defaults();
    for (int m = 0; m < kMotorTypes; ++m)
      for (const std::string& n : d.motor_params(m))
        p[d.param(n)] = n[0] == 'q' ? 3 * u(rng) : 0.2 + 0.15 * u(rng);
    const Eigen::Vector3d q(u(rng), 1.5 * u(rng), 1.5 * u(rng));
    leg().eval(jac, q.data(), qd, p.data(), J.data());
    for (int m = 0; m < kMotorTypes; ++m) {
      std::vector<double> x;
      for (const std::string& n : d.motor_params(m)) x.push_back(p[d.param(n)]);
      for (int j : spanned_joints(m)) {
        EXPECT_NEAR(lever_arm(m, j, q, x.data()), std::abs(J(m, j)), 1e-12)
            << motor_name(m) << " joint " << j;
        // the sign: moment / L is the kernel's dL/dq_j
        EXPECT_NEAR(std::copysign(lever_arm(m, j, q, x.data()), moment(m, j, q, x.data())), J(m, j),
                    1e-12) << motor_name(m) << " joint " << j;
      }
    }
  }
}

TEST(LinearMotorCertificate, IntervalBoundHoldsOverTheBox) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 300; ++trial) {
    const int m = trial % kMotorTypes;
    const int n = is_mono(m) ? 3 : 4;
    double lo[4], hi[4];
    for (int v = 0; v < n; ++v) {
      const bool angle = v % 2 == 1;
      const double c = angle ? -M_PI + 2 * M_PI * u(rng) : 0.01 + 0.3 * u(rng);
      const double w = (angle ? 2.0 : 0.1) * std::pow(u(rng), 3);
      lo[v] = c;
      hi[v] = c + w;
    }
    const Eigen::Vector3d q(u(rng) - 0.5, -2 * u(rng), 2 * u(rng) - 1);
    for (int j : spanned_joints(m)) {
      const double ub = lever_arm_bound(m, j, q, lo, hi);
      for (int k = 0; k < 40; ++k) {
        double x[4];
        for (int v = 0; v < n; ++v) x[v] = lo[v] + (hi[v] - lo[v]) * u(rng);
        ASSERT_LE(lever_arm(m, j, q, x), ub) << motor_name(m) << " joint " << j;
      }
    }
  }
}

// the bound brackets the best of a dense random scan: lower <= scan and the branch and bound's
// own design is at least as good as the scan (up to its tolerance)
TEST(LinearMotorCertificate, BranchAndBoundBracketsAScan) {
  const LegDesigner d(leg(), synthetic_motion(0.04));
  const MotorBound b = single_motor_bound(d, kMkh, 2, 0.02, 200000);
  ASSERT_TRUE(b.closed) << b.boxes << " boxes, " << b.lower << " .. " << b.upper;
  EXPECT_GE(b.lower, 45 / 0.1 * (1 - 1e-9));  // never below the paper's bound (1e-12 m widening)
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  double scan = 1e300;
  for (int k = 0; k < 2000; ++k) {
    const double x[4] = {0.01 + 0.09 * u(rng), -M_PI + 2 * M_PI * u(rng), 0.1 * u(rng),
                         -M_PI + 2 * M_PI * u(rng)};
    double f = 0;
    for (const DesignSample& s : d.samples())
      f = std::max(f, std::abs(s.tau[2]) / lever_arm(kMkh, 2, s.q, x));
    scan = std::min(scan, f);
  }
  EXPECT_LE(b.lower, scan);
  EXPECT_LE(b.upper, scan * (1 + 1e-9));
  // the branch and bound's design needs what it says
  double f = 0;
  for (const DesignSample& s : d.samples())
    f = std::max(f, std::abs(s.tau[2]) / lever_arm(kMkh, 2, s.q, b.x.data()));
  EXPECT_NEAR(f, b.upper, 1e-9 * f);
}

// the pair bound is a bound on every design of architecture 5 (random designs and a random
// multistart's best) and at least the lone motor's
TEST(LinearMotorCertificate, PairBoundHoldsForEveryDesign) {
  const LegDesigner d(leg(), synthetic_motion(0.04));
  const MotorBound lone = single_motor_bound(d, kMkh, 2, 0.02, 200000);
  const MotorBound pair = pair_bound(d, kMkh, 2, 1, kMak, 0.02, 200000);
  ASSERT_TRUE(pair.closed) << pair.boxes;
  EXPECT_GE(pair.lower, lone.lower * (1 - 0.02));
  const Architecture a5 = architectures()[4];
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  double best = 1e300;
  for (int k = 0; k < 1000; ++k) {
    Eigen::VectorXd p = d.defaults();
    for (int m : a5.motors) {
      std::vector<double> lo, hi;
      d.region(m, 1, lo, hi);
      const std::vector<std::string> names = d.motor_params(m);
      for (size_t v = 0; v < names.size(); ++v) p[d.param(names[v])] = lo[v] + (hi[v] - lo[v]) * u(rng);
    }
    const double c1 = d.evaluate(a5, p).c1;
    ASSERT_GE(c1, pair.lower * (1 - 1e-12));
    best = std::min(best, c1);
  }
  EXPECT_LT(pair.lower, best);
}

// The certificate of `sinew reproduce linear-motor` takes about 30 s, too long for a test: its
// JSON key `certificate` is stored in examples/testdata/linear_motor_certificate.json
// (docs/linear_motor.md says how to refresh it). Checked here: the stored designs need what it
// says on all of D, the Mk knee bound recomputes to the stored value, every best C1 is at or
// above its bounds, and docs/linear_motor.md quotes the stored numbers.
TEST(LinearMotorCertificate, StoredCertificateIsTheReproductions) {
  std::ifstream f(std::string(SINEW_SOURCE_DIR) + "/examples/testdata/linear_motor_certificate.json");
  ASSERT_TRUE(f.good()) << "examples/testdata/linear_motor_certificate.json";
  const nlohmann::json c = nlohmann::json::parse(f);
  ASSERT_TRUE(c.contains("architectures"));
  const LegDesigner full(leg(), design_samples(desired_motions()));
  const std::vector<Architecture> archs = architectures();
  for (const auto& a : c["architectures"]) {
    const Architecture& arch = archs[static_cast<size_t>(a["number"].get<int>() - 1)];
    Eigen::VectorXd p = full.defaults();
    for (const auto& [name, v] : a["params"].items()) p[full.param(name)] = v.get<double>();
    const DesignResult e = full.evaluate(arch, p);
    EXPECT_NEAR(e.c1, a["C1"].get<double>(), 1e-9 * e.c1) << arch.number;
    EXPECT_NEAR(e.c2, a["C2"].get<double>(), 1e-9 * e.c2) << arch.number;
    EXPECT_NEAR(a["bounds"]["paper"].get<double>(), full.lower_bound(arch), 1e-9);
    EXPECT_GE(e.c1, a["bounds"]["best"].get<double>() * (1 - 1e-12)) << arch.number;
    for (const auto& s : a["searches"]) EXPECT_GE(s["cost"].get<double>(), a["cost"].get<double>());
    EXPECT_FALSE(a["certifies"].get<std::string>().empty());
    if (!a["searches"].empty()) {
      EXPECT_LT(a["agreement_percent"].get<double>(), 0.1) << arch.number;
    }
  }
  const auto& o = c["options"];
  for (const auto& b : c["lone_motor_bounds"])
    if (b["motor"] == "Mk" && b["joint"] == "knee") {  // the quickest (0.1 s)
      const MotorBound r = single_motor_bound(full, kMk, 1, o["bound_tol"].get<double>(),
                                              o["bound_boxes"].get<long>());
      EXPECT_NEAR(r.lower, b["lower"].get<double>(), 1e-9 * r.lower);
      EXPECT_NEAR(r.upper, b["upper"].get<double>(), 1e-9 * r.upper);
      EXPECT_EQ(r.boxes, b["boxes"].get<long>());
    }
  expect_doc_quotes_the_certificate(c, full.samples().size());
}

// docs/linear_motor.md's certificate table and the numbers quoted with it (bold ignored)
void expect_doc_quotes_the_certificate(const nlohmann::json& c, size_t samples) {
  SCOPED_TRACE("docs/linear_motor.md");
  namespace dq = doc_quotes;
  std::string doc = dq::read_doc("docs/linear_motor.md");
  ASSERT_FALSE(doc.empty());
  for (size_t i = doc.find("**"); i != std::string::npos; i = doc.find("**", i)) doc.erase(i, 2);
  for (const auto& b : c["lone_motor_bounds"])
    dq::expect_quotes(doc, "| " + b["motor"].get<std::string>() + " | " + b["joint"].get<std::string>() +
                               " | " + dq::fixed(b["lower"], 1) + " | " + dq::fixed(b["upper"], 1) + " | " +
                               std::to_string(b["boxes"].get<long>()) + " |");
  for (const auto& a : c["architectures"]) {
    std::string searches;
    for (const auto& s : a["searches"])
      searches += (searches.empty() ? "" : "; ") + s["method"].get<std::string>() + " " +
                  dq::fixed(s["C1"], 1) + " (" + std::to_string(s["evaluations"].get<long>()) + " + " +
                  std::to_string(s["local_evaluations"].get<long>()) + ")";
    dq::expect_quotes(doc, "| " + std::to_string(a["number"].get<int>()) + " | " +
                               dq::fixed(a["optimiser"]["C1"], 1) + " | " + dq::fixed(a["C1"], 1) + " | " +
                               dq::fixed(a["bounds"]["paper"], 1) + " | " + dq::fixed(a["bounds"]["best"], 1) +
                               " | " + dq::fixed(a["gap_percent"], 1) + "% | " +
                               (searches.empty() ? "—" : searches) + " |");
  }
  for (const auto& a : c["architectures"])
    for (const auto& b : a["bounds"]["pairs"])
      dq::expect_quotes(doc, "| " + b["motor"].get<std::string>() + " | " + b["alone_on"].get<std::string>() +
                                 " | " + b["shares"].get<std::string>() + " | " + b["with"].get<std::string>() +
                                 " | " + dq::fixed(b["lower"], 1) + " | " + dq::fixed(b["upper"], 1) + " | " +
                                 std::to_string(b["boxes"].get<long>()) + " |");
  const auto& a5 = c["architectures"][4];
  const auto& a3 = c["architectures"][2];
  dq::expect_quotes(doc, "agree within " + dq::fixed(a5["agreement_percent"], 3) + " %");
  dq::expect_quotes(doc, "C1 = " + dq::fixed(a5["C1"], 1) + " N, C2 = " +
                             dq::fixed(a5["C2"].get<double>() / 1e5, 2) + " × 10⁵ N² s");
  dq::expect_quotes(doc, dq::fixed(100 * (1 - a5["cost"].get<double>() / a5["optimiser"]["cost"].get<double>()), 2) +
                             " % better");
  double spread = 0;
  for (const auto& f : a5["C1_per_motor"]) spread = std::max(spread, 1 - f.get<double>() / a5["C1"].get<double>());
  EXPECT_LT(spread, 1e-3);  // "All three motors are within 0.1 % of C1"
  dq::expect_quotes(doc, "certified range of the optimal C1 is " + dq::fixed(a5["bounds"]["best"], 1) + "–" +
                             dq::fixed(a5["C1"], 1) + " N");
  dq::expect_quotes(doc, "is " + dq::fixed(a3["bounds"]["best"], 1) + " N, so its C1 of " + dq::fixed(a3["C1"], 1) +
                             " N is within " + dq::fixed(a3["gap_percent"], 1) + " % of optimal");
  const auto& push = c["counter_examples"][1];
  dq::expect_quotes(doc, "Without the push-off alone (the " +
                             std::to_string(static_cast<long>(samples) - push["samples"].get<long>()) + " stance samples");
  dq::expect_quotes(doc, "C1 drops from " + dq::fixed(a5["C1"], 1) + " to " + dq::fixed(push["C1"], 1) + " N");
  for (const auto& b : c["lone_motor_bounds"])
    if (b["motor"] == "Mkh" && b["joint"] == "hip")
      dq::expect_quotes(doc, "M_kh alone cannot hold the hip below " + dq::fixed(b["lower"], 1) +
                                 " N with any attachment, and an attachment that needs " +
                                 dq::fixed(b["upper"], 1) + " N exists");
  for (const auto& e : c["counter_examples"])
    dq::expect_quotes(doc, "| " + e["description"].get<std::string>() + " | " +
                               std::to_string(e["samples"].get<long>()) + " | " + dq::fixed(e["C1"], 1) +
                               " | " + dq::fixed(e["paper_bound"], 1) + " | " +
                               dq::fixed(e["above_paper_bound_percent"], 1) + "% | " +
                               dq::fixed(e["Mkh_hip_bound"], 1) + " |");
}

}  // namespace
}  // namespace sinew::linear_motor
