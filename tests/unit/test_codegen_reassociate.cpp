// The reassociation pass (compiler/codegen/reassociate.h): it shortens the longest path,
// keeps the values, never adds operations and keeps shared partial sums.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "compiler/codegen/cse.h"
#include "compiler/codegen/pipeline.h"
#include "compiler/codegen/reassociate.h"
#include "compiler/codegen/schedule.h"
#include "tests/unit/ir_evaluate.h"
#include "tests/unit/spec_lowerings.h"

namespace sinew::codegen {
namespace {

// Both programs evaluate alike at random (q, p), relative to the largest output.
void expect_same_values(const Program& a, const Program& b, int nq, int np) {
  const Function fa = schedule(a), fb = schedule(b);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int n = 0; n < 50; ++n) {
    std::vector<double> q(nq), p(np);
    for (double& x : q) x = u(rng);
    for (double& x : p) x = u(rng);
    const auto va = ir_outputs(fa, q, {}, p), vb = ir_outputs(fb, q, {}, p);
    ASSERT_EQ(va.size(), vb.size());
    for (size_t e = 0; e < va.size(); ++e)
      EXPECT_NEAR(va[e], vb[e], 1e-14 * (1 + std::fabs(va[e]))) << e;
  }
}

// The diagonal of a chain's mass matrix as lowering builds it: d_k = (d_{k+1} + c_k) + t_k,
// with c_k parameter-only and t_k from a sine. The parameter term joins t_k first, so each
// step down the chain costs one addition on the path instead of two.
TEST(Reassociate, TakesTheTermsThatAreReadyFirst) {
  Program p;
  Builder b(p);
  const int n = 6;
  int d = b.mul(b.input(InputKind::P, 0), b.call(Fn::Sin, b.input(InputKind::Q, 0)));
  for (int k = 1; k < n; ++k) {
    const int t = b.mul(b.input(InputKind::P, k), b.call(Fn::Sin, b.input(InputKind::Q, k)));
    d = b.add(b.add(d, b.mul(b.input(InputKind::P, k), b.input(InputKind::P, k + n))), t);
    p.outputs.push_back({d});  // every partial diagonal is an output (shared)
  }
  int regrouped = 0;
  const Program r = reassociate(p, &regrouped);
  EXPECT_EQ(regrouped, n - 1);
  EXPECT_EQ(count_ops(schedule(r)).total(), count_ops(schedule(p)).total());
  // sine, multiplication, then one addition per step instead of two
  EXPECT_EQ(critical_path(p), kCallLatency + 1 + 2 * (n - 1));
  EXPECT_EQ(critical_path(r), kCallLatency + 1 + 1 + (n - 1));
  expect_same_values(p, r, n, 2 * n);
}

// Subtractions and negations inside a cluster become signs of its terms; the rebuilt sum
// needs no negation when one term is positive, and a product cluster is regrouped the same
// way (the parameters' product first, so prepare can compute it).
TEST(Reassociate, KeepsSignsAndNeverAddsOperations) {
  Program p;
  Builder b(p);
  auto q = [&](int i) { return b.input(InputKind::Q, i); };
  auto pa = [&](int i) { return b.input(InputKind::P, i); };
  const int s0 = b.call(Fn::Sin, q(0)), s1 = b.call(Fn::Sin, q(1)), c2 = b.call(Fn::Cos, q(2));
  p.outputs.push_back({b.sub(b.sub(s0, b.sub(s1, pa(0))), b.neg(b.mul(pa(1), c2)))});
  p.outputs.push_back({b.neg(b.add(b.add(s0, pa(2)), s1))});
  p.outputs.push_back({b.mul(b.mul(b.mul(s0, pa(0)), s1), pa(1))});
  const Program r = reassociate(p);
  const OpCounts before = count_ops(schedule(p)), after = count_ops(schedule(r));
  EXPECT_LE(after.total(), before.total());
  EXPECT_LE(after.add, before.add);
  EXPECT_LE(critical_path(r), critical_path(p));
  expect_same_values(p, r, 3, 3);
  // the product: (p0 p1) is parameter-only and formed first; s0 s1 then one multiplication
  const Function f = schedule(r);
  bool params_first = false;
  for (const Instr& in : f.code)
    params_first |= in.op == Op::Mul && f.code[in.a].op == Op::Input &&
                    f.code[in.b].op == Op::Input && f.code[in.a].input == InputKind::P &&
                    f.code[in.b].input == InputKind::P;
  EXPECT_TRUE(params_first);
}

// A partial sum used twice is a boundary: regrouping across it would compute it twice.
TEST(Reassociate, LeavesSharedPartialSumsShared) {
  Program p;
  Builder b(p);
  const int s0 = b.call(Fn::Sin, b.input(InputKind::Q, 0));
  const int shared = b.add(s0, b.input(InputKind::P, 0));
  p.outputs.push_back({b.add(shared, b.input(InputKind::P, 1))});
  p.outputs.push_back({b.add(shared, b.input(InputKind::P, 2))});
  const Program r = reassociate(p);
  EXPECT_EQ(count_ops(schedule(r)).add, 3);
  expect_same_values(p, r, 1, 3);
}

// Every spec's evaluate_all keeps its values with the vector-trig lowering, needs no more
// operations and has no longer a path than with the angle sums alone.
TEST(Reassociate, EverySpecKeepsItsValuesWithAShorterPath) {
  int specs = 0, shorter = 0;
  for (const auto& [name, ks] : spec_kernel_sets()) {
    ++specs;
    LowerOptions sums_only;
    sums_only.angle_sums = true;
    const LoweredModel a = lower_model(ks, {}, sums_only),
                       b = lower_model(ks, {}, LowerOptions::for_vector_trig(true));
    expect_same_outputs(a.all, b.all, ks, 13, 1e-12, name);
    EXPECT_LE(count_ops(b.all).total(), count_ops(a.all).total()) << name;
    EXPECT_LE(critical_path(b.all), critical_path(a.all)) << name;
    shorter += critical_path(b.all) < critical_path(a.all);
    for (size_t k = 0; k < a.kernels.size(); ++k)
      EXPECT_LE(count_ops(b.kernels[k]).total(), count_ops(a.kernels[k]).total())
          << name << " kernel " << k;
  }
  EXPECT_GE(specs, 10);
  EXPECT_GE(shorter, 10);  // all eleven today
}

}  // namespace
}  // namespace sinew::codegen
