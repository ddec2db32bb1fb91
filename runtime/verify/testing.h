// GoogleTest helper for a user's own tests: the checks of `sinew verify` (verify.h) on a
// model, as one assertion that prints the table of largest errors when a check fails.
//
//   #include "runtime/verify/testing.h"
//   TEST(MyLeg, KernelsAreConsistent) {
//     sinew::FunctionTableModel model(my_leg_model_info(), "generated (linked)");
//     sinew::VerifyOptions o;
//     o.states = 4;
//     EXPECT_TRUE(sinew::testing::KernelsVerify(model, o));
//   }
//
// Header-only; needs GoogleTest and the sinew_runtime library. To compare with the
// interpreted GiNaC path too, set VerifyOptions::reference (an InterpretedModel from
// compiler/codegen/interpret.h, which needs the sinew_compiler library).
#pragma once

#include <gtest/gtest.h>

#include "runtime/verify/verify.h"

namespace sinew::testing {

inline ::testing::AssertionResult KernelsVerify(const KernelModel& model,
                                                const VerifyOptions& options = {}) {
  const VerifyReport r = verify_model(model, options);
  if (r.ok()) return ::testing::AssertionSuccess();
  ::testing::AssertionResult fail = ::testing::AssertionFailure();
  fail << "sinew verify: model " << r.model << " fails at " << r.states << " states (seed "
       << r.seed << "):\n";
  for (const VerifyRow& row : r.rows)
    if (!row.pass())
      fail << "  " << row.kernel << " [" << row.check << "]: max error " << row.max_error
           << " > tol " << row.tol << "\n";
  fail << r.table();
  return fail;
}

}  // namespace sinew::testing
