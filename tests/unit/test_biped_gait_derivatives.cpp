// The gait optimisation's derivatives (examples/four_bar_biped/): the criterion's gradient
// and the Jacobians of the equality and inequality constraints (among them the swing foot's
// clearance between the nodes and the touchdown velocity of the swing heel), carried through
// the kernels by the chain rule, against central differences of the whole problem at random
// P around the stored steps; and the Hermite segments against their defining conditions.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "examples/four_bar_biped/biped_kernels.h"
#include "examples/four_bar_biped/gait_problem.h"
#include "examples/four_bar_biped/parametrisation.h"
#include "examples/four_bar_biped/stored_steps.h"
#include "gait_differences.h"

namespace sinew::biped {
namespace {

TEST(BipedGaitHermite, EndConditionsAndPartials) {
  const double q0 = 0.3, v0 = -1.2, q1 = -0.1, v1 = 0.7, h = 0.4;
  const Hermite a = hermite(0, q0, v0, q1, v1, h), b = hermite(1, q0, v0, q1, v1, h);
  EXPECT_NEAR(a.q, q0, 1e-15);
  EXPECT_NEAR(a.qd, v0, 1e-14);
  EXPECT_NEAR(b.q, q1, 1e-15);
  EXPECT_NEAR(b.qd, v1, 1e-14);
  // partials against central differences at an interior point
  const double x[5] = {q0, v0, q1, v1, h};
  for (int j = 0; j < 5; ++j) {
    double p[5], m[5];
    for (int i = 0; i < 5; ++i) p[i] = m[i] = x[i];
    p[j] += 1e-6;
    m[j] -= 1e-6;
    const Hermite hp = hermite(0.37, p[0], p[1], p[2], p[3], p[4]);
    const Hermite hm = hermite(0.37, m[0], m[1], m[2], m[3], m[4]);
    const Hermite h0 = hermite(0.37, q0, v0, q1, v1, h);
    EXPECT_NEAR(h0.d(0, j), (hp.q - hm.q) / 2e-6, 1e-7);
    EXPECT_NEAR(h0.d(1, j), (hp.qd - hm.qd) / 2e-6, 1e-6);
    EXPECT_NEAR(h0.d(2, j), (hp.qdd - hm.qdd) / 2e-6, 1e-5);
  }
  Eigen::VectorXd n, w;
  gauss_legendre(6, n, w);
  double s = 0;
  for (int i = 0; i < 6; ++i) s += w[i] * std::pow(n[i], 11);  // exact to degree 11
  EXPECT_NEAR(s, 1.0 / 12, 1e-14);
}

void check_derivatives(const std::string& spec) {
  const BipedKernels b(std::string(SINEW_SOURCE_DIR) + "/" + spec);
  GaitConfig cfg;
  cfg.nodes = 3;  // fewer samples: the same code paths, a quicker test
  const GaitProblem prob(b, cfg);
  std::mt19937 rng(18);
  for (int trial = 0; trial < 2; ++trial) {
    // random P near a stored optimal step (the heuristic start's rear leg is almost
    // stretched: larger steps leave the legs' reach)
    const std::string knee = b.four_bar() ? "four_bar" : "revolute";
    const Vec P0 = stored_step(knee).size() ? stored_step(knee) : prob.heuristic_start(0.4);
    const Vec P = evaluable_draw(
        prob, P0, cfg.min_double_support,
        [](int i) {
          const bool rate = (i >= Layout::qd_ds && i < Layout::q_ss) || i >= Layout::qd_ss;
          return i < 2 ? 0.002 : rate ? 0.05 : 0.01;
        },
        rng);
    const GaitEvaluation e = prob.evaluate(P, true);
    const GaitDifferences fd = gait_differences(prob, P);
    const Vec& fd_grad = fd.grad;
    const Mat &fd_eq = fd.eq, &fd_in = fd.in;
    const double gs = 1 + fd_grad.cwiseAbs().maxCoeff();
    EXPECT_LE((e.grad - fd_grad).cwiseAbs().maxCoeff(), 1e-5 * gs)
        << spec << " trial " << trial << "\nexact " << e.grad.transpose() << "\nfd    "
        << fd_grad.transpose();
    EXPECT_LE((e.Jeq - fd_eq).cwiseAbs().maxCoeff(), 1e-5 * (1 + fd_eq.cwiseAbs().maxCoeff()))
        << spec;
    Eigen::Index r, c;
    const double err = (e.Jin - fd_in).cwiseAbs().maxCoeff(&r, &c);
    EXPECT_LE(err, 1e-5 * (1 + fd_in.cwiseAbs().maxCoeff()))
        << spec << ": inequality row " << r << " column " << c << " exact " << e.Jin(r, c)
        << " fd " << fd_in(r, c);
    // the rows of the swing foot between the nodes (positions only, through the closure) and
    // of the touchdown velocity are there, move with P, and have their own derivatives right
    const std::vector<std::string> names = prob.evaluate(P, false, true).in_names;
    ASSERT_EQ(names.size(), static_cast<size_t>(e.in.size()));
    int between = 0, touchdown = 0;
    for (size_t i = 0; i < names.size(); ++i) {
      const bool is_between = names[i].find("between the nodes") != std::string::npos;
      const bool is_touchdown = names[i].find("comes down") != std::string::npos;
      if (!is_between && !is_touchdown) continue;
      between += is_between;
      touchdown += is_touchdown;
      const Eigen::Index ri = static_cast<Eigen::Index>(i);
      EXPECT_GT(fd_in.row(ri).cwiseAbs().maxCoeff(), 1e-3) << names[i];
      EXPECT_LE((e.Jin.row(ri) - fd_in.row(ri)).cwiseAbs().maxCoeff(),
                1e-6 * (1 + fd_in.row(ri).cwiseAbs().maxCoeff()))
          << spec << ": " << names[i];
    }
    // 3 nodes: gaps of 0.11, 0.39, 0.39, 0.11 in tau, 2 + 7 + 7 + 2 check instants per phase
    // (spacing 0.05), two free points each, in both phases
    EXPECT_EQ(between, 2 * 2 * 18) << spec;
    EXPECT_EQ(touchdown, 1) << spec;
  }
}

TEST(BipedGaitDerivatives, RevoluteKneeAgainstDifferences) {
  check_derivatives("specs/revolute_knee_biped.yaml");
}

TEST(BipedGaitDerivatives, FourBarKneeAgainstDifferences) {
  check_derivatives("specs/four_bar_biped.yaml");
}

}  // namespace
}  // namespace sinew::biped
