// The interpreted backend and jit_compile: generated code agrees with GiNaC evaluation at
// random points for every kernel (and evaluate_all with null outputs), the cache, errors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "compiler/codegen/interpret.h"
#include "compiler/codegen/jit.h"
#include "tests/unit/test_codegen_fixtures.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

// One JIT cache per test process, removed at exit, so the tests really compile.
class CodegenJit : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    std::string tmpl = (fs::temp_directory_path() / "sinew-jit-XXXXXX").string();
    cache_ = mkdtemp(tmpl.data());
  }
  static void TearDownTestSuite() { fs::remove_all(cache_); }
  static JitOptions options() {
    JitOptions o;
    o.cache_dir = cache_.string();
    return o;
  }
  static fs::path cache_;
};
fs::path CodegenJit::cache_;

bool close(double a, double b) { return std::fabs(a - b) <= 1e-12 * (1.0 + std::fabs(b)); }

struct Point {
  std::vector<double> q, qd, p;
};

Point random_point(const KernelModel& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> angle(-1.5, 1.5), speed(-2.0, 2.0), scale(0.9, 1.1);
  Point x;
  for (int i = 0; i < m.nq(); ++i) {
    x.q.push_back(angle(rng));
    x.qd.push_back(speed(rng));
  }
  for (double d : m.p_defaults()) x.p.push_back(d * scale(rng));
  return x;
}

// Every kernel of generated and interpreted agree at 50 random points.
void expect_agree(const KernelModel& gen, const KernelModel& ref) {
  ASSERT_EQ(gen.nkernels(), ref.nkernels());
  std::mt19937 rng(12345);
  for (int n = 0; n < 50; ++n) {
    Point x = random_point(ref, rng);
    for (int k = 0; k < ref.nkernels(); ++k) {
      ASSERT_EQ(gen.shape(k).size(), ref.shape(k).size());
      std::vector<double> a(ref.shape(k).size()), b(a.size());
      gen.eval(k, x.q.data(), x.qd.data(), x.p.data(), a.data());
      ref.eval(k, x.q.data(), x.qd.data(), x.p.data(), b.data());
      for (size_t e = 0; e < a.size(); ++e)
        ASSERT_TRUE(close(a[e], b[e]))
            << ref.name() << "." << ref.kernel_name(k) << "[" << e << "] at point " << n
            << ": generated " << a[e] << ", interpreted " << b[e];
    }
  }
}

TEST_F(CodegenJit, PendulumAgreesWithInterpreted) {
  KernelSet ks = testing::pendulum_set();
  expect_agree(*jit_compile(ks, options()), InterpretedModel(ks));
}

TEST_F(CodegenJit, CableAgreesWithInterpreted) {
  KernelSet ks = testing::cable_set();
  expect_agree(*jit_compile(ks, options()), InterpretedModel(ks));
}

TEST_F(CodegenJit, SharedAgreesWithInterpreted) {
  KernelSet ks = testing::shared_sin_set();
  expect_agree(*jit_compile(ks, options()), InterpretedModel(ks));
}

// evaluate_all with every other output null: the others match the single kernels, and
// nothing is written outside the requested outputs.
TEST_F(CodegenJit, EvaluateAllMatchesKernelsAndSkipsNullOutputs) {
  for (const KernelSet& ks : {testing::pendulum_set(), testing::cable_set()}) {
    auto model = jit_compile(ks, options());
    auto table = std::dynamic_pointer_cast<FunctionTableModel>(model);
    ASSERT_TRUE(table);
    InterpretedModel ref(ks);
    std::mt19937 rng(7);
    const double guard = -12345.678;
    for (int n = 0; n < 20; ++n) {
      Point x = random_point(ref, rng);
      for (int parity = 0; parity < 2; ++parity) {
        std::vector<std::vector<double>> bufs;
        std::vector<double*> outs;
        for (int k = 0; k < model->nkernels(); ++k)
          bufs.emplace_back(static_cast<size_t>(model->shape(k).size() + 1), guard);
        for (int k = 0; k < model->nkernels(); ++k)
          outs.push_back(k % 2 == parity ? bufs[static_cast<size_t>(k)].data() : nullptr);
        table->info()->evaluate_all(x.q.data(), x.qd.data(), x.p.data(), outs.data());
        for (int k = 0; k < model->nkernels(); ++k) {
          const auto& buf = bufs[static_cast<size_t>(k)];
          const int size = model->shape(k).size();
          EXPECT_EQ(buf[static_cast<size_t>(size)], guard) << "wrote past " << ks.kernels[k].name;
          if (!outs[static_cast<size_t>(k)]) {
            for (double v : buf) EXPECT_EQ(v, guard) << "wrote into skipped " << ks.kernels[k].name;
            continue;
          }
          std::vector<double> want(static_cast<size_t>(size));
          ref.eval(k, x.q.data(), x.qd.data(), x.p.data(), want.data());
          for (int e = 0; e < size; ++e)
            EXPECT_TRUE(close(buf[static_cast<size_t>(e)], want[static_cast<size_t>(e)]))
                << ks.model << "." << ks.kernels[k].name << "[" << e << "]";
        }
      }
    }
  }
}

// qd = null: static kernels still work, alone and through evaluate_all (where qd-kernels
// would read zero velocities).
TEST_F(CodegenJit, NullQdIsFineForStaticKernels) {
  KernelSet ks = testing::pendulum_set();
  auto model = jit_compile(ks, options());
  InterpretedModel ref(ks);
  const double q[2] = {0.3, -0.7}, p[5] = {1.0, 0.5, 0.3, 0.25, 9.81};
  const int hess = model->require("potential_hessian");
  double a[4], b[4];
  model->eval(hess, q, nullptr, p, a);
  ref.eval(hess, q, nullptr, p, b);
  for (int e = 0; e < 4; ++e) EXPECT_TRUE(close(a[e], b[e]));
  std::vector<double*> outs(static_cast<size_t>(model->nkernels()), nullptr);
  double c[4];
  outs[static_cast<size_t>(hess)] = c;
  auto table = std::dynamic_pointer_cast<FunctionTableModel>(model);
  table->info()->evaluate_all(q, nullptr, p, outs.data());
  for (int e = 0; e < 4; ++e) EXPECT_EQ(a[e], c[e]);
}

TEST_F(CodegenJit, ModelTableDescribesTheKernelSet) {
  KernelSet ks = testing::cable_set();
  auto m = jit_compile(ks, options());
  EXPECT_EQ(m->name(), "cable_arm");
  EXPECT_EQ(m->nq(), 2);
  EXPECT_EQ(m->np(), 7);
  EXPECT_EQ(m->q_names(), ks.in.q_names);
  EXPECT_EQ(m->p_names(), ks.in.p_names);
  EXPECT_EQ(m->p_defaults(), ks.in.p_defaults);
  ASSERT_EQ(m->nkernels(), static_cast<int>(ks.kernels.size()));
  for (int k = 0; k < m->nkernels(); ++k) {
    EXPECT_EQ(m->kernel_name(k), ks.kernels[k].name);
    EXPECT_EQ(m->shape(k).rows, ks.kernels[k].rows());
    EXPECT_EQ(m->shape(k).cols, ks.kernels[k].cols());
  }
  EXPECT_EQ(m->backend().rfind("generated (jit: " + cache_.string(), 0), 0u) << m->backend();
  EXPECT_EQ(InterpretedModel(ks).backend(), "interpreted (GiNaC)");
}

TEST_F(CodegenJit, SecondCompileUsesTheCache) {
  KernelSet ks = testing::shared_sin_set();
  JitOptions o = options();
  o.verbose = true;
  o.extra_flags = {"-DSINEW_TEST_CACHE_KEY"};  // a cache entry of its own
  ::testing::internal::CaptureStderr();
  auto first = jit_compile(ks, o);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "compiling shared kernels (cached: no)\n");
  ::testing::internal::CaptureStderr();
  auto second = jit_compile(ks, o);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "compiling shared kernels (cached: yes)\n");
  EXPECT_EQ(first->backend(), second->backend());
  const double q[2] = {0.1, 0.2}, p[1] = {2.0};
  double a = 0, b = 1;
  first->eval(0, q, nullptr, p, &a);
  second->eval(0, q, nullptr, p, &b);
  EXPECT_EQ(a, b);
  EXPECT_DOUBLE_EQ(a, 2.0 * std::sin(0.3));
}

TEST_F(CodegenJit, CompilerFailureThrowsWithTheCompilerOutput) {
  JitOptions o = options();
  o.extra_flags = {"-fno-such-sinew-flag"};
  try {
    jit_compile(testing::shared_sin_set(), o);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("jit: compiling model 'shared' failed"), std::string::npos) << what;
    EXPECT_NE(what.find("no-such-sinew-flag"), std::string::npos) << what;  // compiler output
  }
}

TEST(CodegenInterpret, KnownValuesOfThePendulum) {
  InterpretedModel m(testing::pendulum_set());
  const double q[2] = {0.0, 0.0}, p[5] = {1.0, 0.5, 0.3, 0.25, 9.81};
  double u;
  m.eval(m.require("potential"), q, nullptr, p, &u);
  EXPECT_NEAR(u, -9.81 * (1.0 * 0.3 + 0.5 * (0.3 + 0.25)), 1e-14);
  const double q2[2] = {0.4, 0.3};
  double g[2];
  m.eval(m.require("potential_gradient"), q2, nullptr, p, g);
  // dU/dq2 = g m2 l2 sin(q1 + q2)
  EXPECT_NEAR(g[1], 9.81 * 0.5 * 0.25 * std::sin(0.7), 1e-14);
}

TEST(CodegenInterpret, MissingQdForAVelocityKernelThrowsNamingTheEntry) {
  InterpretedModel m(testing::pendulum_set());
  const double q[2] = {0.1, 0.2}, p[5] = {1.0, 0.5, 0.3, 0.25, 9.81};
  double t;
  try {
    m.eval(m.require("kinetic_energy"), q, nullptr, p, &t);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("interpreted model 'pendulum2': kernel 'kinetic_energy' "
                                         "entry [0][0] is not a real number"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sinew
