// The angle-sum pass (compiler/codegen/angle_sums.h): what it recognises, what it must not,
// and that every spec's kernels keep their values with it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "compiler/codegen/angle_sums.h"
#include "compiler/codegen/cse.h"
#include "compiler/codegen/pipeline.h"
#include "compiler/codegen/schedule.h"
#include "tests/unit/ir_evaluate.h"
#include "tests/unit/spec_lowerings.h"

namespace sinew::codegen {
namespace {

// A Program of one output per expression built by make(b, q0, q1, q2).
template <class Make>
Program program(Make make) {
  Program p;
  Builder b(p);
  const int q0 = b.input(InputKind::Q, 0), q1 = b.input(InputKind::Q, 1),
            q2 = b.input(InputKind::Q, 2);
  for (int v : make(b, q0, q1, q2)) p.outputs.push_back({v});
  return p;
}

int count_calls(const Function& f) {
  int n = 0;
  for (const Instr& in : f.code) n += in.op == Op::Call;
  return n;
}

struct Trig {
  Builder& b;
  int s(int x) { return b.call(Fn::Sin, x); }
  int c(int x) { return b.call(Fn::Cos, x); }
};

// The forms of angle addition, with their signs, and a chain of three: each is one call on
// the combination afterwards, equal to the composed value.
TEST(AngleSums, RecognisesAngleAdditionInEveryForm) {
  const Program p = program([](Builder& b, int q0, int q1, int q2) {
    Trig t{b};
    const int c01 = b.sub(b.mul(t.c(q0), t.c(q1)), b.mul(t.s(q0), t.s(q1)));  // cos(q0+q1)
    const int s01 = b.add(b.mul(t.s(q0), t.c(q1)), b.mul(t.c(q0), t.s(q1)));  // sin(q0+q1)
    return std::vector<int>{
        c01, s01,
        b.add(b.mul(t.c(q0), t.c(q1)), b.mul(t.s(q0), t.s(q1))),   // cos(q0-q1)
        b.sub(b.mul(t.c(q0), t.s(q1)), b.mul(t.s(q0), t.c(q1))),   // sin(q1-q0)
        b.sub(b.mul(t.s(q0), t.s(q1)), b.mul(t.c(q0), t.c(q1))),   // -cos(q0+q1)
        b.sub(b.mul(t.c(q0), t.c(q0)), b.mul(t.s(q0), t.s(q0))),   // cos(2 q0)
        b.sub(b.mul(c01, t.c(q2)), b.mul(s01, t.s(q2))),           // cos(q0+q1+q2)
        b.neg(b.add(b.mul(s01, t.c(q2)), b.mul(c01, t.s(q2)))),    // -sin(q0+q1+q2)
    };
  });
  int replaced = 0;
  const Program d = direct_angle_sums(p, &replaced);
  EXPECT_EQ(replaced, 9);  // the eight outputs and the sum inside the last negation
  const Function before = schedule(p), after = schedule(d);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-7, 7);
  for (int n = 0; n < 100; ++n) {
    const std::vector<double> q = {u(rng), u(rng), u(rng)};
    const auto a = ir_outputs(before, q, {}, {}), b = ir_outputs(after, q, {}, {});
    ASSERT_EQ(a.size(), b.size());
    for (size_t e = 0; e < a.size(); ++e) EXPECT_NEAR(a[e], b[e], 1e-14) << e;
  }
  // one function call per output: no products of the coordinates' sines and cosines left
  for (size_t e = 0; e < d.outputs.size(); ++e) {
    Program one = d;
    one.outputs = {d.outputs[e]};
    EXPECT_EQ(count_calls(schedule(one)), 1) << e;
  }
}

// Sums that are not a single sine or cosine stay as they are: sin^2 + cos^2 (a constant),
// a product with a factor of 2 (2 sin cos is not x*y + z*w of sines and cosines), half of
// an identity, and sines of a non-coordinate.
TEST(AngleSums, LeavesEverythingElseAlone) {
  const Program p = program([](Builder& b, int q0, int q1, int) {
    Trig t{b};
    const int pa = b.input(InputKind::P, 0);
    return std::vector<int>{
        b.add(b.mul(t.s(q0), t.s(q0)), b.mul(t.c(q0), t.c(q0))),
        b.mul(b.constant(2.0), b.mul(t.s(q0), t.c(q0))),
        b.add(b.mul(t.c(q0), t.c(q1)), b.mul(t.s(q0), t.c(q1))),
        b.sub(b.mul(t.c(pa), t.c(q1)), b.mul(t.s(pa), t.s(q1))),
        b.sub(b.mul(t.c(q0), t.c(q1)), b.mul(pa, t.s(q1))),
    };
  });
  int replaced = -1;
  const Program d = direct_angle_sums(p, &replaced);
  EXPECT_EQ(replaced, 0);
  EXPECT_EQ(count_ops(schedule(d)).total(), count_ops(schedule(p)).total());
}

// Every spec's kernels and evaluate_all evaluate to the same values with and without the
// pass (the IR evaluated directly, at random states), and none needs more operations.
TEST(AngleSums, EverySpecKeepsItsValues) {
  int specs = 0, fewer = 0;
  for (const auto& [name, ks] : spec_kernel_sets()) {
    ++specs;
    LowerOptions sums;
    sums.angle_sums = true;
    const LoweredModel plain = lower_model(ks), with = lower_model(ks, {}, sums);
    expect_same_outputs(plain.all, with.all, ks, 11, 1e-12, name);
    const int ops_plain = count_ops(plain.all).total(), ops_sums = count_ops(with.all).total();
    EXPECT_LE(ops_sums, ops_plain) << name;
    fewer += ops_sums < ops_plain;
  }
  EXPECT_GE(specs, 10);
  EXPECT_GE(fewer, 5);  // the chains of rotations in most of them
}

}  // namespace
}  // namespace sinew::codegen
