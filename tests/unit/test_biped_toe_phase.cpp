// The toe-rotation sub-phase in the gait optimisation (GaitConfig::toe_phase,
// examples/four_bar_biped/toe_phase.h):
//  - the quartic basis against its defining conditions, the Gauss integration matrix against
//    int_0^a x^m;
//  - eq 29 as an identity: the sddot unknown of the phase's square inverse dynamics equals
//    (sigmadot - dI/ds sdot^2) / I with I, dI/ds and sigmadot from the angular-momentum
//    kernels (runtime/gait/toe_rotation.h, an independent route: the optimisation takes I from
//    the mass matrix), along a path; and the optimisation's I and sigmadot equal those;
//  - the stored optima with the toe phase (stored_toe_step) evaluate to their C_W, feasible;
//  - the toe phase's duration and sdot(1) from the optimisation's Gauss rules against
//    ToeRotation::integrate (RK4 of eqs 27-28) along the same quartics;
//  - the gradient and Jacobians of the problem with the toe phase (every row, among them the
//    toe phase's momentum, inertia, cone, clearance and template rows) against central
//    differences of the whole problem at random P.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "examples/common/loaded_model.h"
#include "examples/four_bar_biped/biped_kernels.h"
#include "examples/four_bar_biped/gait_problem.h"
#include "examples/four_bar_biped/parametrisation.h"
#include "examples/four_bar_biped/stored_steps.h"
#include "gait_differences.h"
#include "examples/four_bar_biped/toe_phase.h"
#include "runtime/dynamics/dynamic_model.h"
#include "runtime/gait/toe_rotation.h"

namespace sinew::biped {
namespace {

std::string spec_path(bool four_bar) {
  return std::string(SINEW_SOURCE_DIR) + "/specs/" +
         (four_bar ? "four_bar_biped.yaml" : "revolute_knee_biped.yaml");
}

TEST(BipedToePhase, QuarticBasisAndIntegrationMatrix) {
  const double c[5] = {0.3, -1.2, 0.05, -0.4, 0.8};  // p(0), p'(0), p(1/2), p(1), p'(1)
  auto p = [&](double s, int row) { return quartic_basis(s).row(row).dot(Eigen::Map<const Eigen::Matrix<double, 5, 1>>(c)); };
  EXPECT_NEAR(p(0, 0), c[0], 1e-14);
  EXPECT_NEAR(p(0, 1), c[1], 1e-13);
  EXPECT_NEAR(p(0.5, 0), c[2], 1e-14);
  EXPECT_NEAR(p(1, 0), c[3], 1e-14);
  EXPECT_NEAR(p(1, 1), c[4], 1e-13);
  // the derivative rows against central differences in s
  const double h = 1e-6;
  EXPECT_NEAR(p(0.37, 1), (p(0.37 + h, 0) - p(0.37 - h, 0)) / (2 * h), 1e-8);
  EXPECT_NEAR(p(0.37, 2), (p(0.37 + h, 1) - p(0.37 - h, 1)) / (2 * h), 1e-7);
  // integration matrix: exact for degree < nodes
  Vec x, w;
  gauss_legendre(5, x, w);
  Vec at(3);
  at << 0.2, 0.61, 1.0;
  const Mat A = integration_matrix(x, at);
  for (int m = 0; m < 5; ++m) {
    Vec f(5);
    for (int j = 0; j < 5; ++j) f[j] = std::pow(x[j], m);
    const Vec I = A * f;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(I[k], std::pow(at[k], m + 1) / (m + 1), 1e-14);
  }
  EXPECT_LE((A.row(2).transpose() - w).cwiseAbs().maxCoeff(), 1e-14);
}

// The quartic path of the problem's toe phase at P, from the samples at s = 0 (p(0), p'(0)) and
// from P (p(1/2), p(1), p'(1)), in the order of the 7 prescribed coordinates.
struct ToePath {
  std::vector<int> independent;
  Mat cond;  // 7 x 5
  PathFunction function() const {
    return [this](double s, PathPoint& out) {
      const Eigen::Matrix<double, 3, 5> B = quartic_basis(s);
      out.q = cond * B.row(0).transpose();
      out.dq = cond * B.row(1).transpose();
      out.ddq = cond * B.row(2).transpose();
    };
  }
};

ToePath toe_path(const BipedKernels& b, const Vec& P, const GaitSample& s0) {
  ToePath tp;
  tp.independent = b.actuated();
  tp.independent.push_back(2);
  tp.cond.resize(7, 5);
  for (int i = 0; i < 7; ++i) {
    const int c = tp.independent[static_cast<size_t>(i)];
    const int end_q = i < 6 ? Layout::q_ss + i : ToeLayout::pitch_end;
    const int end_qs = i < 6 ? Layout::qd_ss + i : ToeLayout::dpitch_end;
    tp.cond.row(i) << s0.q[c], s0.qd[c] / s0.sdot, P[ToeLayout::mid + i], P[end_q], P[end_qs];
  }
  return tp;
}

// The stored step of the knee, with a toe phase added (GaitProblem::with_toe_phase).
Vec toe_step(const GaitProblem& prob, bool four_bar) {
  return prob.with_toe_phase(stored_step(four_bar ? "four_bar" : "revolute"));
}

void check_eq29(bool four_bar) {
  const BipedKernels b(spec_path(four_bar));
  {
    // the stored optimum with the toe phase evaluates to its C_W, feasible (rows within
    // IPOPT's relaxation), the foot-angle row active, the toe phase the costliest
    GaitConfig cfg;
    cfg.toe_phase = true;
    cfg.toe_foot_angle_max = -0.314;
    const GaitEvaluation e = GaitProblem(b, cfg).evaluate(
        stored_toe_step(four_bar ? "four_bar" : "revolute"), false);
    EXPECT_NEAR(e.criterion, four_bar ? 1224.054 : 1060.848, 1e-3);
    EXPECT_LE(e.in.maxCoeff(), 2e-8);
    EXPECT_LE(e.eq.cwiseAbs().maxCoeff(), 2e-8);
    EXPECT_NEAR(e.foot_angle_end, -0.314, 1e-5);
    EXPECT_GT(e.phase_criterion[2], 0.75 * e.criterion);
  }
  GaitConfig cfg;
  cfg.toe_phase = true;
  const GaitProblem prob(b, cfg);
  const Vec P = toe_step(prob, four_bar);
  const GaitEvaluation ev = prob.evaluate(P, false, true);
  std::vector<GaitSample> toe;
  for (const GaitSample& s : ev.samples)
    if (s.phase == 2) toe.push_back(s);
  ASSERT_EQ(toe.size(), static_cast<size_t>(cfg.nodes + 2));
  const LoadedModel m = load_model(spec_path(four_bar));
  const DynamicModel dm(*m.kernels, dynamic_model_info(*m.kernels));
  const Vec p = m.defaults();
  const ToePath tp = toe_path(b, P, toe.front());
  const Eigen::Vector2d pivot(b.foot_length(), 0.0);
  const ToeRotation tr(dm, p, tp.independent, dm.contact("toe_1"), pivot);
  const PathFunction path = tp.function();
  const std::vector<ContactRow> held = {{b.leg(0).toe, 0}, {b.leg(0).toe, 1}};
  Vec guess = toe.front().q;
  for (double s : {0.0, 0.2, 0.45, 0.7, 0.93, 1.0}) {
    const ToePoint pt = tr.at(s, path, guess);
    ASSERT_TRUE(pt.assembly.converged) << pt.assembly.message;
    guess = pt.q;
    State X;
    X.q = pt.q;
    X.qd = pt.dq_ds;
    X.qdd = pt.d2q_ds2;
    X.Jq = X.Jqd = X.Jqdd = Mat::Zero(b.n(), 1);  // no P here
    for (double sdot : {0.8, 2.5}) {
      const ToeEfforts e = toe_inverse_dynamics(b, held, X, sdot, Vec::Zero(1));
      const double eq29 = (pt.gravity_moment - pt.dI_ds * sdot * sdot) / pt.I;
      EXPECT_NEAR(e.sddot, eq29, 1e-9 * (1 + std::abs(eq29))) << "s " << s << " sdot " << sdot;
    }
    // the optimisation's I (mass matrix) and sigmadot (com) against the momentum kernels
    const PivotInertia pi = pivot_inertia(b, X, pivot);
    EXPECT_NEAR(pi.I, pt.I, 1e-10 * (1 + std::abs(pt.I))) << "s " << s;
    EXPECT_NEAR(pi.moment, pt.gravity_moment, 1e-9 * (1 + std::abs(pt.gravity_moment)));
  }
  // duration and sdot(1): the optimisation's Gauss rules against RK4 of eqs 27-28
  ToePhaseOptions o;
  o.steps = 60;
  const ToePhase ph = tr.integrate(path, toe.front().sdot, toe.front().q, o);
  ASSERT_TRUE(ph.ok) << ph.message;
  EXPECT_NEAR(ev.T_toe, ph.duration, 1e-4 * ph.duration) << ph.message;
  EXPECT_NEAR(toe.back().sdot, ph.samples.back().sdot, 1e-4 * ph.samples.back().sdot);
  EXPECT_GT(ev.T_toe, 0);
  EXPECT_NEAR(ev.T_ds + ev.T_ff + ev.T_toe, ev.T, 1e-12);
}

TEST(BipedToePhase, SddotOfTheSquareInverseDynamicsIsEq29RevoluteKnee) { check_eq29(false); }
TEST(BipedToePhase, SddotOfTheSquareInverseDynamicsIsEq29FourBarKnee) { check_eq29(true); }

void check_derivatives(bool four_bar) {
  const BipedKernels b(spec_path(four_bar));
  GaitConfig cfg;
  cfg.toe_phase = true;
  cfg.nodes = 3;  // fewer samples: the same code paths, a quicker test
  cfg.toe_foot_angle_max = -0.1;  // its row too
  const GaitProblem prob(b, cfg);
  const Vec P0 = toe_step(prob, four_bar);
  std::mt19937 rng(four_bar ? 29 : 28);
  const Vec P = evaluable_draw(
      prob, P0, cfg.min_double_support, [](int i) { return i < 2 ? 0.002 : 0.005; }, rng);
  const GaitEvaluation e = prob.evaluate(P, true);
  ASSERT_EQ(e.grad.size(), ToeLayout::size);
  const GaitDifferences fd = gait_differences(prob, P);
  const Vec& fd_grad = fd.grad;
  const Mat &fd_eq = fd.eq, &fd_in = fd.in;
  const double gs = 1 + fd_grad.cwiseAbs().maxCoeff();
  EXPECT_LE((e.grad - fd_grad).cwiseAbs().maxCoeff(), 1e-5 * gs)
      << "\nexact " << e.grad.transpose() << "\nfd    " << fd_grad.transpose();
  EXPECT_LE((e.Jeq - fd_eq).cwiseAbs().maxCoeff(), 1e-5 * (1 + fd_eq.cwiseAbs().maxCoeff()));
  Eigen::Index r, c;
  const double err = (e.Jin - fd_in).cwiseAbs().maxCoeff(&r, &c);
  const std::vector<std::string> names = prob.evaluate(P, false, true).in_names;
  ASSERT_EQ(names.size(), static_cast<size_t>(e.in.size()));
  EXPECT_LE(err, 1e-5 * (1 + fd_in.cwiseAbs().maxCoeff()))
      << "inequality row " << r << " (" << names[static_cast<size_t>(r)] << ") column " << c
      << " exact " << e.Jin(r, c) << " fd " << fd_in(r, c);
  // each toe-phase row against its own size, and it moves with P
  int toe_rows = 0;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i].find("toe phase") == std::string::npos &&
        names[i].find("stance foot turned") == std::string::npos)
      continue;
    ++toe_rows;
    const Eigen::Index ri = static_cast<Eigen::Index>(i);
    EXPECT_GT(fd_in.row(ri).cwiseAbs().maxCoeff(), 1e-6) << names[i];
    EXPECT_LE((e.Jin.row(ri) - fd_in.row(ri)).cwiseAbs().maxCoeff(),
              1e-5 * (1 + fd_in.row(ri).cwiseAbs().maxCoeff()))
        << names[i];
  }
  // 5 points (s = 0, 3 nodes, 1): momentum 4, inertia 5, cone 10, template 24 each, stops
  // 14 and free points 3 at the 4 after s = 0 but heel 2 at s = 1; between the points
  // (gaps 0.11, 0.39, 0.39, 0.11: 2 + 7 + 7 + 2 instants) 3 free points each
  // and the foot angle's row
  EXPECT_EQ(toe_rows, 4 + 5 + 10 + 5 * 24 + 4 * 14 + 4 * 3 - 1 + 18 * 3 + 1);
}

TEST(BipedToePhaseDerivatives, RevoluteKneeAgainstDifferences) { check_derivatives(false); }
TEST(BipedToePhaseDerivatives, FourBarKneeAgainstDifferences) { check_derivatives(true); }

}  // namespace
}  // namespace sinew::biped
