// The embedded-readiness checker (tools/embedded_check/embedded_check.h, libclang): every
// committed model passes every rule and its operation counts equal the compiler's sidecar;
// each deliberately bad source of tests/embedded/ is rejected by the rule and at the line its
// first line names (`// expect: LINE RULE`, or `// expect: ok`).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "tools/embedded_check/embedded_check.h"

namespace sinew {
namespace {

const std::string kRoot = SINEW_SOURCE_DIR;

std::vector<std::string> entries(const std::string& dir, bool dirs) {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.is_directory() == dirs) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(GeneratedEmbeddedCheck, EveryCommittedModelIsEmbeddedReadyAndItsCountsAgree) {
  const std::vector<std::string> models = entries(kRoot + "/generated", true);
  ASSERT_GE(models.size(), 10u);
  for (const std::string& m : models) {
    const std::vector<std::string> problems = embedded::check_model_dir(kRoot + "/generated", m);
    std::string all;
    for (const std::string& p : problems) all += p + "\n";
    EXPECT_TRUE(problems.empty()) << m << ":\n" << all;
  }
}

TEST(GeneratedEmbeddedCheck, CountsAreTheSidecarsNumbers) {
  // one kernel read by hand: potential of double_pendulum_plus (its ops comment in the .cpp)
  const embedded::FileReport r =
      embedded::check_file(kRoot + "/generated/double_pendulum_plus/double_pendulum_plus.cpp");
  const embedded::FlopCount& c = r.functions.at("double_pendulum_plus_potential");
  EXPECT_EQ(c.add, 22);
  EXPECT_EQ(c.mul, 17);
  EXPECT_EQ(c.div, 0);
  EXPECT_EQ(c.calls, (std::map<std::string, int>{{"asin", 3}, {"sincos", 2}, {"sqrt", 3}}));
  // a count that disagrees is reported
  embedded::FileReport wrong = r;
  ++wrong.functions.at("double_pendulum_plus_potential").mul;
  const auto problems = embedded::compare_with_sidecar(
      wrong, "double_pendulum_plus",
      kRoot + "/generated/double_pendulum_plus/double_pendulum_plus.json");
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("double_pendulum_plus_potential: counted 22 add, 18 mul"),
            std::string::npos)
      << problems[0];
}

TEST(GeneratedEmbeddedCheck, EachBadSourceIsRejectedByItsRuleAtItsLine) {
  const std::string dir = kRoot + "/tests/embedded";
  const std::vector<std::string> files = entries(dir, false);
  ASSERT_GE(files.size(), 9u);
  std::set<std::string> rules;
  for (const std::string& f : files) {
    std::ifstream in(dir + "/" + f);
    std::string first;
    std::getline(in, first);
    ASSERT_EQ(first.rfind("// expect: ", 0), 0u) << f;
    std::istringstream expect(first.substr(11));
    std::string what;
    expect >> what;
    const embedded::FileReport r = embedded::check_file(dir + "/" + f);
    if (what == "ok") {
      EXPECT_TRUE(r.ok()) << f << ": " << (r.ok() ? "" : r.violations[0].str());
      continue;
    }
    const unsigned line = static_cast<unsigned>(std::stoul(what));
    std::string rule;
    expect >> rule;
    rules.insert(rule);
    ASSERT_FALSE(r.ok()) << f << " was accepted";
    std::vector<embedded::Violation> v = r.violations;
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.line < b.line; });
    EXPECT_EQ(v[0].line, line) << v[0].str();
    EXPECT_EQ(v[0].rule, rule) << v[0].str();
    EXPECT_EQ(v[0].str().rfind(dir + "/" + f + ":" + std::to_string(line) + ":", 0), 0u)
        << v[0].str();
  }
  EXPECT_EQ(rules,
            (std::set<std::string>{"heap", "exceptions", "recursion", "global", "call", "loop"}));
}

TEST(GeneratedEmbeddedCheck, GoodSourceCountsFollowTheCompilersRules) {
  const embedded::FileReport r =
      embedded::check_file(kRoot + "/tests/embedded/good_helper_loop.cpp");
  ASSERT_TRUE(r.ok());
  const embedded::FlopCount& k = r.functions.at("good_kernel");
  EXPECT_EQ(k.add, 3);  // + - and a negation; -0.25 is a constant
  EXPECT_EQ(k.mul, 2);
  EXPECT_EQ(k.div, 1);
  EXPECT_EQ(k.calls, (std::map<std::string, int>{{"sincos", 1}, {"sqrt", 1}, {"step", 1}}));
  const embedded::FlopCount& h = r.functions.at("four");  // the loop counter counts nothing
  EXPECT_EQ(h.add, 1);
  EXPECT_EQ(h.calls, (std::map<std::string, int>{{"cos", 1}, {"sin", 1}}));
}

// sinew compile --check on a model compiled now (not committed), plain and with --vector-trig
TEST(GeneratedEmbeddedCheck, CompileCheckPassesANewModel) {
  const std::string out = std::string(SINEW_BINARY_DIR) + "/embedded-check-compile";
  std::filesystem::remove_all(out);
  for (const std::string extra : {"", " --vector-trig"}) {
    const std::string cmd = std::string(SINEW_SINEW_EXE) + " compile " + kRoot +
                            "/tests/specs/finger.yaml -o " + out + " --check" + extra + " > " +
                            out + ".log 2>&1";
    const int rc = std::system(cmd.c_str());
    std::ifstream log(out + ".log");
    std::stringstream s;
    s << log.rdbuf();
    EXPECT_EQ(rc, 0) << cmd << "\n" << s.str();
    EXPECT_NE(s.str().find("embedded-ready"), std::string::npos) << s.str();
  }
}

}  // namespace
}  // namespace sinew
