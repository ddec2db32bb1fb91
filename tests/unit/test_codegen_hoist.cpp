// Hoisting of parameter-only values (compiler/codegen/hoist.h): what it buys (per-call
// operations of a model with symbolic parameters), that it finds nothing to hoist when the
// parameters are folded, and that prepare + evaluate_all_prepared give exactly the values of
// evaluate_all (the same operations in the same order, so bit for bit), on the committed
// linear-motor leg with its 17 symbolic design parameters.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "compiler/codegen/hoist.h"
#include "compiler/codegen/pipeline.h"
#include "compiler/pipeline.h"
#include "generated/human_leg_motors/human_leg_motors.h"

namespace sinew {
namespace {

codegen::LoweredModel lowered(const std::string& spec, ParameterMode mode) {
  CompileOptions opt;
  opt.build.parameters = mode;
  opt.build.dynamics = DynamicsMode::On;
  opt.build.kernels = {"mass_matrix", "gravity"};
  return codegen::lower_model(
      compile_spec(std::string(SINEW_SOURCE_DIR) + "/" + spec, opt).kernels);
}

TEST(CodegenHoist, SymbolicChainMovesParameterWorkOutOfTheCall) {
  const codegen::LoweredModel lm = lowered("specs/bench/chain_7.yaml", ParameterMode::Spec);
  const codegen::Hoisting h = codegen::hoist(lm.all);
  const int total = codegen::count_ops(lm.all).total();
  const int per_call = codegen::count_ops(lm.all, h, false).total();
  const int prepare = codegen::count_ops(lm.all, h, true).total();
  std::printf("chain_7 M + G: %d ops, %d per call after hoisting, %d in prepare, pc %d\n", total,
              per_call, prepare, h.slots);
  EXPECT_EQ(per_call + prepare, total);
  EXPECT_GT(prepare, 0);
  EXPECT_LT(per_call, 0.9 * total);  // composite masses, m c, m c^2 + I, ...
  EXPECT_GT(h.slots, 0);
  // no sin/cos of a coordinate is hoisted, and no pair is split
  for (size_t i = 0; i < lm.all.code.size(); ++i) {
    const codegen::Instr& in = lm.all.code[i];
    if (in.partner >= 0) {
      EXPECT_EQ(h.hoisted[i], h.hoisted[in.partner]) << i;
    }
  }
}

// the recursive M and G of a 7-link chain need the sin and cos of each joint angle once, and
// of no sum of angles (the rotations compose by multiplication: angle-addition recurrences)
TEST(CodegenHoist, ChainNeedsOneSincosPerJointAngle) {
  const codegen::LoweredModel lm = lowered("specs/bench/chain_7.yaml", ParameterMode::Spec);
  const codegen::OpCounts c = codegen::count_ops(lm.all);
  EXPECT_EQ(c.calls.count("sin"), 0u);
  EXPECT_EQ(c.calls.count("cos"), 0u);
  ASSERT_EQ(c.calls.count("sincos"), 1u);
  EXPECT_EQ(c.calls.at("sincos"), 7);
  for (const codegen::Instr& in : lm.all.code)
    if (in.op == codegen::Op::Call && (in.fn == codegen::Fn::Sin || in.fn == codegen::Fn::Cos)) {
      EXPECT_EQ(lm.all.code[static_cast<size_t>(in.a)].op, codegen::Op::Input);  // of q_i
    }
}

TEST(CodegenHoist, FoldedChainHasNothingToHoist) {
  const codegen::LoweredModel lm = lowered("specs/bench/chain_7.yaml", ParameterMode::Folded);
  const codegen::Hoisting h = codegen::hoist(lm.all);
  EXPECT_EQ(h.slots, 0);
  EXPECT_EQ(codegen::count_ops(lm.all, h, true).total(), 0);
}

TEST(CodegenHoist, PreparedEvaluateAllEqualsEvaluateAllBitForBit) {
  const sinew_model_info* info = human_leg_motors_model_info();
  ASSERT_GT(human_leg_motors_npc, 0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<std::vector<double>> a(static_cast<size_t>(info->nkernels)), b = a;
  std::vector<double*> outs_a, outs_b;
  for (int k = 0; k < info->nkernels; ++k) {
    const size_t size = static_cast<size_t>(info->kernels[k].rows * info->kernels[k].cols);
    a[static_cast<size_t>(k)].assign(size, 0.0);
    b[static_cast<size_t>(k)].assign(size, 1.0);
    outs_a.push_back(a[static_cast<size_t>(k)].data());
    outs_b.push_back(b[static_cast<size_t>(k)].data());
  }
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<double> q(human_leg_motors_nq), qd(human_leg_motors_nq), p(human_leg_motors_np),
        pc(human_leg_motors_npc, -1.0);
    for (double& x : q) x = u(rng);
    for (double& x : qd) x = u(rng);
    for (int i = 0; i < human_leg_motors_np; ++i)
      p[static_cast<size_t>(i)] = info->p_defaults[i] * (1 + 0.2 * u(rng));
    human_leg_motors_evaluate_all(q.data(), qd.data(), p.data(), outs_a.data());
    human_leg_motors_prepare(p.data(), pc.data());
    human_leg_motors_evaluate_all_prepared(q.data(), qd.data(), p.data(), pc.data(), outs_b.data());
    for (int k = 0; k < info->nkernels; ++k)
      for (size_t e = 0; e < a[static_cast<size_t>(k)].size(); ++e)
        ASSERT_EQ(a[static_cast<size_t>(k)][e], b[static_cast<size_t>(k)][e])
            << info->kernels[k].name << "[" << e << "] trial " << trial;
  }
}

}  // namespace
}  // namespace sinew
