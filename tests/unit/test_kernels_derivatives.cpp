// Every derived kernel of every spec, three ways:
//  - against central differences of the kernel it is the derivative of, at random points;
//  - identities: Hessians symmetric, static_residual = dU/dq + sum F dl/dq, tensions;
//  - the linked generated code against the interpreted GiNaC evaluation of the same
//    expressions, to 1e-12.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "compiler/codegen/interpret.h"
#include "compiler/pipeline.h"
#include "generated/registry.h"
#include "tests/unit/sanitizer_build.h"

namespace sinew {
namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// qd: for the velocity-dependent dynamics kernels (bias, kinetic_energy, ...); the static
// ones ignore it
Mat eval(const KernelModel& m, const std::string& k, const std::vector<double>& q,
         const std::vector<double>& p, const std::vector<double>* qd = nullptr) {
  const int id = m.require(k);
  Mat out(m.shape(id).rows, m.shape(id).cols);
  std::vector<double> zero(q.size(), 0.0);
  m.eval(id, q.data(), (qd ? *qd : zero).data(), p.data(), out.data());
  return out;
}


class Derivatives : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    compiled = compile_spec(std::string(SINEW_SOURCE_DIR) + "/specs/" + GetParam() + ".yaml");
    const sinew_model_info* info = linked_model(compiled.kernels.model);
    ASSERT_NE(info, nullptr);
    gen = std::make_unique<FunctionTableModel>(info, "linked");
    interp = std::make_unique<InterpretedModel>(compiled.kernels);
  }
  // a random configuration near the reference, and parameters near their defaults (cable
  // forces and switches random too)
  void draw(std::mt19937& rng, std::vector<double>& q, std::vector<double>& p) {
    std::uniform_real_distribution<double> u(-0.3, 0.3), s(0.8, 1.2);
    q = compiled.mech->reference_q;
    for (double& x : q) x += u(rng);
    p = gen->p_defaults();
    for (size_t i = 0; i < p.size(); ++i) {
      const std::string& n = gen->p_names()[i];
      if (n.rfind("F_", 0) == 0) p[i] = 1 + u(rng);
      else p[i] *= s(rng);
    }
  }
  CompiledSpec compiled;
  std::unique_ptr<FunctionTableModel> gen;
  std::unique_ptr<InterpretedModel> interp;
};

// d(kernel f)/dq by central differences, column j = d/dq_j of vec(f)
Mat fd_q(const KernelModel& m, const std::string& f, std::vector<double> q,
         const std::vector<double>& p, double h = 1e-6) {
  const Mat f0 = eval(m, f, q, p);
  Mat d(f0.size(), q.size());
  // no entries (a model without cables): a column of an empty matrix would be a null
  // pointer plus an offset, undefined behaviour that clang's sanitizer reports
  if (f0.size() == 0) return d;
  for (size_t j = 0; j < q.size(); ++j) {
    const double x = q[j];
    q[j] = x + h;
    const Mat a = eval(m, f, q, p);
    q[j] = x - h;
    const Mat b = eval(m, f, q, p);
    q[j] = x;
    const Mat diff = (a - b) / (2 * h);
    d.col(j) = Eigen::Map<const Eigen::VectorXd>(diff.data(), diff.size());
  }
  return d;
}

void expect_close(const Mat& a, const Mat& b, double tol, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  if (b.size() == 0) return;
  const double scale = 1 + b.cwiseAbs().maxCoeff();
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol * scale) << what << "\n" << a << "\nvs\n" << b;
}

TEST_P(Derivatives, AgreeWithCentralDifferences) {
  std::mt19937 rng(42);
  const int n = gen->nq();
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q, p;
    draw(rng, q, p);
    const std::string at = " (trial " + std::to_string(trial) + ")";
    expect_close(eval(*gen, "potential_gradient", q, p).transpose(),
                 fd_q(*gen, "potential", q, p), 1e-7, "dU/dq" + at);
    expect_close(eval(*gen, "potential_hessian", q, p), fd_q(*gen, "potential_gradient", q, p),
                 1e-6, "d2U/dq2" + at);
    expect_close(eval(*gen, "cable_length_jacobian", q, p), fd_q(*gen, "cable_lengths", q, p),
                 1e-7, "dl/dq" + at);
    // d(jacobian row i)/dq = block i of the length Hessian
    const Mat dj = fd_q(*gen, "cable_length_jacobian", q, p);  // (nc*n) x n, row i*n + j
    const Mat hl = eval(*gen, "cable_length_hessian", q, p);
    expect_close(hl, dj, 1e-6, "d2l/dq2" + at);
    expect_close(eval(*gen, "com_jacobian", q, p), fd_q(*gen, "com", q, p), 1e-7, "dcom/dq" + at);
    expect_close(eval(*gen, "static_residual_jacobian", q, p),
                 fd_q(*gen, "static_residual", q, p), 1e-6, "d residual/dq" + at);
    // d residual / dp by central differences in each parameter (np > 0 only)
    if (gen->find("static_residual_dp") < 0) continue;
    const Mat dp = eval(*gen, "static_residual_dp", q, p);
    for (int j = 0; j < gen->np(); ++j) {
      std::vector<double> pa = p, pb = p;
      const double h = 1e-6 * (1 + std::fabs(p[j]));
      pa[j] += h;
      pb[j] -= h;
      const Mat d = (eval(*gen, "static_residual", q, pa) - eval(*gen, "static_residual", q, pb)) /
                    (2 * h);
      expect_close(dp.col(j), d, 1e-6, "d residual/d" + gen->p_names()[j] + at);
    }
    (void)n;
  }
}

// The dynamics kernels of the dynamic specs, against differences of the others:
// gravity = dU/dq, constraint and contact Jacobians = d(position)/dq, T = qd^T M qd / 2 and
// the bias from the Lagrangian, h_i = sum_jk dM_ij/dq_k qd_j qd_k - 1/2 qd^T dM/dq_i qd + G_i
// with dM/dq by central differences.
TEST_P(Derivatives, DynamicsKernelsAgreeWithDifferences) {
  if (gen->find("mass_matrix") < 0) GTEST_SKIP() << "no dynamics kernels";
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const int n = gen->nq();
  for (int trial = 0; trial < 10; ++trial) {
    std::vector<double> q, p, qd(n);
    draw(rng, q, p);
    for (double& v : qd) v = u(rng);
    const std::string at = " (trial " + std::to_string(trial) + ")";
    expect_close(eval(*gen, "gravity", q, p), eval(*gen, "potential_gradient", q, p), 1e-13,
                 "G = dU/dq" + at);
    if (gen->find("constraints") >= 0)
      expect_close(eval(*gen, "constraint_jacobian", q, p), fd_q(*gen, "constraints", q, p),
                   1e-7, "dPhi/dq" + at);
    if (gen->find("contact_positions") >= 0)
      expect_close(eval(*gen, "contact_jacobian", q, p), fd_q(*gen, "contact_positions", q, p),
                   1e-7, "dr/dq" + at);
    const Mat M = eval(*gen, "mass_matrix", q, p);
    const Eigen::Map<const Eigen::VectorXd> v(qd.data(), n);
    expect_close(eval(*gen, "kinetic_energy", q, p, &qd),
                 Mat::Constant(1, 1, 0.5 * v.dot(M * v)), 1e-13, "T = qd'M qd/2" + at);
    const Mat dM = fd_q(*gen, "mass_matrix", q, p);  // row i*n + j: d M_ij / dq_k in col k
    Eigen::VectorXd h = eval(*gen, "gravity", q, p).col(0);
    for (int i = 0; i < n; ++i) {
      double a = 0, b = 0;
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          a += dM(i * n + j, k) * qd[j] * qd[k];
          b += dM(j * n + k, i) * qd[j] * qd[k];
        }
      h[i] += a - 0.5 * b;
    }
    expect_close(eval(*gen, "bias", q, p, &qd), h, 1e-6, "h from the Lagrangian" + at);
  }
}

TEST_P(Derivatives, Identities) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q, p;
    draw(rng, q, p);
    const Mat H = eval(*gen, "potential_hessian", q, p);
    EXPECT_EQ((H - H.transpose()).cwiseAbs().maxCoeff(), 0.0) << "Hessian not exactly symmetric";
    const Mat hl = eval(*gen, "cable_length_hessian", q, p);
    const int n = gen->nq();
    for (int i = 0; i < hl.rows() / n; ++i) {
      const Mat b = hl.block(i * n, 0, n, n);
      EXPECT_EQ((b - b.transpose()).cwiseAbs().maxCoeff(), 0.0);
    }
    // static_residual = dU/dq + sum over inextensible cables of F_i dl_i/dq
    Mat r = eval(*gen, "potential_gradient", q, p);
    const Mat J = eval(*gen, "cable_length_jacobian", q, p);
    const Mat T = eval(*gen, "cable_tensions", q, p);
    for (const Cable& c : compiled.mech->cables) {
      const int i = static_cast<int>(&c - compiled.mech->cables.data());
      if (c.model == CableModel::Inextensible) r += T(i, 0) * J.row(i).transpose();
    }
    expect_close(eval(*gen, "static_residual", q, p), r, 1e-13, "residual identity");
  }
}

TEST_P(Derivatives, GeneratedEqualsInterpreted) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-2, 2);
  // GiNaC's interpreted evaluation costs 3.6 s per state of the biped under ASan; the
  // sanitizer pass looks for memory errors, which two states exercise as well as five
#ifdef SINEW_UNDER_ASAN
  const int trials = 2;
#else
  const int trials = 5;
#endif
  for (int trial = 0; trial < trials; ++trial) {
    std::vector<double> q, p, qd(gen->nq());
    draw(rng, q, p);
    for (double& v : qd) v = u(rng);
    for (int k = 0; k < gen->nkernels(); ++k) {
      const std::string& name = gen->kernel_name(k);
      ASSERT_EQ(interp->kernel_name(k), name);
      expect_close(eval(*gen, name, q, p, &qd), eval(*interp, name, q, p, &qd), 1e-12, name);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Specs, Derivatives,
                         ::testing::Values("quail_leg", "quail_leg_finger_left",
                                           "quail_leg_3cables", "quail_leg_bio4",
                                           "double_pendulum_plus", "double_pendulum_minus",
                                           "four_bar_biped", "revolute_knee_biped",
                                           "human_leg"));

}  // namespace
}  // namespace sinew
