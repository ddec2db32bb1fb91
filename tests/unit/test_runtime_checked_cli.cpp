// The command-line side of the robustness work (issue 6): `sinew eval` evaluates through the
// checked path (runtime/checked_eval.h) and reports a configuration where a cable has no
// geometry with exit status 3; `sinew compile --progress` reports its stages, and
// --max-memory stops a compile that grows past its bound (docs/limits.md).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;

constexpr const char* kQuail = "specs/quail_leg.yaml";
constexpr const char* kMeasuredQ = "0.0493,-0.5055,1.1088,-1.4057";

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

struct Outcome {
  int status = -1;
  std::string out, err;
};

class CheckedCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "sinew-checked-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    tmp_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }
  Outcome sinew(const std::string& args) const {
    const fs::path out = tmp_ / "stdout.txt", err = tmp_ / "stderr.txt";
    const std::string cmd =
        "cd " + quote(SINEW_SOURCE_DIR) + " && XDG_CACHE_HOME=" +
        quote(std::string(SINEW_TEST_CACHE_DIR) + "/checked_cli") + " " +
        quote(SINEW_SINEW_EXE) + " " + args + " >" + quote(out.string()) + " 2>" +
        quote(err.string());
    const int raw = std::system(cmd.c_str());
    Outcome r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
  }
  fs::path tmp_;
};

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// r_d = 0.05: the toe pulley swallows the ankle pulley, so the long cable has no tangent
TEST_F(CheckedCli, EvalReportsAnInfeasibleCableWithTheConfiguration) {
  for (const char* backend : {"", " --interpreted"}) {
    const Outcome r = sinew("eval " + std::string(kQuail) + " cable_lengths --q " + kMeasuredQ +
                            " --set r_d=0.05" + backend);
    EXPECT_EQ(r.status, 3) << backend << r.err;
    EXPECT_EQ(r.out, "") << backend;
    EXPECT_TRUE(contains(r.err, "sinew: no value: model 'quail_leg': kernel 'cable_lengths'"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "cable 'long' has no geometry here (segment long/1, between "
                                "path elements 2 and 3"))
        << r.err;
    EXPECT_TRUE(contains(r.err, "at q = (q1 = 0.0493, q2 = -0.5055, q3 = 1.1088, q4 = -1.4057), "
                                "p = (r_d = 0.05, F_long = 0)"))
        << r.err;
  }
}

TEST_F(CheckedCli, EvalUncheckedPrintsTheNan) {
  const Outcome r = sinew("eval " + std::string(kQuail) + " cable_lengths --q " + kMeasuredQ +
                          " --set r_d=0.05 --unchecked");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "nan")) << r.out;
}

TEST_F(CheckedCli, EvalOfAFeasibleConfigurationIsUnchanged) {
  const Outcome r = sinew("eval " + std::string(kQuail) + " cable_lengths --q " +
                          std::string(kMeasuredQ) + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(contains(r.out, "\"kernel\":\"cable_lengths\"")) << r.out;
}

// The analyses report through the checked model too (compiler/cli/static_session.h): a
// stability verdict at a configuration without cable geometry is exit status 3 naming the
// cable and q, not a matrix of NaN.
TEST_F(CheckedCli, StabilityAtAnInfeasibleConfigurationIsADomainError) {
  const Outcome r = sinew("stability " + std::string(kQuail) + " --q " + kMeasuredQ +
                          " --set r_d=0.05 --set F_long=10");
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(contains(r.err, "sinew: no value: model 'quail_leg'")) << r.err;
  EXPECT_TRUE(contains(r.err, "cable 'long' has no geometry here")) << r.err;
  EXPECT_TRUE(contains(r.err, "at q = (q1 = 0.0493, q2 = -0.5055")) << r.err;
  EXPECT_FALSE(contains(r.err, "nan")) << r.err;
}

// A held length taken at reference_q where the cable has no geometry: the same error,
// instead of holding the cable at NaN m and failing to converge.
TEST_F(CheckedCli, EquilibriumWithoutGeometryAtTheReferenceIsADomainError) {
  const Outcome r = sinew("equilibrium " + std::string(kQuail) + " --set r_d=0.05");
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_TRUE(contains(r.err, "sinew: no value: model 'quail_leg': kernel 'cable_lengths'"))
      << r.err;
  EXPECT_TRUE(contains(r.err, "cable 'long'")) << r.err;
  EXPECT_FALSE(contains(r.err, "held at nan")) << r.err;
}

TEST_F(CheckedCli, CompileProgressNamesTheStages) {
  const Outcome r =
      sinew("compile " + std::string(kQuail) + " --progress -o " + quote((tmp_ / "g").string()));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* stage : {"sinew: checked specs/quail_leg.yaml: 4 bodies, 4 coordinates, 1 "
                            "cables, 0 loops",
                            "sinew: built the symbolic model", "sinew: derived 17 kernels",
                            "sinew: lowered 17 kernels and evaluate_all", "sinew: emitted ",
                            " s (peak ", "sinew: wrote "})
    EXPECT_TRUE(contains(r.err, stage)) << stage << " in:\n" << r.err;
  // without --progress (stderr is not a terminal here) only the last line
  const Outcome quiet = sinew("compile " + std::string(kQuail) + " -o " + quote((tmp_ / "q").string()));
  ASSERT_EQ(quiet.status, 0) << quiet.err;
  EXPECT_FALSE(contains(quiet.err, "derived")) << quiet.err;
  EXPECT_EQ(read_file(tmp_ / "g" / "quail_leg" / "quail_leg.cpp"),
            read_file(tmp_ / "q" / "quail_leg" / "quail_leg.cpp"));
}

TEST_F(CheckedCli, CompileStopsAtItsMemoryBound) {
  // 1 MiB is below what the process needs to start: the first check stops it
  const Outcome r = sinew("compile specs/quail_leg_bio4.yaml --max-memory 1 -o " +
                          quote((tmp_ / "m").string()));
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_TRUE(contains(r.err, "specs/quail_leg_bio4.yaml: error: compiling stopped while "))
      << r.err;
  EXPECT_TRUE(contains(r.err, "more than --max-memory 1 MiB")) << r.err;
  EXPECT_TRUE(contains(r.err, "hint: raise --max-memory")) << r.err;
  EXPECT_FALSE(fs::exists(tmp_ / "m" / "quail_leg_bio4" / "quail_leg_bio4.cpp"));
}

}  // namespace
