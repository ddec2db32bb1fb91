// generated/ is committed: it must be exactly what the compiler makes of specs/ today, every
// spec must have its generated model, and every generated model must be linked.
#include <gtest/gtest.h>

#include <dirent.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "compiler/codegen/codegen.h"
#include "compiler/pipeline.h"
#include "generated/registry.h"
#include "tests/unit/sanitizer_build.h"

namespace sinew {
namespace {

const std::string kRoot = SINEW_SOURCE_DIR;

std::vector<std::string> spec_files() {
  std::vector<std::string> out;
  DIR* d = opendir((kRoot + "/specs").c_str());
  if (!d) return out;
  while (dirent* e = readdir(d)) {
    const std::string n = e->d_name;
    if (n.size() > 5 && n.substr(n.size() - 5) == ".yaml") out.push_back(kRoot + "/specs/" + n);
  }
  closedir(d);
  std::sort(out.begin(), out.end());
  return out;
}

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Generated, EverySpecRegeneratesToTheCommittedFiles) {
  const auto specs = spec_files();
  ASSERT_GE(specs.size(), 6u);
  for (const std::string& spec : specs) {
    const CompiledSpec c = compile_spec(spec);
    const GeneratedFiles g = emit_model(c.kernels);
    const std::string dir = kRoot + "/generated/" + c.kernels.model + "/" + c.kernels.model;
    EXPECT_EQ(g.header, read(dir + ".h")) << spec << ": regenerate generated/ (see registry.cpp)";
    EXPECT_EQ(g.source, read(dir + ".cpp")) << spec;
    EXPECT_EQ(g.json, read(dir + ".json")) << spec;
  }
}

TEST(Generated, SameSpecTwiceInOneProcessIsByteIdentical) {
  const std::string spec = kRoot + "/specs/quail_leg_bio4.yaml";
  const GeneratedFiles a = emit_model(compile_spec(spec).kernels);
  const GeneratedFiles b = emit_model(compile_spec(spec).kernels);
  EXPECT_EQ(a.header, b.header);
  EXPECT_EQ(a.source, b.source);
  EXPECT_EQ(a.json, b.json);
}

TEST(Generated, EverySpecIsLinked) {
  std::vector<std::string> models;
  for (const std::string& spec : spec_files()) models.push_back(load_mechanism(spec).name);
  std::sort(models.begin(), models.end());
  std::vector<std::string> linked = linked_model_names();
  std::sort(linked.begin(), linked.end());
  EXPECT_EQ(models, linked);
}

// The committed kernels compile warning-free as C++17 with both compilers, on their own
// (the header carries the ABI block: no Sinew include path needed).
TEST(Generated, CompileWarningFreeWithGccAndClang) {
  // It only spawns the system's compilers on committed files: the sanitizer pass would repeat
  // the Release pass's work exactly (57 s of its CPU) and instrument nothing.
#ifdef SINEW_UNDER_ASAN
  GTEST_SKIP() << "spawns uninstrumented compilers only; run by the Release pass";
#endif
  for (const char* cxx : {"g++", "clang++"}) {
    if (std::system((std::string("command -v ") + cxx + " > /dev/null").c_str()) != 0) {
      ADD_FAILURE() << cxx << " not found (.ci/setup installs it)";
      continue;
    }
    for (const std::string& spec : spec_files()) {
      const std::string model = load_mechanism(spec).name;
      const std::string src = kRoot + "/generated/" + model + "/" + model + ".cpp";
      const std::string obj = ::testing::TempDir() + model + "_" + cxx + ".o";
      const std::string cmd = std::string(cxx) +
                              " -std=c++17 -O1 -Wall -Wextra -Wpedantic -Werror -Wshadow "
                              "-Wconversion -Wno-sign-conversion -c '" + src + "' -o '" + obj + "'";
      EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
    }
  }
}

}  // namespace
}  // namespace sinew
