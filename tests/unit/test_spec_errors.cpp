// The spec front end on bad input. Every file in tests/error/ is a small malformed spec
// with one mistake; its first line says where and what the error is:
//   # expect: <line>:<col> <substring of the message>
//   # element: <element>            (optional second line)
//   # hint: <substring of the hint>   (optional, after the element line)
// Plus robustness: every truncation of a valid spec parses or throws UserError, nothing else.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "compiler/mechanism/resolve.h"
#include "test_spec_sample.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> corpus() {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(SINEW_SOURCE_DIR "/tests/error"))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

struct Expectation {
  int line = 0, col = 0;
  std::string message;
  std::string element, hint;
  bool has_element = false;
};

Expectation read_expectation(const std::string& path) {
  std::ifstream in(path);
  std::string first, second, third;
  std::getline(in, first);
  std::getline(in, second);
  std::getline(in, third);
  Expectation e;
  const std::string expect = "# expect: ", element = "# element: ", hint = "# hint: ";
  EXPECT_EQ(first.rfind(expect, 0), 0u) << path << ": first line must be '" << expect << "...'";
  std::istringstream s(first.substr(expect.size()));
  char colon = 0;
  s >> e.line >> colon >> e.col;
  std::getline(s >> std::ws, e.message);
  EXPECT_EQ(colon, ':') << path;
  EXPECT_FALSE(e.message.empty()) << path;
  if (second.rfind(element, 0) == 0) {
    e.has_element = true;
    e.element = second.substr(element.size());
  }
  if (third.rfind(hint, 0) == 0) e.hint = third.substr(hint.size());
  return e;
}

class ErrorCorpus : public ::testing::TestWithParam<std::string> {};

TEST_P(ErrorCorpus, ReportsLocationElementAndMessage) {
  const std::string path = GetParam();
  const Expectation want = read_expectation(path);
  try {
    load_mechanism(path);
    FAIL() << path << " was accepted";
  } catch (const UserError& e) {
    EXPECT_EQ(e.loc().file, path);
    EXPECT_EQ(e.loc().line, want.line) << e.what();
    EXPECT_EQ(e.loc().col, want.col) << e.what();
    EXPECT_NE(e.message().find(want.message), std::string::npos)
        << "want '" << want.message << "' in: " << e.what();
    if (want.has_element) {
      EXPECT_EQ(e.element(), want.element) << e.what();
    }
    EXPECT_FALSE(e.hint().empty()) << "every error suggests a fix: " << e.what();
    EXPECT_NE(e.hint().find(want.hint), std::string::npos)
        << "want '" << want.hint << "' in: " << e.what();
  }
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  return fs::path(info.param).stem().string();
}

INSTANTIATE_TEST_SUITE_P(Spec, ErrorCorpus, ::testing::ValuesIn(corpus()), test_name);

TEST(ErrorCorpusSize, AtLeastThirtyCases) { EXPECT_GE(corpus().size(), 30u); }

// Parses or throws UserError; anything else (another exception, a crash) fails the test.
void expect_parses_or_user_error(const std::string& text, const std::string& what) {
  try {
    parse_mechanism(text, "fuzz.yaml");
  } catch (const UserError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": " << typeid(e).name() << ": " << e.what();
  }
}

TEST(SpecFuzz, EveryPrefixParsesOrThrowsUserError) {
  const std::string spec = kSampleSpec;
  for (size_t n = 0; n <= spec.size(); ++n)
    expect_parses_or_user_error(spec.substr(0, n), "prefix of " + std::to_string(n) + " bytes");
}

TEST(SpecFuzz, EveryLineDeletionParsesOrThrowsUserError) {
  std::vector<std::string> lines;
  std::istringstream in(kSampleSpec);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  for (size_t skip = 0; skip < lines.size(); ++skip) {
    std::string text;
    for (size_t i = 0; i < lines.size(); ++i)
      if (i != skip) text += lines[i] + "\n";
    expect_parses_or_user_error(text, "without line " + std::to_string(skip + 1));
  }
}

// Random edits with YAML's structural characters; a fixed seed keeps the cases the same on
// every run. This found a crash that truncations and line deletions did not.
TEST(SpecFuzz, RandomEditsParseOrThrowUserError) {
  std::mt19937 rng(20240601);
  const std::string base = kSampleSpec;
  const std::string alphabet = "{}[]:,-# \n'\"&*!|>?abz019._";
  for (int round = 0; round < 3000; ++round) {
    std::string text = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int k = 0; k < edits; ++k) {
      const size_t pos = rng() % text.size();
      const char c = alphabet[rng() % alphabet.size()];
      switch (rng() % 3) {
        case 0:
          text[pos] = c;
          break;
        case 1:
          text.erase(pos, 1 + rng() % 8);
          break;
        default:
          text.insert(pos, 1, c);
      }
    }
    expect_parses_or_user_error(text, "edit round " + std::to_string(round));
  }
}

TEST(SpecFuzz, CompleteSampleParses) { EXPECT_NO_THROW(parse_mechanism(kSampleSpec, "s.yaml")); }

}  // namespace
}  // namespace sinew
