// EmitOptions::vector_trig (compiler/codegen/emit_cpp.cpp): the sines and cosines of the
// coordinates (and, with LowerOptions::angle_sums, of sums of them) go through one batch of
// sincos4 calls per function, the default output is untouched,
// and the kernels agree with the interpreted model to 1e-12 on the three paths of the helper
// (compiler/codegen/sincos4_source.h): the portable one (std::sin/std::cos, default flags),
// the inline AVX2 polynomial (-mavx2 -mfma) and glibc's libmvec (-mavx2 -DSINEW_LIBMVEC
// -lmvec), the last two where the CPU has AVX2 and FMA; the helper alone is checked against
// std::sin/std::cos at millions of arguments.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "compiler/codegen/emit_cpp.h"
#include "compiler/codegen/interpret.h"
#include "compiler/codegen/jit.h"
#include "compiler/codegen/sincos4_source.h"
#include "compiler/pipeline.h"
#include "generated/registry.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

KernelSet chain7() {
  CompileOptions o;
  o.build.dynamics = DynamicsMode::On;
  o.build.kernels = {"mass_matrix", "gravity", "bias"};
  return compile_spec(std::string(SINEW_SOURCE_DIR) + "/specs/bench/chain_7.yaml", o).kernels;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(CodegenVectorTrig, OneBatchPerFunctionAndTheDefaultUntouched) {
  const KernelSet ks = chain7();
  const codegen::LoweredModel lm = codegen::lower_model(ks);
  EmitOptions vt;
  vt.vector_trig = true;
  const std::string plain = emit_model(ks, lm).source, batched = emit_model(ks, lm, vt).source;
  EXPECT_EQ(plain.find("sincos4"), std::string::npos);
  EXPECT_EQ(count(batched, "inline void sincos4("), 1u);
  // M, G, h and evaluate_all_prepared read all 7 angles at the top: one batch each, two
  // calls of 4 (the second padded), in input order; evaluate_all shares them the same way
  EXPECT_EQ(count(batched, "sincos4(q[0], q[1], q[2], q[3], trig0_s, trig0_c);"), 5u)
      << batched.substr(0, 4000);
  EXPECT_EQ(count(batched, "sincos4(q[4], q[5], q[6], 0.0, trig0_s + 4, trig0_c + 4);"), 5u);
  EXPECT_EQ(count(batched, "std::sin(q["), 0u);
  EXPECT_EQ(count(plain, "std::sin(q["), count(plain, "std::cos(q["));
}

// With the angle sums of the lowering, the mass matrix and gravity take the sines and
// cosines of the absolute angles q0, q0 + q1, ... in one batch, declared before it as
// prefix sums, and no longer compose them by products
TEST(CodegenVectorTrig, AngleSumsBatchTheAbsoluteAngles) {
  const KernelSet ks = chain7();
  const codegen::LoweredModel lm = codegen::lower_model(ks, {}, {true});
  EmitOptions vt;
  vt.vector_trig = true;
  const std::string src = emit_model(ks, lm, vt).source;
  const std::string mass = src.substr(src.find("void chain_7_mass_matrix("));
  const std::string head = mass.substr(0, mass.find("sincos4(t4"));
  EXPECT_NE(head.find("const double t1 = q[0] + q[1];\n"), std::string::npos) << head;
  EXPECT_NE(head.find("const double t6 = q[6] + t5;\n"), std::string::npos) << head;
  EXPECT_NE(head.find("sincos4(q[0], t1, t2, t3, trig0_s, trig0_c);"), std::string::npos);
  EXPECT_NE(mass.find("sincos4(t4, t5, t6, 0.0, trig0_s + 4, trig0_c + 4);"), std::string::npos);
  // fewer operations than composing the rotations (the counts of the kernels' comments)
  const codegen::LoweredModel plain = codegen::lower_model(ks);
  for (size_t k = 0; k < 2; ++k)  // mass_matrix, gravity
    EXPECT_LT(codegen::count_ops(lm.kernels[k]).total(),
              codegen::count_ops(plain.kernels[k]).total() - 30)
        << ks.kernels[k].name;
}

// The batched source compiles warning-free with the strict embedded flags of
// test_codegen_emit.cpp, with gcc and clang, on both paths of its helper.
TEST(CodegenVectorTrig, CompilesWarningFreeWithGccAndClangOnBothPaths) {
  const KernelSet ks = chain7();
  EmitOptions vt;
  vt.vector_trig = true;
  std::string tmpl = (fs::temp_directory_path() / "sinew-vtc-XXXXXX").string();
  const fs::path dir = mkdtemp(tmpl.data());
  write_model_files(emit_model(ks, codegen::lower_model(ks, {}, {true}), vt), ks.model,
                    dir.string());
  const fs::path src = dir / ks.model / (ks.model + ".cpp");
  int compiled = 0;
  for (const char* cxx : {"g++", "clang++"}) {
    if (std::system((std::string("command -v ") + cxx + " > /dev/null 2>&1").c_str()) != 0)
      continue;
    for (const char* extra : {"", " -mavx2 -DSINEW_LIBMVEC"}) {
      const std::string cmd = std::string(cxx) +
                              " -std=c++17 -Wall -Wextra -Werror -pedantic -Wshadow -Wconversion "
                              "-Wdouble-promotion -fno-exceptions -fno-rtti -O1 -c" +
                              extra + " -o '" + (dir / "k.o").string() + "' '" + src.string() +
                              "' 2>&1";
      EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
      ++compiled;
    }
  }
  fs::remove_all(dir);
  if (compiled == 0) GTEST_SKIP() << "neither g++ nor clang++ found";
}

class CodegenVectorTrigJit : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "sinew-vt-XXXXXX").string();
    cache_ = mkdtemp(tmpl.data());
  }
  void TearDown() override { fs::remove_all(cache_); }

  // every kernel and evaluate_all against the interpreted model at 50 random states
  void expect_agree(const JitOptions& o) {
    const KernelSet ks = chain7();
    const auto gen = jit_compile(ks, o);
    const InterpretedModel ref(ks);
    const auto* table = dynamic_cast<const FunctionTableModel*>(gen.get());
    ASSERT_NE(table, nullptr);
    std::mt19937 rng(4);
    std::uniform_real_distribution<double> angle(-6.0, 6.0), speed(-2.0, 2.0);
    for (int n = 0; n < 50; ++n) {
      std::vector<double> q(7), qd(7), p = ref.p_defaults();
      for (int i = 0; i < 7; ++i) q[i] = angle(rng), qd[i] = speed(rng);
      std::vector<std::vector<double>> all(static_cast<size_t>(ref.nkernels()));
      std::vector<double*> outs;
      for (int k = 0; k < ref.nkernels(); ++k) {
        all[k].resize(ref.shape(k).size());
        outs.push_back(all[k].data());
      }
      table->info()->evaluate_all(q.data(), qd.data(), p.data(), outs.data());
      for (int k = 0; k < ref.nkernels(); ++k) {
        std::vector<double> a(ref.shape(k).size()), b(a.size());
        gen->eval(k, q.data(), qd.data(), p.data(), a.data());
        ref.eval(k, q.data(), qd.data(), p.data(), b.data());
        for (size_t e = 0; e < a.size(); ++e) {
          EXPECT_NEAR(a[e], b[e], 1e-12 * (1 + std::fabs(b[e]))) << ref.kernel_name(k) << e;
          EXPECT_NEAR(all[k][e], b[e], 1e-12 * (1 + std::fabs(b[e]))) << ref.kernel_name(k) << e;
        }
      }
    }
  }
  fs::path cache_;
};

bool has_avx2_fma() {
#if defined(__x86_64__)
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
#else
  return false;
#endif
}

// symbols of the compiled models in dir whose name contains what
bool references(const fs::path& dir, const std::string& what) {
  bool found = false;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == ".so") {
      FILE* nm = popen(("nm -D '" + e.path().string() + "' 2>/dev/null").c_str(), "r");
      if (!nm) return false;
      char line[512];
      while (std::fgets(line, sizeof line, nm))
        found = found || std::string(line).find(what) != std::string::npos;
      pclose(nm);
    }
  return found;
}

TEST_F(CodegenVectorTrigJit, PortablePathAgreesWithInterpreted) {
  JitOptions o;
  o.cache_dir = cache_.string();
  o.emit.vector_trig = true;
  expect_agree(o);
}

TEST_F(CodegenVectorTrigJit, InlineAvx2PathAgreesWithInterpreted) {
  if (!has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  JitOptions o;
  o.cache_dir = cache_.string();
  o.emit.vector_trig = true;
  o.extra_flags = {"-mavx2", "-mfma"};
  expect_agree(o);
  EXPECT_FALSE(references(cache_, "_ZGVdN4v_")) << "the inline path should not call libmvec";
}

// The helper alone, on each path: a program that includes its source compares it with
// std::sin/std::cos and prints the largest error in ulps of the result (at 4 million random
// arguments in [-20, 20] and [-1e5, 1e5]) and whether the special arguments (beyond 1e5,
// infinities, NaN, zeros, multiples of pi/2) came out as std::sin/std::cos give them.
TEST(CodegenVectorTrig, HelperMatchesStdSinCosOnEveryPath) {
  std::string tmpl = (fs::temp_directory_path() / "sinew-sc4-XXXXXX").string();
  const fs::path dir = mkdtemp(tmpl.data());
  const fs::path src = dir / "check.cpp";
  {
    std::ofstream out(src);
    out << "#include <cmath>\n#include <cstdio>\n#include <cstdint>\n"
        << codegen::sincos4_source() << R"(
static double ulps(double got, double want) {
  if (std::isnan(want)) return std::isnan(got) ? 0.0 : 1e300;
  const double e = std::fabs(got - want);
  return e == 0.0 ? 0.0 : e / std::ldexp(1.0, std::ilogb(want == 0.0 ? 1e-300 : want) - 52);
}
int main() {
  double worst = 0.0;
  std::uint64_t seed = 1;
  for (int i = 0; i < 1000000; ++i) {
    double x[4], s[4], c[4];
    for (double& xi : x) {
      seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
      const double u = static_cast<double>(seed >> 11) * 0x1.0p-53 * 2.0 - 1.0;
      xi = u * (i % 2 ? 20.0 : 1e5);
    }
    sincos4(x[0], x[1], x[2], x[3], s, c);
    for (int k = 0; k < 4; ++k) {
      worst = std::fmax(worst, ulps(s[k], std::sin(x[k])));
      worst = std::fmax(worst, ulps(c[k], std::cos(x[k])));
    }
  }
  const double special[8] = {1e6, -1e300, NAN, INFINITY, -INFINITY, 0.0, 1.5707963267948966,
                             -3.1415926535897931};
  int wrong = 0;
  for (int at = 0; at < 8; at += 4) {
    double s[4], c[4];
    sincos4(special[at], special[at + 1], special[at + 2], special[at + 3], s, c);
    for (int k = 0; k < 4; ++k) {
      const double x = special[at + k];
      wrong += ulps(s[k], std::sin(x)) > 4.0 && std::fabs(s[k] - std::sin(x)) > 1e-16;
      wrong += ulps(c[k], std::cos(x)) > 4.0 && std::fabs(c[k] - std::cos(x)) > 1e-16;
    }
  }
  std::printf("%g %d\n", worst, wrong);
  return 0;
}
)";
  }
  struct Path {
    const char* flags;
    double max_ulps;
    bool needs_avx2;
  };
  int ran = 0;
  for (const Path& path : {Path{"", 0.0, false}, Path{"-mavx2 -mfma", 2.0, true},
                           Path{"-mavx2 -mfma -DSINEW_LIBMVEC -lmvec", 4.0, true}}) {
    if (path.needs_avx2 && !has_avx2_fma()) continue;
    const fs::path exe = dir / "check";
    const std::string cmd = "g++ -std=c++17 -O2 -Wall -Wextra -Werror " + std::string(path.flags) +
                            " -o '" + exe.string() + "' '" + src.string() + "' -lm 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
    FILE* run = popen(("'" + exe.string() + "'").c_str(), "r");
    ASSERT_NE(run, nullptr);
    double worst = -1;
    int wrong = -1;
    EXPECT_EQ(std::fscanf(run, "%lf %d", &worst, &wrong), 2) << path.flags;
    pclose(run);
    EXPECT_LE(worst, path.max_ulps) << "flags: " << path.flags;
    EXPECT_GE(worst, 0.0) << path.flags;
    EXPECT_EQ(wrong, 0) << path.flags;
    ++ran;
  }
  fs::remove_all(dir);
  EXPECT_GE(ran, 1);
}

// Models beyond the chain, with loops, cables, motors and sections in evaluate_all: each
// kernel and evaluate_all compiled with --vector-trig for AVX2 and FMA agree with the
// committed generated model (the default emission, itself checked against the interpreter)
// at random states.
TEST_F(CodegenVectorTrigJit, SpecsAgreeWithTheirGeneratedModels) {
  if (!has_avx2_fma()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  for (const char* name : {"four_bar_biped", "human_leg", "quail_leg_3cables"}) {
    const sinew_model_info* linked = linked_model(name);
    ASSERT_NE(linked, nullptr) << name;
    const KernelSet ks =
        compile_spec(std::string(SINEW_SOURCE_DIR) + "/specs/" + name + ".yaml", {}).kernels;
    JitOptions o;
    o.cache_dir = cache_.string();
    o.emit.vector_trig = true;
    o.extra_flags = {"-mavx2", "-mfma"};
    const auto gen = jit_compile(ks, o);
    const auto* table = dynamic_cast<const FunctionTableModel*>(gen.get());
    ASSERT_NE(table, nullptr);
    const sinew_model_info* vt = table->info();
    ASSERT_EQ(vt->nkernels, linked->nkernels) << name;
    const auto nq = static_cast<size_t>(vt->nq);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    size_t compared = 0;
    for (int n = 0; n < 5; ++n) {
      std::vector<double> q(nq), qd(nq), p(linked->p_defaults, linked->p_defaults + linked->np);
      for (size_t i = 0; i < nq; ++i) q[i] = u(rng), qd[i] = u(rng);
      std::vector<std::vector<double>> a(static_cast<size_t>(vt->nkernels)), b = a;
      std::vector<double*> oa, ob;
      for (int k = 0; k < vt->nkernels; ++k) {
        const auto size = static_cast<size_t>(vt->kernels[k].rows * vt->kernels[k].cols);
        a[k].assign(size, 0.0), b[k].assign(size, 0.0);
        oa.push_back(a[k].data()), ob.push_back(b[k].data());
      }
      vt->evaluate_all(q.data(), qd.data(), p.data(), oa.data());
      linked->evaluate_all(q.data(), qd.data(), p.data(), ob.data());
      for (int k = 0; k < vt->nkernels; ++k) {
        std::vector<double> one(a[k].size());
        vt->kernels[k].fn(q.data(), qd.data(), p.data(), one.data());
        for (size_t e = 0; e < one.size(); ++e) {
          if (!std::isfinite(b[k][e])) continue;  // outside a loop's or cable's domain
          ++compared;
          const double tol = 1e-12 * (1 + std::fabs(b[k][e]));
          EXPECT_NEAR(a[k][e], b[k][e], tol) << name << " " << vt->kernels[k].name << " " << e;
          EXPECT_NEAR(one[e], b[k][e], tol) << name << " " << vt->kernels[k].name << " " << e;
        }
      }
    }
    EXPECT_GT(compared, 500u) << name;  // most entries are finite at these states
  }
}

TEST_F(CodegenVectorTrigJit, LibmvecPathAgreesWithInterpreted) {
#if defined(__x86_64__) && defined(__GLIBC__)
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "this CPU has no AVX2";
  JitOptions o;
  o.cache_dir = cache_.string();
  o.emit.vector_trig = true;
  o.extra_flags = {"-mavx2", "-mfma", "-DSINEW_LIBMVEC"};
  o.libs = {"-lmvec"};
  expect_agree(o);
  // and the library really calls libmvec (the guard did not fall back to std::sin)
  EXPECT_TRUE(references(cache_, "_ZGVdN4v_sin")) << "no _ZGVdN4v_sin in the compiled model";
#else
  GTEST_SKIP() << "libmvec is glibc x86-64 only";
#endif
}

}  // namespace
}  // namespace sinew
