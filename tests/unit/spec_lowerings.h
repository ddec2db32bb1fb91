// Shared by the tests of IR passes that must keep every spec's values: the specs' kernel
// sets, and a comparison of two lowerings of one of them at random states through the
// independent IR evaluator (tests/unit/ir_evaluate.h).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "compiler/model/kernel_set.h"
#include "compiler/pipeline.h"
#include "tests/unit/ir_evaluate.h"

namespace sinew::codegen {

// (file name, kernels with dynamics) of every specs/*.yaml, in directory order
inline std::vector<std::pair<std::string, KernelSet>> spec_kernel_sets() {
  std::vector<std::pair<std::string, KernelSet>> out;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(SINEW_SOURCE_DIR) + "/specs")) {
    if (e.path().extension() != ".yaml") continue;
    CompileOptions o;
    o.build.dynamics = DynamicsMode::Auto;
    out.emplace_back(e.path().filename().string(), compile_spec(e.path().string(), o).kernels);
  }
  return out;
}

// a and b give the same outputs at 10 random states (q, qd in [-1.5, 1.5], the spec's
// parameters) to tol times (1 + the largest finite output); entries that are not finite in
// a (outside a cable's or loop's domain) are skipped.
inline void expect_same_outputs(const Function& a, const Function& b, const KernelSet& ks,
                                unsigned seed, double tol, const std::string& what) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  const size_t nq = ks.in.q.size();
  for (int n = 0; n < 10; ++n) {
    std::vector<double> q(nq), qd(nq);
    for (size_t i = 0; i < nq; ++i) q[i] = u(rng), qd[i] = u(rng);
    const auto va = ir_outputs(a, q, qd, ks.in.p_defaults),
               vb = ir_outputs(b, q, qd, ks.in.p_defaults);
    ASSERT_EQ(va.size(), vb.size()) << what;
    double scale = 0;
    for (double x : va)
      if (std::isfinite(x)) scale = std::max(scale, std::fabs(x));
    for (size_t k = 0; k < va.size(); ++k) {
      if (!std::isfinite(va[k])) continue;
      EXPECT_NEAR(va[k], vb[k], tol * (1 + scale)) << what << " " << k;
    }
  }
}

}  // namespace sinew::codegen
