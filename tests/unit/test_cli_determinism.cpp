// Two compiles of one spec write the same bytes, with every parameter a kernel input and the
// dynamics kernels on: the options under which GiNaC's address-seeded term order used to
// reach the kernels (compiler/model/merge_powers.h). Each compile is its own process, so
// each has its own address layout and GiNaC hash seeds, as two users' runs do. The specs
// are the ones with cables: their wrap angles and tangent lengths are where powers of one
// sum under square roots meet.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "tests/unit/cli_process.h"

namespace {

namespace fs = std::filesystem;
using sinew::testing::quote;
using sinew::testing::read_file;

class CliDeterminism : public ::testing::TestWithParam<const char*> {};

TEST_P(CliDeterminism, TwoProcessesWriteTheSameKernelsWithSymbolicParametersAndDynamics) {
  const std::string spec = std::string("specs/") + GetParam() + ".yaml";
  const fs::path dir = sinew::testing::cli_scratch() / GetParam();
  const fs::path a = dir / "a", b = dir / "b";
  for (const fs::path& out : {a, b}) {
    const sinew::testing::Outcome r = sinew::testing::run_sinew(
        "compile " + spec + " --parameters symbolic --dynamics on -o " + quote(out.string()));
    ASSERT_EQ(r.status, 0) << r.err;
  }
  for (const char* ext : {".h", ".cpp", ".json"}) {
    const std::string file = std::string(GetParam()) + "/" + GetParam() + ext;
    const std::string first = read_file(a / file);
    EXPECT_FALSE(first.empty()) << file;
    EXPECT_TRUE(first == read_file(b / file)) << file << " differs between two compiles";
  }
}

INSTANTIATE_TEST_SUITE_P(Specs, CliDeterminism,
                         ::testing::Values("quail_leg", "quail_leg_3cables", "quail_leg_bio4",
                                           "quail_leg_finger_left"));

}  // namespace
