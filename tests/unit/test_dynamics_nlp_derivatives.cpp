// The optional derivative kernels for trajectory optimisation (BuildOptions::nlp_derivatives,
// `sinew compile --nlp-derivatives`): bias_dq, bias_dqd, mass_matrix_dq, and for loops and
// contacts <jacobian>_dq, <bias>_dq, <bias>_dqd. Checked against central differences of
// the kernels they differentiate, on a planar floating chain with a closed loop and a
// contact (every kind of row), generated code (JIT) and interpreted evaluation alike; and
// off by default.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <random>

#include "compiler/codegen/interpret.h"
#include "compiler/codegen/jit.h"
#include "test_dynamics_models.h"

namespace sinew::testing {
namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vecd = std::vector<double>;

Mat eval(const KernelModel& m, const std::string& k, const Vecd& q, const Vecd& qd) {
  const int id = m.require(k);
  Mat out(m.shape(id).rows, m.shape(id).cols);
  m.eval(id, q.data(), qd.data(), nullptr, out.data());
  return out;
}

// column k = d vec(f) / d x_k, x = q (wrt_qd false) or qd, by central differences
Mat fd(const KernelModel& m, const std::string& f, Vecd q, Vecd qd, bool wrt_qd) {
  const Mat f0 = eval(m, f, q, qd);
  Vecd& x = wrt_qd ? qd : q;
  Mat d(f0.size(), x.size());
  const double h = 1e-6;
  for (size_t k = 0; k < x.size(); ++k) {
    const double x0 = x[k];
    x[k] = x0 + h;
    const Mat a = eval(m, f, q, qd);
    x[k] = x0 - h;
    const Mat b = eval(m, f, q, qd);
    x[k] = x0;
    const Mat diff = (a - b) / (2 * h);
    d.col(static_cast<Eigen::Index>(k)) = Eigen::Map<const Eigen::VectorXd>(diff.data(), diff.size());
  }
  return d;
}

void expect_close(const Mat& a, const Mat& b, double tol, const std::string& what) {
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.cols(), b.cols()) << what;
  if (b.size() == 0) return;
  const double scale = 1 + b.cwiseAbs().maxCoeff();
  EXPECT_LE((a - b).cwiseAbs().maxCoeff(), tol * scale) << what;
}

TEST(DynamicsNlpDerivatives, AgreeWithDifferencesOfTheirKernels) {
  std::mt19937 rng(31);
  const Mechanism mech = to_mechanism(planar_looped_chain(rng));
  BuildOptions opt;
  opt.dynamics = DynamicsMode::On;
  opt.nlp_derivatives = true;
  const KernelSet ks = derive_kernels(build_model(mech, opt));
  JitOptions jo;
  jo.cache_dir = std::string(SINEW_TEST_CACHE_DIR) + "/jit";
  jo.extra_flags = {"-O0"};
  const std::shared_ptr<KernelModel> gen = jit_compile(ks, jo);
  const InterpretedModel interp(ks);
  const size_t n = mech.coords.size();
  for (int trial = 0; trial < 10; ++trial) {
    Vecd q(n), qd(n);
    for (size_t i = 0; i < n; ++i) {
      q[i] = uniform(rng, -1.2, 1.2);
      qd[i] = uniform(rng, -1.5, 1.5);
    }
    const std::string at = " (trial " + std::to_string(trial) + ")";
    expect_close(eval(*gen, "bias_dq", q, qd), fd(*gen, "bias", q, qd, false), 1e-6, "dh/dq" + at);
    expect_close(eval(*gen, "bias_dqd", q, qd), fd(*gen, "bias", q, qd, true), 1e-6,
                 "dh/dqd" + at);
    expect_close(eval(*gen, "mass_matrix_dq", q, qd), fd(*gen, "mass_matrix", q, qd, false), 1e-6,
                 "dM/dq" + at);
    for (const std::string group : {"constraint", "contact"}) {
      expect_close(eval(*gen, group + "_jacobian_dq", q, qd),
                   fd(*gen, group + "_jacobian", q, qd, false), 1e-6, group + " dJ/dq" + at);
      expect_close(eval(*gen, group + "_bias_dq", q, qd), fd(*gen, group + "_bias", q, qd, false),
                   1e-6, group + " dbias/dq" + at);
      expect_close(eval(*gen, group + "_bias_dqd", q, qd),
                   fd(*gen, group + "_bias", q, qd, true), 1e-6, group + " dbias/dqd" + at);
    }
    for (int k = 0; k < gen->nkernels(); ++k) {
      const std::string& name = gen->kernel_name(k);
      expect_close(eval(*gen, name, q, qd), eval(interp, name, q, qd), 1e-12, name + at);
    }
  }
}

TEST(DynamicsNlpDerivatives, OffByDefault) {
  std::mt19937 rng(32);
  const Mechanism mech = to_mechanism(planar_looped_chain(rng));
  const KernelSet ks = dynamics_kernels(mech);
  EXPECT_NE(ks.find("bias"), nullptr);
  EXPECT_EQ(ks.find("bias_dq"), nullptr);
  EXPECT_EQ(ks.find("constraint_jacobian_dq"), nullptr);
}

// the CLI switch: sinew compile --nlp-derivatives
TEST(DynamicsNlpDerivatives, CompileFlag) {
  const std::string out = std::string(SINEW_BINARY_DIR) + "/nlp_flag";
  const std::string cmd = std::string(SINEW_SINEW_EXE) + " compile " SINEW_SOURCE_DIR
                          "/specs/double_pendulum_plus.yaml --dynamics on --nlp-derivatives -o '" +
                          out + "' > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream h(out + "/double_pendulum_plus/double_pendulum_plus.h");
  const std::string text((std::istreambuf_iterator<char>(h)), std::istreambuf_iterator<char>());
  for (const char* k : {"bias_dq(", "bias_dqd(", "mass_matrix_dq("})
    EXPECT_NE(text.find(std::string("double_pendulum_plus_") + k), std::string::npos) << k;
}

}  // namespace
}  // namespace sinew::testing
