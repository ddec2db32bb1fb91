// The hand-written toy model the runtime tests rely on: every derivative kernel against
// central differences of the kernel it differentiates, Hessian symmetry; and StaticModel's
// checks of a model's kernels and parameters.
#include <gtest/gtest.h>

#include <random>

#include "runtime/analysis/static_model.h"
#include "tests/support/toy_models.h"

namespace sinew {
namespace {

class ToyDerivatives : public ::testing::Test {
 protected:
  toy::Chain chain{toy::three_link()};
  StaticModel model{chain, chain.info()};
  Eigen::VectorXd p = chain.defaults();
  std::mt19937 rng{7};

  void SetUp() override {
    p[model.cable_param(model.cable("b"))] = 12.0;  // F_b
    p[model.cable_param(model.cable("d"))] = -4.0;  // F_d
  }
  Eigen::VectorXd random_q() {
    std::uniform_real_distribution<double> u(-0.8, 0.8);
    Eigen::VectorXd q(3);
    for (int i = 0; i < 3; ++i) q[i] = u(rng);
    return q;
  }
  // central difference of f (a matrix-valued function of q) along q_j
  template <class F>
  static Eigen::MatrixXd dq(F f, const Eigen::VectorXd& q, int j) {
    const double h = 1e-6;
    Eigen::VectorXd qp = q, qm = q;
    qp[j] += h;
    qm[j] -= h;
    return (Eigen::MatrixXd(f(qp)) - Eigen::MatrixXd(f(qm))) / (2 * h);
  }
};

TEST_F(ToyDerivatives, GradientAndHessianOfPotential) {
  for (int t = 0; t < 5; ++t) {
    const Eigen::VectorXd q = random_q();
    const Eigen::VectorXd g = model.potential_gradient(q, p);
    const Eigen::MatrixXd H = model.potential_hessian(q, p);
    for (int j = 0; j < 3; ++j) {
      auto U = [&](const Eigen::VectorXd& x) {
        return Eigen::MatrixXd::Constant(1, 1, model.potential(x, p));
      };
      EXPECT_NEAR(dq(U, q, j)(0, 0), g[j], 1e-6);
      auto G = [&](const Eigen::VectorXd& x) { return model.potential_gradient(x, p); };
      EXPECT_LT((dq(G, q, j) - H.col(j)).norm(), 1e-6);
    }
    EXPECT_LT((H - H.transpose()).norm(), 1e-12);
  }
}

TEST_F(ToyDerivatives, CableLengthJacobianAndHessian) {
  const Eigen::VectorXd q = random_q();
  const Eigen::MatrixXd J = model.cable_length_jacobian(q, p);
  const Eigen::MatrixXd H = model.cable_length_hessian(q, p);
  ASSERT_EQ(H.rows(), 4 * 3);
  for (int j = 0; j < 3; ++j) {
    auto l = [&](const Eigen::VectorXd& x) { return model.cable_lengths(x, p); };
    EXPECT_LT((dq(l, q, j) - J.col(j)).norm(), 1e-8);
    auto Jl = [&](const Eigen::VectorXd& x) { return model.cable_length_jacobian(x, p); };
    const Eigen::MatrixXd dJ = dq(Jl, q, j);
    for (int i = 0; i < 4; ++i) EXPECT_LT((dJ.row(i).transpose() - H.block(i * 3, j, 3, 1)).norm(), 1e-7);
  }
  // the point-to-point cable really is nonlinear in q
  EXPECT_GT(H.block(2 * 3, 0, 3, 3).norm(), 1e-3);
}

TEST_F(ToyDerivatives, StaticResidualJacobianAndParameterDerivative) {
  const Eigen::VectorXd q = random_q();
  const Eigen::MatrixXd J = model.static_residual_jacobian(q, p);
  for (int j = 0; j < 3; ++j) {
    auto R = [&](const Eigen::VectorXd& x) { return model.static_residual(x, p); };
    EXPECT_LT((dq(R, q, j) - J.col(j)).norm(), 1e-6);
  }
  const Eigen::MatrixXd dp = model.static_residual_dp(q, p);
  for (int k = 0; k < model.np(); ++k) {
    const double h = 1e-6 * std::max(1.0, std::abs(p[k]));
    Eigen::VectorXd pp = p, pm = p;
    pp[k] += h;
    pm[k] -= h;
    const Eigen::VectorXd fd = (model.static_residual(q, pp) - model.static_residual(q, pm)) / (2 * h);
    EXPECT_LT((fd - dp.col(k)).norm(), 1e-6 * std::max(1.0, fd.norm())) << chain.p_names()[k];
  }
}

TEST_F(ToyDerivatives, ComJacobianAndTensions) {
  const Eigen::VectorXd q = random_q();
  const int kjac = chain.require("com_jacobian");
  Eigen::Matrix<double, 2, 3, Eigen::RowMajor> Jc;
  chain.eval(kjac, q.data(), nullptr, p.data(), Jc.data());
  for (int j = 0; j < 3; ++j) {
    auto c = [&](const Eigen::VectorXd& x) { return Eigen::VectorXd(model.com(x, p)); };
    EXPECT_LT((dq(c, q, j) - Jc.col(j)).norm(), 1e-8);
  }
  const Eigen::VectorXd l = model.cable_lengths(q, p), T = model.cable_tensions(q, p);
  EXPECT_DOUBLE_EQ(T[0], 800 * (l[0] - 0.49));
  EXPECT_DOUBLE_EQ(T[1], 12.0);
  EXPECT_DOUBLE_EQ(T[2], 500 * (l[2] - 0.15));
  EXPECT_DOUBLE_EQ(T[3], -4.0);
}

TEST(StaticModelChecks, MissingCableParameterIsNamed) {
  toy::Chain chain{toy::three_link()};
  StaticModelInfo info = chain.info();
  info.cable_names[0] = "long";
  try {
    StaticModel model(chain, info);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(),
                 "model 'toy_chain': cable 'long' is elastic but the model has no parameter "
                 "'active_long' (parameters: m, g, k_joint, K_a, lv_a, K_c, lv_c, F_b, F_d, "
                 "active_a, active_c)");
  }
}

TEST(StaticModelChecks, CableCountMustMatchKernelRows) {
  toy::Chain chain{toy::three_link()};
  StaticModelInfo info = chain.info();
  info.cable_names.pop_back();
  info.inextensible.pop_back();
  info.tension_only.pop_back();
  try {
    StaticModel model(chain, info);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "model 'toy_chain': kernel 'cable_lengths' is 4x1, expected 3x1");
  }
}

TEST(StaticModelChecks, UnknownCableListsKnownOnes) {
  toy::Chain chain{toy::three_link()};
  StaticModel model(chain, chain.info());
  try {
    model.cable("long");
    FAIL() << "expected an error";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "model 'toy_chain' has no cable 'long' (cables: a, b, c, d)");
  }
}

}  // namespace
}  // namespace sinew
