// The solvers' inner loops allocate nothing once their workspace exists: the equilibrium
// residual and Jacobian (EquilibriumEquations), the stiffness at an equilibrium
// (equilibrium_stiffness into a matrix), and the damped Newton iteration of solve_nonlinear.
//
// How allocations are counted: every heap allocation of the process goes through malloc
// (operator new calls it, and so does Eigen's aligned_malloc), so this file replaces malloc
// and its relatives for the whole test_runtime executable (allowed by glibc: "Replacing
// malloc" in its manual) with functions that count and forward to glibc's own allocator
// (__libc_malloc and friends). Under AddressSanitizer, which owns malloc, the count comes
// from its public allocation hook instead (__sanitizer_install_malloc_and_free_hooks). The
// counter is one atomic; the tests count on the main thread with no other thread running.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <malloc.h>

#include "generated/registry.h"
#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"
#include "runtime/kernel_model.h"

#include "tests/unit/sanitizer_build.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

#ifdef SINEW_UNDER_ASAN
// from <sanitizer/allocator_interface.h>, which gcc does not install; libasan exports it
extern "C" int __sanitizer_install_malloc_and_free_hooks(
    void (*malloc_hook)(const volatile void*, size_t), void (*free_hook)(const volatile void*));

namespace {
void count_malloc(const volatile void*, size_t) { g_allocations.fetch_add(1); }
void ignore_free(const volatile void*) {}
const int g_hooks_installed = __sanitizer_install_malloc_and_free_hooks(count_malloc, ignore_free);
}  // namespace
#else
extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void* __libc_memalign(size_t, size_t);
void __libc_free(void*);

void* malloc(size_t n) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(n);
}
void* calloc(size_t n, size_t size) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_calloc(n, size);
}
void* realloc(void* p, size_t n) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_realloc(p, n);
}
void* memalign(size_t align, size_t n) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  return __libc_memalign(align, n);
}
void* aligned_alloc(size_t align, size_t n) noexcept { return memalign(align, n); }
int posix_memalign(void** out, size_t align, size_t n) noexcept {
  void* p = memalign(align, n);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) noexcept { __libc_free(p); }
}
#endif

namespace sinew {
namespace {

long allocations() { return g_allocations.load(); }

// The quail leg's linked kernels, held at the length its cable has at a pose near the
// measured one, and a start a little away from the equilibrium.
class QuailWorkspace : public ::testing::Test {
 protected:
  void SetUp() override {
    const sinew_model_info* info = linked_model("quail_leg");
    ASSERT_NE(info, nullptr);
    kernels = open_model(info);
    statics = std::make_unique<StaticModel>(*kernels, static_model_info(*kernels));
    p = Eigen::Map<const Eigen::VectorXd>(kernels->p_defaults().data(), kernels->np());
    q0 = Eigen::VectorXd::Constant(kernels->nq(), 0.3);
    const Eigen::VectorXd l = statics->cable_lengths(q0, p);
    for (int c : statics->inextensible_cables()) {
      lengths.conservativeResize(lengths.size() + 1);
      lengths[lengths.size() - 1] = l[c];
    }
  }

  std::shared_ptr<KernelModel> kernels;
  std::unique_ptr<StaticModel> statics;
  Eigen::VectorXd p, q0, lengths;
};

TEST(AllocationCounter, SeesEigenAndOperatorNew) {
  static void* volatile sink = nullptr;  // keeps the compiler from eliding the new
  const long before = allocations();
  {
    Eigen::VectorXd v(100);  // Eigen's aligned_malloc
    v.setZero();
    sink = new int(3);  // operator new
    delete static_cast<int*>(sink);
    EXPECT_EQ(v.sum(), 0);
  }
  EXPECT_GE(allocations() - before, 2);
}

TEST_F(QuailWorkspace, ResidualAndJacobianAllocateNothing) {
  const EquilibriumEquations eq(*statics, p, lengths, true);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(eq.size()), F(eq.size());
  x.head(kernels->nq()) = q0;
  Eigen::MatrixXd J(eq.size(), eq.size());
  eq.residual(x, F);  // warm-up
  eq.jacobian(x, J);
  const long before = allocations();
  double sum = 0;
  for (int i = 0; i < 200; ++i) {
    x[0] = 0.3 + 1e-4 * i;
    eq.residual(x, F);
    eq.jacobian(x, J);
    sum += F.sum() + J.sum();
  }
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

TEST_F(QuailWorkspace, CriticalPointEquationsAllocateNothing) {
  const EquilibriumEquations eq(*statics, p, Eigen::VectorXd(0), false);
  Eigen::VectorXd F(eq.size());
  Eigen::MatrixXd J(eq.size(), eq.size());
  eq.residual(q0, F);
  eq.jacobian(q0, J);
  const long before = allocations();
  for (int i = 0; i < 200; ++i) {
    eq.residual(q0, F);
    eq.jacobian(q0, J);
  }
  EXPECT_EQ(allocations() - before, 0);
}

TEST_F(QuailWorkspace, StiffnessIntoAMatrixAllocatesNothing) {
  Eigen::MatrixXd H(kernels->nq(), kernels->nq());
  equilibrium_stiffness(*statics, q0, p, H);
  const Eigen::MatrixXd expected = equilibrium_stiffness(*statics, q0, p);
  EXPECT_EQ(H, expected);
  const long before = allocations();
  for (int i = 0; i < 200; ++i) equilibrium_stiffness(*statics, q0, p, H);
  EXPECT_EQ(allocations() - before, 0);
}

// Damped Newton on the quail's equilibrium: a solve stopped after 2 iterations and one
// stopped after 4 allocate the same (the result, its message and the per-solve workspace):
// the iterations in between allocate nothing.
TEST_F(QuailWorkspace, NewtonIterationsAllocateNothing) {
  const EquilibriumEquations eq(*statics, p, lengths, true);
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(eq.size());
  x0.head(kernels->nq()) = q0 + Eigen::VectorXd::Constant(kernels->nq(), 0.05);
  NonlinearOptions opt;
  opt.method = NonlinearMethod::DampedNewton;
  opt.tol = 0;  // never reached: every solve runs to its iteration limit
  auto count = [&](int iterations) {
    opt.max_iterations = iterations;
    const long before = allocations();
    const NonlinearResult r = solve_nonlinear(eq.system(), x0, opt);
    const long used = allocations() - before;
    EXPECT_EQ(r.iterations, iterations) << r.message;
    EXPECT_FALSE(r.converged);
    return used;
  };
  count(2);  // warm-up
  const long few = count(2), many = count(4);
  EXPECT_EQ(many, few);
  EXPECT_GT(few, 0);  // the result and its message
}

// The same on a toy system that Newton approaches only linearly (F = x^3 has a triple root
// at 0), so the iterations keep going: 20 and 80 iterations allocate alike.
TEST(NonlinearWorkspace, NewtonIterationCountDoesNotChangeAllocations) {
  NonlinearSystem s;
  s.n = 3;
  s.residual = [](const Eigen::VectorXd& x, Eigen::VectorXd& F) { F = x.array().cube(); };
  s.jacobian = [](const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
    J.setZero();
    J.diagonal() = 3 * x.array().square();
  };
  NonlinearOptions opt;
  opt.method = NonlinearMethod::DampedNewton;
  opt.tol = 0;
  const Eigen::VectorXd x0 = Eigen::Vector3d(1.0, -0.5, 2.0);
  auto count = [&](int iterations) {
    opt.max_iterations = iterations;
    const long before = allocations();
    const NonlinearResult r = solve_nonlinear(s, x0, opt);
    const long used = allocations() - before;
    EXPECT_EQ(r.iterations, iterations) << r.message;
    return used;
  };
  count(20);
  EXPECT_EQ(count(80), count(20));
}

}  // namespace
}  // namespace sinew
