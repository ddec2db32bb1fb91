// Lowering and passes: powers, folding, CSE, sin/cos pairing, zeros, scheduling, asserts.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "compiler/codegen/cse.h"
#include "compiler/codegen/lower.h"
#include "compiler/codegen/pipeline.h"
#include "compiler/codegen/schedule.h"
#include "compiler/codegen/sincos.h"
#include "tests/unit/ir_evaluate.h"
#include "tests/unit/test_codegen_fixtures.h"

namespace sinew::codegen {
namespace {

using sinew::testing::kernel;
using sinew::testing::row;
using sinew::testing::scalar;

struct OneExpr {
  GiNaC::symbol x{"x"}, y{"y"}, a{"a"};
  KernelSet ks(const GiNaC::matrix& value) const {
    return sinew::testing::one_kernel_set({x, y}, {a}, {1.5}, value);
  }
  Function lower1(const GiNaC::ex& e) const { return lower_model(ks(scalar(e))).kernels[0]; }
};

// output 0 of f at (q, p)
double value_of(const Function& f, const std::vector<double>& q, const std::vector<double>& p) {
  return ir_outputs(f, q, {}, p)[0];
}

int calls(const Function& f, const std::string& name) {
  OpCounts c = count_ops(f);
  return c.calls.count(name) ? c.calls.at(name) : 0;
}

// Straight-line text of a Function, for comparisons.
std::string text(const Function& f) {
  std::string s;
  for (const Instr& in : f.code)
    s += std::to_string(static_cast<int>(in.op)) + " " + std::to_string(in.a) + " " +
         std::to_string(in.b) + " " + format_double(in.value) + " " +
         std::to_string(static_cast<int>(in.fn)) + " " + std::to_string(in.index) + " " +
         std::to_string(in.partner) + "\n";
  for (const auto& o : f.outputs) {
    for (int v : o) s += std::to_string(v) + " ";
    s += "|\n";
  }
  return s;
}

TEST(CodegenLower, FormatDoubleIsFullPrecisionAndAlwaysADouble) {
  EXPECT_EQ(format_double(2.0), "2.0");
  EXPECT_EQ(format_double(-3.5), "-3.5");
  EXPECT_EQ(format_double(0.1), "0.10000000000000001");
  EXPECT_EQ(format_double(1.0 / 3.0), "0.33333333333333331");
  EXPECT_EQ(format_double(1e20), "1e+20");
  EXPECT_EQ(format_double(0.0), "0.0");
  EXPECT_THROW(format_double(1.0 / 0.0), std::logic_error);
}

TEST(CodegenLower, IntegerPowersBecomeMultiplications) {
  OneExpr t;
  Function sq = t.lower1(GiNaC::pow(t.x, 2));
  EXPECT_EQ(count_ops(sq).mul, 1);
  EXPECT_EQ(count_ops(sq).total(), 1);
  ASSERT_EQ(sq.code.back().op, Op::Mul);
  EXPECT_EQ(sq.code.back().a, sq.code.back().b);  // x * x
  // x^5 = (x^2)^2 * x: three multiplications by repeated squaring
  EXPECT_EQ(count_ops(t.lower1(GiNaC::pow(t.x, 5))).mul, 3);
  Function inv = t.lower1(GiNaC::pow(t.x, -1));
  EXPECT_EQ(count_ops(inv).div, 1);
  EXPECT_EQ(count_ops(inv).total(), 1);
  EXPECT_EQ(calls(t.lower1(GiNaC::pow(t.x, 7)), "pow"), 0);
}

TEST(CodegenLower, HalfIntegerPowersUseSqrt) {
  OneExpr t;
  Function s = t.lower1(GiNaC::sqrt(t.x));
  EXPECT_EQ(calls(s, "sqrt"), 1);
  EXPECT_EQ(count_ops(s).total(), 1);
  Function is = t.lower1(GiNaC::pow(t.x, GiNaC::numeric(-1, 2)));
  EXPECT_EQ(calls(is, "sqrt"), 1);
  EXPECT_EQ(count_ops(is).div, 1);
  Function x32 = t.lower1(GiNaC::pow(t.x, GiNaC::numeric(3, 2)));
  EXPECT_EQ(calls(x32, "sqrt"), 1);
  EXPECT_EQ(count_ops(x32).mul, 1);
  EXPECT_EQ(calls(x32, "pow"), 0);
  // other exponents call pow
  EXPECT_EQ(calls(t.lower1(GiNaC::pow(t.x, GiNaC::numeric(1, 3))), "pow"), 1);
  EXPECT_EQ(calls(t.lower1(GiNaC::pow(t.x, t.y)), "pow"), 1);
  // a float exponent that is an integer is an integer power
  EXPECT_EQ(calls(t.lower1(GiNaC::pow(t.x + 1, GiNaC::numeric(2.0))), "pow"), 0);
}

TEST(CodegenLower, SumsUseSubtractionNotNegation) {
  OneExpr t;
  Function f = t.lower1(t.x - t.y);
  OpCounts c = count_ops(f);
  EXPECT_EQ(c.add, 1);
  EXPECT_EQ(c.mul, 0);
  EXPECT_EQ(f.code.back().op, Op::Sub);
  // -x*y - 2*x: one negation-free product chain
  Function g = t.lower1(-t.x * t.a - 2 * t.y);
  EXPECT_EQ(count_ops(g).add, 2);  // -(x a) - 2 y: one negation, one subtraction
  EXPECT_EQ(count_ops(g).mul, 2);
}

// Factoring of constant coefficients (lower.cpp, factor_constants): GiNaC distributes a
// number over a sum, 3 (sin x + cos y - x y) is 3 sin x + 3 cos y - 3 x y; lowering takes
// the 3 out again: one multiplication by 3 instead of three.
TEST(CodegenLower, CommonConstantCoefficientsAreFactoredOut) {
  OneExpr t;
  const GiNaC::ex e = 3 * GiNaC::sin(t.x) + 3 * GiNaC::cos(t.y) - 3 * t.x * t.y + t.y;
  ASSERT_TRUE(GiNaC::is_a<GiNaC::add>(e)) << e;  // GiNaC did distribute the 3
  Function f = t.lower1(e);
  OpCounts c = count_ops(f);
  EXPECT_EQ(c.mul, 2);  // x y, and 3 * (...)
  EXPECT_EQ(c.add, 3);
  // the value is unchanged
  EXPECT_NEAR(value_of(f, {0.3, -1.1}, {1.5}), 3 * std::sin(0.3) + 3 * std::cos(-1.1) - 3 * 0.3 * -1.1 - 1.1, 1e-15);
  // only when two terms share the number: 3 x + 2 y keeps its two products
  EXPECT_EQ(count_ops(t.lower1(3 * t.x + 2 * t.y)).mul, 2);
}

// Factoring of a common per-call factor with parameter-only coefficients (lower.cpp,
// factor_common_values): sin x * a + sin x * 2 a^2 - sin x * 3 = sin x * (a + 2 a^2 - 3), and
// the coefficient sum reads only p, so hoisting leaves one multiplication per call.
TEST(CodegenLower, CommonFactorsWithParameterCoefficientsAreFactoredOut) {
  OneExpr t;
  const GiNaC::ex s = GiNaC::sin(t.x);
  const GiNaC::ex e = s * t.a + 2 * s * t.a * t.a - 3 * s + t.y;
  ASSERT_TRUE(GiNaC::is_a<GiNaC::add>(e)) << e;
  const Function f = t.lower1(e);
  // one product of sin x with the per-parameter-set coefficient; the rest reads only p
  int per_call_muls = 0;
  std::vector<bool> p_only(f.code.size(), false);
  for (size_t i = 0; i < f.code.size(); ++i) {
    const Instr& in = f.code[i];
    if (in.op == Op::Input) p_only[i] = in.input == InputKind::P;
    if (in.op == Op::Const) p_only[i] = true;
    if (in.op == Op::Add || in.op == Op::Sub || in.op == Op::Mul || in.op == Op::Neg)
      p_only[i] = p_only[static_cast<size_t>(in.a)] &&
                  (in.b < 0 || p_only[static_cast<size_t>(in.b)]);
    if (in.op == Op::Mul && !p_only[i]) ++per_call_muls;
  }
  EXPECT_EQ(per_call_muls, 1);
  EXPECT_NEAR(value_of(f, {0.3, -1.1}, {1.5}),
              std::sin(0.3) * (1.5 + 2 * 1.5 * 1.5 - 3) - 1.1, 1e-14);
}

TEST(CodegenLower, ConstantsFold) {
  OneExpr t;
  // sin(1) stays symbolic in GiNaC; lowering folds it into one constant factor
  Function f = t.lower1(GiNaC::sin(GiNaC::ex(1)) * t.x + GiNaC::numeric(1, 3) * GiNaC::Pi);
  OpCounts c = count_ops(f);
  EXPECT_EQ(c.calls.size(), 0u);
  EXPECT_EQ(c.mul, 1);
  EXPECT_EQ(c.add, 1);
  bool found = false;
  for (const Instr& in : f.code)
    if (in.op == Op::Const && in.value == std::sin(1.0)) found = true;
  EXPECT_TRUE(found);
  // a constant entry needs no code at all
  Function k = t.lower1(GiNaC::numeric(1, 3) + GiNaC::sqrt(GiNaC::ex(2)));
  EXPECT_EQ(count_ops(k).total(), 0);
  ASSERT_EQ(k.code.size(), 1u);
  EXPECT_DOUBLE_EQ(k.code[0].value, 1.0 / 3.0 + std::sqrt(2.0));
}

TEST(CodegenLower, StructuralZerosComputeNothing) {
  OneExpr t;
  GiNaC::matrix m(2, 2);
  m(0, 1) = t.x * t.y;
  LoweredModel lm = lower_model(t.ks(m));
  const Function& f = lm.kernels[0];
  EXPECT_EQ(count_ops(f).total(), 1);
  for (int e : {0, 2, 3}) {
    EXPECT_EQ(f.code[f.outputs[0][e]].op, Op::Const);
    EXPECT_EQ(f.code[f.outputs[0][e]].value, 0.0);
  }
}

TEST(CodegenLower, CommonSubexpressionsWithinAKernel) {
  OneExpr t;
  GiNaC::ex s = GiNaC::sin(t.x + t.y);
  Function f = t.lower1(s * t.a + GiNaC::pow(s, 2) + GiNaC::sqrt(t.x + t.y));
  EXPECT_EQ(calls(f, "sin"), 1);
  EXPECT_EQ(calls(f, "sqrt"), 1);
  int adds_of_xy = 0;
  for (const Instr& in : f.code)
    if (in.op == Op::Add && f.code[in.a].leaf() && f.code[in.b].leaf()) ++adds_of_xy;
  EXPECT_EQ(adds_of_xy, 1);  // x + y once
}

TEST(CodegenLower, CommonSubexpressionsAcrossKernelsInEvaluateAll) {
  KernelSet ks = sinew::testing::shared_sin_set();
  LoweredModel lm = lower_model(ks);
  for (const Function& f : lm.kernels) EXPECT_EQ(calls(f, "sin"), 1);
  EXPECT_EQ(calls(lm.all, "sin"), 1);
  // sin(q1 + q2) is shared: computed before the first kernel's section
  int sin_at = -1;
  for (size_t i = 0; i < lm.all.code.size(); ++i)
    if (lm.all.code[i].op == Op::Call) sin_at = static_cast<int>(i);
  ASSERT_GE(sin_at, 0);
  EXPECT_LT(sin_at, lm.all.sections[0]);
  // q2 * q2 only serves k3: it lives in k3's section
  ASSERT_EQ(lm.all.sections.size(), 3u);
  const Instr& last = lm.all.code[lm.all.outputs[2][1]];
  EXPECT_EQ(last.op, Op::Mul);
  EXPECT_GE(lm.all.outputs[2][1], lm.all.sections[2]);
}

// The progress hook of `sinew compile --progress`: each kernel before it is lowered, then
// evaluate_all as (n, n); the result is the same as without the hook.
TEST(CodegenLower, LowerModelReportsEachFunctionBeforeLoweringIt) {
  KernelSet ks = sinew::testing::shared_sin_set();
  std::vector<std::string> seen;
  const LoweredModel lm = lower_model(ks, [&](int k, int n, const std::string& name) {
    EXPECT_EQ(n, 3);
    EXPECT_EQ(k, static_cast<int>(seen.size()));
    seen.push_back(name);
  });
  EXPECT_EQ(seen, (std::vector<std::string>{ks.kernels[0].name, ks.kernels[1].name,
                                            ks.kernels[2].name, "evaluate_all"}));
  const LoweredModel plain = lower_model(ks);
  EXPECT_EQ(lm.all.code.size(), plain.all.code.size());
}

TEST(CodegenLower, SinAndCosOfOneArgumentArePaired) {
  KernelSet ks = sinew::testing::pendulum_set();
  LoweredModel lm = lower_model(ks);
  const Function& pos = lm.kernels[static_cast<size_t>(3)];  // positions
  OpCounts c = count_ops(pos);
  EXPECT_EQ(c.calls.at("sincos"), 2);  // of q1 and of q1 + q2
  EXPECT_EQ(c.calls.count("sin"), 0u);
  EXPECT_EQ(c.calls.count("cos"), 0u);
  for (size_t i = 0; i < pos.code.size(); ++i) {
    const Instr& in = pos.code[i];
    if (in.op != Op::Call) continue;
    ASSERT_GE(in.partner, 0);
    if (in.fn == Fn::Sin) {
      EXPECT_EQ(in.partner, static_cast<int>(i) + 1);  // cos right after its sin
      EXPECT_EQ(pos.code[i + 1].fn, Fn::Cos);
      EXPECT_EQ(pos.code[i + 1].a, in.a);
    }
  }
  // the potential only needs cos: nothing to pair
  EXPECT_EQ(count_ops(lm.kernels[0]).calls.count("sincos"), 0u);
  EXPECT_EQ(count_ops(lm.kernels[0]).calls.at("cos"), 2);
}

TEST(CodegenLower, ScheduleDropsDeadValuesAndNumbersDepthFirst) {
  Program prog;
  Builder b(prog);
  int q0 = b.input(InputKind::Q, 0), p0 = b.input(InputKind::P, 0);
  int dead = b.call(Fn::Exp, q0);
  int s = b.add(q0, p0);
  int out = b.mul(s, b.call(Fn::Log, p0));
  prog.outputs = {{out, s}};
  ASSERT_EQ(prog.values.size(), 6u);
  Function f = schedule(prog);
  EXPECT_EQ(f.code.size(), 5u);  // exp is gone
  for (const Instr& in : f.code) EXPECT_FALSE(in.op == Op::Call && in.fn == Fn::Exp);
  (void)dead;
  // post-order from the first output: q0, p0, q0 + p0, log(p0), product
  EXPECT_EQ(f.code[0].op, Op::Input);
  EXPECT_EQ(f.code[1].op, Op::Input);
  EXPECT_EQ(f.code[2].op, Op::Add);
  EXPECT_EQ(f.code[3].op, Op::Call);
  EXPECT_EQ(f.code[4].op, Op::Mul);
  EXPECT_EQ(f.outputs[0], (std::vector<int>{4, 2}));
}

TEST(CodegenLower, BuilderHashConsesCommutedOperands) {
  Program prog;
  Builder b(prog);
  int x = b.input(InputKind::Q, 0), y = b.input(InputKind::Q, 1);
  EXPECT_EQ(b.add(x, y), b.add(y, x));
  EXPECT_EQ(b.mul(x, y), b.mul(y, x));
  EXPECT_NE(b.sub(x, y), b.sub(y, x));
  EXPECT_EQ(b.mul(x, b.constant(1.0)), x);
  EXPECT_EQ(b.add(x, b.constant(0.0)), x);
  EXPECT_EQ(b.neg(b.neg(x)), x);
  EXPECT_TRUE(b.is_const(b.mul(x, b.constant(0.0)), 0.0));
  // no folding into a non-finite constant
  int inf = b.div(b.constant(1.0), b.constant(0.0));
  EXPECT_EQ(b.at(inf).op, Op::Div);
}

// GiNaC orders the terms of sums and products by hashes of symbol serials, so the same
// expression built after a different number of symbols stores its operands in another
// order. Lowering sorts operands by a structural key: the code must not change.
TEST(CodegenLower, OperandOrderDoesNotDependOnGiNaCSymbolSerials) {
  std::set<std::string> x_first_seen, texts;
  for (int shift = 0; shift < 12; ++shift) {
    std::vector<GiNaC::symbol> junk(static_cast<size_t>(shift));  // consume serials
    GiNaC::symbol x("x"), y("y"), a("a");
    GiNaC::ex sum = x + y;
    x_first_seen.insert(sum.op(0).is_equal(x) ? "x first" : "y first");
    GiNaC::ex f = GiNaC::sin(x + y) * x * a + x * GiNaC::pow(y, 2) + GiNaC::cos(y) * a +
                  GiNaC::exp(x * y + a) + GiNaC::sqrt(x + y + a);
    KernelSet ks;
    ks.model = "m";
    ks.in.q = {x, y};
    ks.in.q_names = {"x", "y"};
    ks.in.p = {a};
    ks.in.p_names = {"a"};
    ks.in.p_defaults = {1.0};
    ks.kernels.push_back(kernel("f", "test", row({f, f.diff(x), f.diff(y)})));
    texts.insert(text(lower_model(ks).all));
  }
  ASSERT_EQ(x_first_seen.size(), 2u) << "GiNaC kept one term order: the test proves nothing";
  EXPECT_EQ(texts.size(), 1u);
}

TEST(CodegenLower, UnsupportedFunctionIsAnInternalErrorNamingIt) {
  OneExpr t;
  try {
    t.lower1(GiNaC::sinh(t.x) + t.y);
    FAIL() << "expected an internal error";
  } catch (const std::logic_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("unsupported function 'sinh'"), std::string::npos) << what;
    EXPECT_NE(what.find("kernel 'f' of model 'm'"), std::string::npos) << what;
  }
}

TEST(CodegenLower, SymbolThatIsNoInputIsAnInternalErrorNamingIt) {
  OneExpr t;
  GiNaC::symbol stray("stray");
  try {
    t.lower1(t.x * stray);
    FAIL() << "expected an internal error";
  } catch (const std::logic_error& e) {
    std::string what = e.what();
    EXPECT_NE(what.find("symbol 'stray' is not a kernel input"), std::string::npos) << what;
    EXPECT_NE(what.find("kernel 'f'"), std::string::npos) << what;
  }
}

TEST(CodegenLower, KernelReadingQdWithoutUsesQdIsAnInternalError) {
  KernelSet ks = sinew::testing::pendulum_set();
  ks.kernels.back().value(0, 0) = ks.in.qd[0];
  try {
    lower_model(ks);
    FAIL() << "expected an internal error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("kernel 'structure' reads qd but uses_qd is false"),
              std::string::npos)
        << e.what();
  }
}

TEST(CodegenLower, InconsistentKernelSetIsAnInternalError) {
  KernelSet ks = sinew::testing::pendulum_set();
  ks.in.p_defaults.pop_back();
  EXPECT_THROW(lower_model(ks), std::logic_error);
  ks = sinew::testing::pendulum_set();
  ks.kernels[1].name = "potential";
  EXPECT_THROW(lower_model(ks), std::logic_error);
}

}  // namespace
}  // namespace sinew::codegen
