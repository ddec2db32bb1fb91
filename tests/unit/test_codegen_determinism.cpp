// The same value in two GiNaC forms lowers to the same code. GiNaC's forms of one value
// differ between runs (its hashes are seeded with addresses), so code that followed the
// form would differ between two compiles of one spec.
#include <gtest/gtest.h>

#include <string>

#include "compiler/codegen/pipeline.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/merge_powers.h"
#include "tests/unit/test_codegen_fixtures.h"

namespace sinew::codegen {
namespace {

using sinew::testing::one_kernel_set;
using sinew::testing::scalar;

std::string text(const Function& f) {
  std::string s;
  for (const Instr& in : f.code)
    s += std::to_string(static_cast<int>(in.op)) + " " + std::to_string(in.a) + " " +
         std::to_string(in.b) + " " + format_double(in.value) + " " +
         std::to_string(static_cast<int>(in.fn)) + " " + std::to_string(in.index) + "\n";
  for (const auto& o : f.outputs)
    for (int v : o) s += std::to_string(v) + " ";
  return s;
}

// GiNaC normalises the sign of a sum factor only when its coefficients are exact: with
// float coefficients (pulley geometry, folded parameters) A B and (-A) B stay two terms of
// a sum, a pair x - x it does not see. Which sign the other terms of such a sum X carry,
// and so whether the enclosing product reads s X or (-s) (-X), follows GiNaC's
// address-seeded term order: in quail_leg_s031 the two forms came out of two runs. Here both
// forms are built on purpose, X2 = -X1 term by term but for the pair, which reads alike
// either way. Lowering used to take the sign of X from the pair, so the two forms got
// different keys, another order of the terms of the enclosing sum, and different code.
// Several factors B and R: the pair decided only where its key was the smallest of X's.
TEST(CodegenDeterminism, SumWithAHiddenCancellingPairLowersAlikeInBothSigns) {
  GiNaC::symbol x("x"), y("y"), a("a");
  const GiNaC::ex A = 0.25 * x - 0.5 * y, C = 0.75 * x + 1.5 * y * a;
  const GiNaC::ex siblings =
      GiNaC::pow(x, 2) * a + GiNaC::cos(y) * x + 7 * y * a + GiNaC::sin(x + y) + GiNaC::exp(x) * y;
  auto lowered = [&](const GiNaC::ex& value) {
    return text(lower_model(one_kernel_set({x, y}, {a}, {1.5}, scalar(value))).kernels[0]);
  };
  const GiNaC::ex factors[] = {x + 3 * y + a, GiNaC::sin(y),     x + a,         GiNaC::pow(y, 3),
                               x * a - 2,     GiNaC::cos(x) + y, GiNaC::exp(y), x * y * a};
  for (const GiNaC::ex& B : factors)
    for (const GiNaC::ex& R : factors) {
      const GiNaC::ex pair = A * B + (-A) * B;
      ASSERT_FALSE(pair.is_zero()) << "GiNaC saw the pair: the test proves nothing";
      const GiNaC::ex x1 = pair + R * C, x2 = pair + R * (-C);
      const GiNaC::ex e1 = GiNaC::sin(x) * x1 + siblings, e2 = -GiNaC::sin(x) * x2 + siblings;
      ASSERT_FALSE(e1.is_equal(e2)) << "GiNaC merged the forms: the test proves nothing";
      ASSERT_TRUE((e1 - e2).expand().is_zero());
      EXPECT_EQ(lowered(e1), lowered(e2)) << "B = " << B << ", R = " << R;
    }
}

// GiNaC gives a sum under an integer power the sign that makes its first term (in its
// address-seeded order) positive, and leaves it alone under a fractional power: the product
// x^(-3/2) x^(-2) is x^(-7/2) in one run and x^(-3/2) (-x)^(-2) in another (the quail leg's
// cable wrap angles, asin(r / sqrt(x)), with symbolic parameters). Both forms are built here
// on purpose: merged, they are one expression, so are their derivatives, and so is the code.
TEST(CodegenDeterminism, PowersOfOneSumInBothSignsMergeIntoOnePower) {
  GiNaC::symbol q("q"), y("y"), a("a");
  const GiNaC::ex sum = q * q + 2 * y - a;       // exact coefficients: GiNaC sets its sign
  const GiNaC::ex kept = GiNaC::pow(sum, -2).op(0);  // the sign GiNaC gives it
  const GiNaC::ex other = -kept;
  const GiNaC::ex split = a * GiNaC::pow(other, GiNaC::numeric(-3, 2)) * GiNaC::pow(other, -2);
  const GiNaC::ex merged = a * GiNaC::pow(other, GiNaC::numeric(-7, 2));
  ASSERT_FALSE(split.is_equal(merged)) << "GiNaC merged the forms: the test proves nothing";
  EXPECT_TRUE(merge_powers(split).is_equal(merged)) << merge_powers(split);
  EXPECT_TRUE(differentiate(split, q).is_equal(differentiate(merged, q)))
      << differentiate(split, q) << "\n" << differentiate(merged, q);
  // the sign of an odd power moves out: GiNaC writes (-x)^3 as -(x^3), and x^(1/2) (-(x^3))
  // is x^(7/2)
  const GiNaC::ex odd = GiNaC::pow(other, GiNaC::numeric(1, 2)) * GiNaC::pow(other, 3);
  ASSERT_FALSE(odd.is_equal(GiNaC::pow(other, GiNaC::numeric(7, 2))));
  EXPECT_TRUE(merge_powers(odd).is_equal(GiNaC::pow(other, GiNaC::numeric(7, 2))))
      << merge_powers(odd);
  auto lowered = [&](const GiNaC::ex& value) {
    return text(lower_model(one_kernel_set({q, y}, {a}, {-3.0}, scalar(value))).kernels[0]);
  };
  EXPECT_EQ(lowered(split), lowered(merged));
}

}  // namespace
}  // namespace sinew::codegen
