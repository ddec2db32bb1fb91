// Emission: header/source/JSON content, the ABI copy, determinism (twice in a process, in
// two processes, against golden files), write_model, and compiling the generated code
// with gcc and clang at -Werror.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "compiler/codegen/abi_block.h"
#include "compiler/codegen/codegen.h"
#include "compiler/codegen/layout.h"
#include "tests/unit/test_codegen_fixtures.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << p;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory under the system temp dir, removed when the test ends.
struct TempDir {
  fs::path path;
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "sinew-codegen-XXXXXX").string();
    path = mkdtemp(tmpl.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

// Runs a shell command, returns its exit status and (through output) stdout + stderr.
int run(const std::string& cmd, std::string* output = nullptr) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  std::string out;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  int rc = pclose(pipe);
  if (output) *output = out;
  return rc;
}

// Some line of text contains all the pieces, in order (clang-format aligns trailing
// comments, so the spacing between code and comment varies).
bool has_line(const std::string& text, const std::vector<std::string>& pieces) {
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    size_t at = 0;
    bool all = true;
    for (const auto& piece : pieces) {
      at = line.find(piece, at);
      if (at == std::string::npos) {
        all = false;
        break;
      }
      at += piece.size();
    }
    if (all) return true;
  }
  return false;
}

bool on_path(const std::string& exe) { return run("command -v " + exe + " > /dev/null") == 0; }

std::vector<KernelSet> fixtures() {
  return {testing::pendulum_set(), testing::cable_set(), testing::shared_sin_set()};
}

// Runs this test binary again, in child mode, writing every fixture model to dir.
int run_child(const fs::path& dir, const std::string& env = "", std::string* output = nullptr) {
  const std::string self = fs::read_symlink("/proc/self/exe").string();  // not the shell's
  return run(env + " SINEW_CODEGEN_CHILD_OUT='" + dir.string() + "' '" + self +
                 "' --gtest_filter=CodegenEmit.ChildWritesFixtureModels",
             output);
}

// Child mode of the cross-process tests: a process that only builds and writes the fixtures,
// so GiNaC creates the same symbols in the same order every time.
TEST(CodegenEmit, ChildWritesFixtureModels) {
  const char* out = std::getenv("SINEW_CODEGEN_CHILD_OUT");
  if (!out) GTEST_SKIP() << "only runs as a child of the cross-process tests";
  for (const KernelSet& ks : fixtures()) write_model(ks, out);
}

TEST(CodegenEmit, AbiBlockIsAnExactCopyOfRuntimeHeader) {
  std::string abi = read(fs::path(SINEW_SOURCE_DIR) / "runtime" / "sinew_abi.h");
  size_t b = abi.find("#ifndef SINEW_ABI_V2");
  const std::string end = "#endif /* SINEW_ABI_V2 */";
  size_t e = abi.find(end);
  ASSERT_NE(b, std::string::npos);
  ASSERT_NE(e, std::string::npos);
  EXPECT_EQ(codegen::abi_block(), abi.substr(b, e + end.size() - b) + "\n");
  GeneratedFiles f = emit_model(testing::shared_sin_set());
  EXPECT_NE(f.header.find(codegen::abi_block()), std::string::npos)
      << "clang-format must not touch the ABI block";
}

// The ABI header is C: a C program, a MEX file or a ctypes binding includes it alone.
TEST(CodegenEmit, AbiHeaderCompilesAsStrictC99) {
  if (std::system("command -v gcc > /dev/null") != 0) GTEST_SKIP() << "no gcc";
  const fs::path dir = fs::temp_directory_path() / ("sinew_abi_c_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path c = dir / "use_abi.c";
  std::ofstream(c) << "#include \"runtime/sinew_abi.h\"\n"
                      "int model_ok(const sinew_model_info* m) {\n"
                      "  return m->abi_version == SINEW_ABI_VERSION && m->nkernels > 0 &&\n"
                      "         (m->kernels[0].reads & SINEW_READS_QD) == 0;\n"
                      "}\n";
  const std::string cmd = "gcc -std=c99 -pedantic -Wall -Wextra -Werror -c -I'" +
                          std::string(SINEW_SOURCE_DIR) + "' -o '" + (dir / "use_abi.o").string() +
                          "' '" + c.string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  fs::remove_all(dir);
}

TEST(CodegenEmit, HeaderDocumentsTheModel) {
  std::string h = emit_model(testing::pendulum_set()).header;
  for (const char* want : {
           "// pendulum2.h: kernels of model 'pendulum2' from pendulum2.yaml.",
           "generated by sinew 0.1.0 — do not edit",
           "//   void pendulum2_<kernel>(const double* q, const double* qd, const double* p,",
           "//   q[1]  q2  (rad)",
           "//   p[4]  g  (m/s^2) = 9.8100000000000005",
           "//   2: potential_hessian [2 x 2]\n//        d2U/dq2 (J/rad^2)\n"
           "//        rows: q1, q2\n//        cols: q1, q2\n",
           "//   5: kinetic_energy [1 x 1], uses qd",
           "#pragma once",
           "constexpr int pendulum2_nq = 2, pendulum2_np = 5, pendulum2_npc = 10;",
           "extern \"C\" void pendulum2_prepare(const double* p, double* pc) noexcept;",
           "extern \"C\" void pendulum2_potential(const double* q, const double* qd, const double* "
           "p,",
           "extern \"C\" void pendulum2_evaluate_all(const double* q, const double* qd, const "
           "double* p,",
           "double* const* outs) noexcept;",
           "extern \"C\" const sinew_model_info* pendulum2_model_info(void);",
       })
    EXPECT_NE(h.find(want), std::string::npos) << "missing: " << want << "\n" << h;
}

TEST(CodegenEmit, SourceIsStraightLineEmbeddedCode) {
  for (const KernelSet& ks : fixtures()) {
    std::string src = emit_model(ks).source;
    // only <cmath> and the model's own header
    std::istringstream lines(src);
    std::string line;
    while (std::getline(lines, line)) {
      if (line.rfind("#include", 0) != 0) continue;
      EXPECT_TRUE(line == "#include <cmath>" || line == "#include \"" + ks.model + ".h\"") << line;
    }
    for (const char* banned :
         {" new ", "malloc", "throw", "std::vector", "std::string", "try {", "static double"})
      EXPECT_EQ(src.find(banned), std::string::npos) << ks.model << " contains " << banned;
    EXPECT_NE(src.find("static const sinew_model_info k_model_info"), std::string::npos);
  }
}

TEST(CodegenEmit, SourceMapsEntriesToNamesAndWritesZerosDirectly) {
  std::string src = emit_model(testing::pendulum_set()).source;
  EXPECT_NE(src.find("// potential_hessian[q1][q2]"), std::string::npos);
  EXPECT_NE(src.find("// potential_gradient[q2]"), std::string::npos);
  EXPECT_NE(src.find("// positions[link2][y]"), std::string::npos);
  EXPECT_TRUE(has_line(src, {"out[0] = 0.0;", "// structure[0][0]"})) << src;
  EXPECT_TRUE(has_line(src, {"out[1] = 0.33333333333333331;", "// structure[0][1]"}));
  EXPECT_TRUE(has_line(src, {"out[3] = 0.0;", "// structure[1][1]"}));
  // structure only needs l1 * l1 * g: one function, two multiplications, no q or qd
  size_t fn = src.find("void pendulum2_structure(");
  ASSERT_NE(fn, std::string::npos);
  std::string body = src.substr(fn, src.find("\n}\n", fn) - fn);
  EXPECT_NE(body.find("(void)q;"), std::string::npos) << body;
  EXPECT_NE(body.find("(void)qd;"), std::string::npos) << body;
  EXPECT_NE(body.find("p[2] * p[2]"), std::string::npos) << body;
  // no pow for integer powers, and sin/cos of one argument in one declaration
  EXPECT_EQ(src.find("pow("), std::string::npos);
  EXPECT_NE(src.find(" = std::sin(q[0]), t"), std::string::npos) << src;
  EXPECT_NE(src.find(" = std::cos(q[0]);"), std::string::npos);
}

// Each entry is stored right after the declaration of its value (frees its register; the
// header then asks for outputs that do not overlap the inputs): the nearest line above a
// store of a temporary that is not itself a store declares that temporary, unless the store
// opens an evaluate_all section (the value came from the shared code before it).
TEST(CodegenEmit, StoresFollowTheirValues) {
  int checked = 0, opening = 0;
  for (const KernelSet& ks : fixtures()) {
    std::istringstream lines(emit_model(ks).source);
    std::string line, last_code;
    bool section_start = false;
    while (std::getline(lines, line)) {
      const size_t eq = line.find("] = t");
      if (line.find("if (double* const out = outs[") != std::string::npos) {
        section_start = true;
      } else if (line.find("out[") != std::string::npos && eq != std::string::npos) {
        const std::string temp = line.substr(eq + 4, line.find(';', eq) - eq - 4);
        if (section_start) {
          ++opening;
        } else {
          EXPECT_NE(last_code.find(" " + temp + " = "), std::string::npos)
              << ks.model << ": '" << line << "' after '" << last_code << "'";
          ++checked;
        }
      } else if (line.find("const double ") != std::string::npos) {
        last_code = line;
        section_start = false;
      } else if (line.find("out[") == std::string::npos) {
        last_code.clear();  // a new function: its first store of a temporary must follow it
      }
    }
  }
  EXPECT_GT(checked, 20);
  EXPECT_GT(opening, 0);
}

TEST(CodegenEmit, EvaluateAllSkipsNullOutputsAndAcceptsNullQd) {
  std::string src = emit_model(testing::pendulum_set()).source;
  EXPECT_NE(src.find("if (double* const out = outs[6]) {  // structure [2 x 2]"),
            std::string::npos);
  EXPECT_NE(src.find("static const double k_zero_qd[2] = {};"), std::string::npos);
  EXPECT_NE(src.find("if (!qd) qd = k_zero_qd;"), std::string::npos);
  // a model without qd kernels has no such table
  EXPECT_EQ(emit_model(testing::shared_sin_set()).source.find("k_zero_qd"), std::string::npos);
}

TEST(CodegenEmit, JsonSidecarHasSizesNamesAndOpCounts) {
  std::string text = emit_model(testing::pendulum_set()).json;
  nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(text, j.dump(2) + "\n");  // sorted keys, 2-space indent
  EXPECT_EQ(j["model"], "pendulum2");
  EXPECT_EQ(j["source"], "pendulum2.yaml");
  EXPECT_EQ(j["nq"], 2);
  EXPECT_EQ(j["np"], 5);
  EXPECT_EQ(j["q_names"], (std::vector<std::string>{"q1", "q2"}));
  EXPECT_EQ(j["p_names"][4], "g");
  EXPECT_EQ(j["p_defaults"][4], 9.81);
  EXPECT_EQ(j["sinew_version"], "0.1.0");
  EXPECT_EQ(j["meta"]["bodies"], (std::vector<std::string>{"link1", "link2"}));
  ASSERT_EQ(j["kernels"].size(), 7u);
  const auto& hess = j["kernels"][2];
  EXPECT_EQ(hess["name"], "potential_hessian");
  EXPECT_EQ(hess["rows"], 2);
  EXPECT_EQ(hess["cols"], 2);
  EXPECT_EQ(hess["row_names"], (std::vector<std::string>{"q1", "q2"}));
  EXPECT_EQ(hess["uses_qd"], false);
  EXPECT_EQ(j["kernels"][5]["uses_qd"], true);
  const auto& ops = j["kernels"][3]["ops"];  // positions
  EXPECT_EQ(ops["calls"]["sincos"], 2);
  EXPECT_FALSE(ops["calls"].contains("sin"));
  EXPECT_EQ(ops["total"].get<int>(),
            ops["add"].get<int>() + ops["mul"].get<int>() + ops["div"].get<int>() + 2);
  EXPECT_EQ(j["kernels"][6]["ops"]["total"], 2);  // structure: l1 * l1 * g
  EXPECT_TRUE(j["evaluate_all"]["ops"].contains("total"));
}

TEST(CodegenEmit, EvaluateAllComputesASharedSineOnce) {
  nlohmann::json j = nlohmann::json::parse(emit_model(testing::shared_sin_set()).json);
  for (const auto& k : j["kernels"]) EXPECT_EQ(k["ops"]["calls"]["sin"], 1) << k["name"];
  EXPECT_EQ(j["evaluate_all"]["ops"]["calls"]["sin"], 1);
  EXPECT_EQ(j["evaluate_all"]["ops"]["add"], 2);  // q1 + q2 once, then + q1 for k2
}

TEST(CodegenEmit, SameKernelSetGivesIdenticalBytesInOneProcess) {
  for (const KernelSet& ks : fixtures()) {
    GeneratedFiles a = emit_model(ks), b = emit_model(ks);
    EXPECT_EQ(a.header, b.header);
    EXPECT_EQ(a.source, b.source);
    EXPECT_EQ(a.json, b.json);
  }
}

// Two fresh processes give the same bytes, and those are the committed golden files
// (regenerate with SINEW_UPDATE_GOLDEN=1 after a deliberate change of the output).
TEST(CodegenEmit, SeparateProcessesAndGoldenFilesAgree) {
  // GiNaC's hashes change with the address layout of each process: three of them
  TempDir a, b, c;
  ASSERT_EQ(run_child(a.path), 0);
  ASSERT_EQ(run_child(b.path), 0);
  ASSERT_EQ(run_child(c.path), 0);
  const fs::path golden = fs::path(SINEW_SOURCE_DIR) / "tests" / "golden";
  const bool update = std::getenv("SINEW_UPDATE_GOLDEN") != nullptr;
  for (const KernelSet& ks : fixtures()) {
    for (const char* ext : {".h", ".cpp", ".json"}) {
      const fs::path rel = fs::path(ks.model) / (ks.model + ext);
      std::string text = read(a.path / rel);
      ASSERT_FALSE(text.empty()) << rel;
      EXPECT_EQ(text, read(b.path / rel)) << rel << " differs between two processes";
      EXPECT_EQ(text, read(c.path / rel)) << rel << " differs between two processes";
      if (update) {
        fs::create_directories((golden / rel).parent_path());
        std::ofstream(golden / rel, std::ios::binary) << text;
      }
      EXPECT_EQ(text, read(golden / rel)) << rel << " differs from tests/golden/" << rel;
    }
  }
}

// The layout (compiler/codegen/layout.h) keeps every line within 100 columns and indents
// blocks, so the files read well with no formatter installed.
TEST(CodegenEmit, EveryLineFitsAndBlocksAreIndented) {
  for (const KernelSet& ks : fixtures()) {
    const GeneratedFiles g = emit_model(ks);
    for (const std::string* text : {&g.header, &g.source}) {
      std::istringstream lines(*text);
      std::string line;
      int n = 0;
      while (std::getline(lines, line)) {
        ++n;
        EXPECT_LE(static_cast<int>(line.size()), codegen::kColumnLimit)
            << ks.model << " line " << n << ": " << line;
      }
    }
    EXPECT_NE(g.source.find("\n  const double t0 = "), std::string::npos) << ks.model;
  }
}

TEST(CodegenLayout, WrapsLongCommentsDeclarationsAndTrailingComments) {
  const std::string args(60, 'a');
  const std::string text = "// " + std::string(70, 'w') + " " + std::string(40, 'v') + "\n" +
                           "void f(int " + args + ", int " + args + ") {\n" + "out[0] = t1;  // " +
                           std::string(95, 'c') + "\n" + "}\n";
  const std::string out = codegen::layout(text);
  std::istringstream lines(out);
  std::vector<std::string> v;
  for (std::string l; std::getline(lines, l);) v.push_back(l);
  ASSERT_EQ(v.size(), 7u) << out;
  EXPECT_EQ(v[0], "// " + std::string(70, 'w'));
  EXPECT_EQ(v[1], "// " + std::string(40, 'v'));
  EXPECT_EQ(v[2], "void f(int " + args + ",");
  EXPECT_EQ(v[3], "       int " + args + ") {");    // under the "("
  EXPECT_EQ(v[4], "  // " + std::string(95, 'c'));  // a comment too long to trail
  EXPECT_EQ(v[5], "  out[0] = t1;");
  EXPECT_EQ(v[6], "}");
  // verbatim between the markers
  const std::string raw = "// clang-format off\n{\nx;\n// clang-format on\n";
  EXPECT_EQ(codegen::layout(raw), raw);
}

TEST(CodegenEmit, WriteModelOnlyRewritesChangedFiles) {
  TempDir dir;
  KernelSet ks = testing::shared_sin_set();
  write_model(ks, dir.path.string());
  const fs::path h = dir.path / "shared" / "shared.h", cpp = dir.path / "shared" / "shared.cpp",
                 json = dir.path / "shared" / "shared.json";
  ASSERT_TRUE(fs::exists(h) && fs::exists(cpp) && fs::exists(json));
  const auto old_time = fs::file_time_type::clock::now() - std::chrono::hours(1);
  for (const auto& p : {h, cpp, json}) fs::last_write_time(p, old_time);
  write_model(ks, dir.path.string());
  for (const auto& p : {h, cpp, json}) EXPECT_EQ(fs::last_write_time(p), old_time) << p;
  ks.kernels[0].doc = "changed doc";
  write_model(ks, dir.path.string());
  EXPECT_NE(fs::last_write_time(h), old_time);
  EXPECT_NE(read(h).find("changed doc"), std::string::npos);
  EXPECT_TRUE(fs::is_empty(dir.path / "shared") == false);
  for (const auto& entry : fs::directory_iterator(dir.path / "shared"))
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << "left " << entry.path();
}

// Warning flags beyond the required -Wall -Wextra -Werror -pedantic, because the kernels
// are meant for embedded targets too.
const char* kStrictFlags =
    "-std=c++17 -Wall -Wextra -Werror -pedantic -Wshadow -Wconversion -Wdouble-promotion "
    "-fno-exceptions -fno-rtti -O1 -c";

void expect_compiles(const std::string& cxx) {
  TempDir dir;
  for (const KernelSet& ks : fixtures()) {
    write_model(ks, dir.path.string());
    const fs::path src = dir.path / ks.model / (ks.model + ".cpp");
    std::string log;
    int rc = run(cxx + " " + kStrictFlags + " -o '" + (dir.path / (ks.model + ".o")).string() +
                     "' '" + src.string() + "'",
                 &log);
    EXPECT_EQ(rc, 0) << cxx << " failed on " << ks.model << ":\n" << log;
  }
}

TEST(CodegenEmit, GeneratedCodeCompilesWithGcc) {
  if (!on_path("g++")) GTEST_SKIP() << "g++ not found";
  expect_compiles("g++");
}

TEST(CodegenEmit, GeneratedCodeCompilesWithClang) {
  if (!on_path("clang++")) GTEST_SKIP() << "clang++ not found";
  expect_compiles("clang++");
}

}  // namespace
}  // namespace sinew
