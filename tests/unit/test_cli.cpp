// The sinew program as a user runs it: each test starts the real executable (SINEW_SINEW_EXE)
// through the shell from the source tree, with stdout and stderr captured in separate files,
// and checks the exit status and what each stream holds. Error messages are interface, so
// the tests assert their text, the element they name and line:column.
//
// JIT compiles cost seconds, so every run shares one kernel cache (XDG_CACHE_HOME) under the
// test cache (SINEW_TEST_CACHE_DIR, tests/CMakeLists.txt): ctest runs each test in its own
// process, and later runs, and the sanitizer build's run, start warm.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "generated/registry.h"
#include "runtime/kernel_model.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr const char* kQuail = "specs/quail_leg.yaml";
constexpr const char* kMeasuredQ = "0.0493,-0.5055,1.1088,-1.4057";  // paper, sec 2.4

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Single-quoted for sh; the arguments the tests build contain no single quotes.
std::string quote(const std::string& s) { return "'" + s + "'"; }

struct Outcome {
  int status = -1;  // exit status; -1 when the program did not exit normally
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string tmpl = (fs::temp_directory_path() / "sinew-cli-XXXXXX").string();
    ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
    tmp_ = tmpl;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
  }

  // Runs `sinew <args>` in the source tree (so spec paths are relative, as in the docs).
  Outcome sinew(const std::string& args) const {
    const fs::path out = tmp_ / "stdout.txt", err = tmp_ / "stderr.txt";
    const std::string cmd =
        "cd " + quote(SINEW_SOURCE_DIR) +
        " && XDG_CACHE_HOME=" + quote(std::string(SINEW_TEST_CACHE_DIR) + "/cli") + " " +
        quote(SINEW_SINEW_EXE) + " " + args + " >" + quote(out.string()) + " 2>" +
        quote(err.string());
    const int raw = std::system(cmd.c_str());
    Outcome r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read_file(out);
    r.err = read_file(err);
    return r;
  }

  // `sinew eval` with --json that must succeed; returns the one JSON document on stdout
  // (json::parse rejects anything after it but white space).
  json eval_json(const std::string& args) const {
    const Outcome r = sinew("eval " + std::string(kQuail) + " " + args + " --json");
    EXPECT_EQ(r.status, 0) << r.err;
    try {
      return json::parse(r.out);
    } catch (const json::exception& e) {
      ADD_FAILURE() << "stdout is not one JSON document (" << e.what() << "):\n" << r.out;
      return json();
    }
  }

  fs::path tmp_;
};

std::vector<double> measured_q() { return {0.0493, -0.5055, 1.1088, -1.4057}; }

// The kernel evaluated in this process with the committed generated code: a reference that
// shares no code with the program's parsing, JIT and printing.
std::vector<double> linked_eval(const std::string& kernel) {
  const sinew_model_info* info = sinew::linked_model("quail_leg");
  if (!info) return {};
  const sinew::FunctionTableModel m(info, "linked");
  const int k = m.require(kernel);
  std::vector<double> out(m.shape(k).size());
  const std::vector<double> q = measured_q();
  m.eval(k, q.data(), nullptr, m.p_defaults().data(), out.data());
  return out;
}

std::vector<double> flatten(const json& value) {
  std::vector<double> v;
  for (const json& e : value) {
    if (e.is_array())
      for (const json& x : e) v.push_back(x.get<double>());
    else
      v.push_back(e.get<double>());
  }
  return v;
}

void expect_near_all(const std::vector<double>& a, const std::vector<double>& b, double tol) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], tol) << "entry " << i;
}

// ---- check -------------------------------------------------------------------------------

TEST_F(Cli, CheckPrintsTheSummaryOfTheQuailLeg) {
  const Outcome r = sinew("check " + std::string(kQuail));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("model quail_leg: planar, 4 coordinates"), std::string::npos) << r.out;
  for (const char* q : {"q1 (rad)", "q2 (rad)", "q3 (rad)", "q4 (rad)"})
    EXPECT_NE(r.out.find(q), std::string::npos) << q << " missing in\n" << r.out;
  EXPECT_NE(r.out.find("long  inextensible: toe_rear -> toe_pulley"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("specs/quail_leg.yaml: ok"), std::string::npos) << r.out;
}

TEST_F(Cli, CheckReportsAnUnknownParentAtItsLineAndColumn) {
  const fs::path spec = tmp_ / "bad.yaml";
  std::ofstream(spec) << "model: bad\n"
                         "planar: true\n"
                         "gravity: [0, -9.81]\n"
                         "parameters:\n"
                         "  l: {value: 0.1}\n"
                         "bodies:\n"
                         "  - name: a\n"
                         "    parent: ground\n"
                         "    joint: {name: q1, type: revolute, at: [0, 0]}\n"
                         "  - name: b\n"
                         "    parent: nowhere\n"  // line 11, 'nowhere' at column 13
                         "    joint: {name: q2, type: revolute, at: [0, l]}\n";
  const Outcome r = sinew("check " + quote(spec.string()));
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find(spec.string() + ":11:13: error: body 'b': parent 'nowhere' not found"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("hint: known bodies: ground, a, b"), std::string::npos) << r.err;
}

TEST_F(Cli, CheckReportsAMissingFile) {
  const std::string path = (tmp_ / "absent.yaml").string();
  const Outcome r = sinew("check " + quote(path));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find(path + ": error: cannot open the spec file"), std::string::npos) << r.err;
}

// ---- compile ------------------------------------------------------------------------------

TEST_F(Cli, CompileIsDeterministicAndMatchesTheCommittedKernels) {
  const fs::path a = tmp_ / "a", b = tmp_ / "b";
  for (const fs::path& dir : {a, b}) {
    const Outcome r = sinew("compile " + std::string(kQuail) + " -o " + quote(dir.string()));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_NE(r.err.find("sinew: wrote " + dir.string() + "/quail_leg/ (17 kernels"),
              std::string::npos)
        << r.err;
  }
  const fs::path committed = fs::path(SINEW_SOURCE_DIR) / "generated" / "quail_leg";
  for (const char* file : {"quail_leg.h", "quail_leg.cpp", "quail_leg.json"}) {
    const std::string first = read_file(a / "quail_leg" / file);
    EXPECT_FALSE(first.empty()) << file;
    EXPECT_TRUE(first == read_file(b / "quail_leg" / file)) << file << " differs between runs";
    EXPECT_TRUE(first == read_file(committed / file))
        << file << " differs from generated/quail_leg/ (regenerate: sinew compile " << kQuail
        << " -o generated)";
  }
}

// --dynamics on adds the dynamics kernels to a static (v1) spec; auto leaves them out there
TEST_F(Cli, CompileDynamicsOnAddsTheDynamicsKernels) {
  const fs::path on = tmp_ / "on", automatic = tmp_ / "auto";
  ASSERT_EQ(sinew("compile " + std::string(kQuail) + " --dynamics on -o " + quote(on.string()))
                .status,
            0);
  ASSERT_EQ(sinew("compile " + std::string(kQuail) + " -o " + quote(automatic.string())).status, 0);
  const std::string with = read_file(on / "quail_leg" / "quail_leg.h");
  const std::string without = read_file(automatic / "quail_leg" / "quail_leg.h");
  for (const char* k : {"quail_leg_mass_matrix(", "quail_leg_bias(", "quail_leg_kinetic_energy("}) {
    EXPECT_NE(with.find(k), std::string::npos) << k;
    EXPECT_EQ(without.find(k), std::string::npos) << k;
  }
  const Outcome bad = sinew("compile " + std::string(kQuail) + " --dynamics maybe -o " +
                            quote(on.string()));
  EXPECT_NE(bad.status, 0);
}

// --kernels emits only the kernels named; a name the model does not have is a located error
// that lists the ones it has
TEST_F(Cli, CompileKernelsEmitsOnlyThoseNamed) {
  const fs::path dir = tmp_ / "some";
  ASSERT_EQ(sinew("compile " + std::string(kQuail) +
                  " --dynamics on --kernels mass_matrix,gravity -o " + quote(dir.string()))
                .status,
            0);
  const std::string h = read_file(dir / "quail_leg" / "quail_leg.h");
  EXPECT_NE(h.find("quail_leg_mass_matrix("), std::string::npos);
  EXPECT_NE(h.find("quail_leg_gravity("), std::string::npos);
  for (const char* k : {"quail_leg_bias(", "quail_leg_potential(", "quail_leg_coriolis_matrix("})
    EXPECT_EQ(h.find(k), std::string::npos) << k;
  const Outcome bad = sinew("compile " + std::string(kQuail) + " --kernels mass_matrix -o " +
                            quote(dir.string()));
  EXPECT_EQ(bad.status, 1);
  EXPECT_NE(bad.err.find("kernel 'mass_matrix'"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("quail_leg.yaml:"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("potential_hessian"), std::string::npos) << bad.err;  // the list
}

// --vector-trig: the source batches its sines and cosines (sincos4) and takes those of sums
// of angles directly (compiler/codegen/angle_sums.h); the header is the same as without it,
// the sidecar too except for the operation counts, which are no higher
TEST_F(Cli, CompileVectorTrigBatchesTheSinesAndCosines) {
  const fs::path plain = tmp_ / "plain", batched = tmp_ / "batched";
  const std::string args = "compile " + std::string(kQuail) + " --dynamics on --kernels " +
                           "mass_matrix,gravity -o ";
  ASSERT_EQ(sinew(args + quote(plain.string())).status, 0);
  ASSERT_EQ(sinew(args + quote(batched.string()) + " --vector-trig").status, 0);
  const std::string a = read_file(plain / "quail_leg" / "quail_leg.cpp"),
                    b = read_file(batched / "quail_leg" / "quail_leg.cpp");
  EXPECT_EQ(a.find("sincos4"), std::string::npos);
  EXPECT_NE(b.find("sincos4(q[0], "), std::string::npos);
  EXPECT_EQ(read_file(plain / "quail_leg" / "quail_leg.h"),
            read_file(batched / "quail_leg" / "quail_leg.h"));
  json ja = json::parse(read_file(plain / "quail_leg" / "quail_leg.json")),
       jb = json::parse(read_file(batched / "quail_leg" / "quail_leg.json"));
  EXPECT_LT(jb["evaluate_all"]["ops"]["total"], ja["evaluate_all"]["ops"]["total"]);
  for (json* j : {&ja, &jb}) {
    (*j).erase("evaluate_all");
    for (json& k : (*j)["kernels"]) {
      for (const char* key : {"ops", "ops_per_call", "ops_prepare"}) k.erase(key);
    }
  }
  EXPECT_EQ(ja, jb);
}

// ---- eval ---------------------------------------------------------------------------------

TEST_F(Cli, EvalPrintsOneJsonDocumentForAVectorKernel) {
  const json jit = eval_json("potential_gradient --q " + std::string(kMeasuredQ));
  ASSERT_TRUE(jit.is_object());
  EXPECT_EQ(jit.size(), 3u) << jit.dump();
  EXPECT_EQ(jit.at("kernel"), "potential_gradient");
  EXPECT_EQ(jit.at("shape"), json::array({4, 1}));
  ASSERT_TRUE(jit.at("value").is_array());
  ASSERT_EQ(jit.at("value").size(), 4u);
  for (const json& x : jit.at("value")) EXPECT_TRUE(x.is_number()) << x;

  const json interpreted =
      eval_json("potential_gradient --interpreted --q " + std::string(kMeasuredQ));
  expect_near_all(flatten(jit.at("value")), flatten(interpreted.at("value")), 1e-12);
  expect_near_all(flatten(jit.at("value")), linked_eval("potential_gradient"), 1e-12);
}

TEST_F(Cli, EvalNamesTheBackendOnStderr) {
  const std::string args = "eval " + std::string(kQuail) + " potential --q " + kMeasuredQ;
  EXPECT_NE(sinew(args).err.find("sinew: quail_leg.potential (generated (jit: "),
            std::string::npos);
  EXPECT_NE(sinew(args + " --interpreted").err.find("(interpreted (GiNaC))"), std::string::npos);
}

TEST_F(Cli, EvalPrintsAMatrixKernelAsRows) {
  const json j = eval_json("potential_hessian --q " + std::string(kMeasuredQ));
  EXPECT_EQ(j.at("shape"), json::array({4, 4}));
  const json& rows = j.at("value");
  ASSERT_EQ(rows.size(), 4u) << j.dump();
  for (const json& row : rows) {
    ASSERT_TRUE(row.is_array());
    EXPECT_EQ(row.size(), 4u);
  }
  for (int r = 0; r < 4; ++r)  // a Hessian
    for (int c = 0; c < 4; ++c)
      EXPECT_NEAR(rows[r][c].get<double>(), rows[c][r].get<double>(), 1e-12);
  const json interpreted =
      eval_json("potential_hessian --interpreted --q " + std::string(kMeasuredQ));
  expect_near_all(flatten(rows), flatten(interpreted.at("value")), 1e-12);
  expect_near_all(flatten(rows), linked_eval("potential_hessian"), 1e-12);
}

// r_d is symbolic in the spec: --set only changes the parameter vector. The toe joint sits at
// height r_d, so the potential (m g = 1 N) rises by exactly the change of r_d, while its
// gradient does not depend on r_d at all; the cable wraps the toe pulley, so its length changes.
TEST_F(Cli, EvalSetOfASymbolicParameterChangesTheResultWithoutRecompiling) {
  const std::string q = " --q " + std::string(kMeasuredQ);
  const double U = eval_json("potential" + q).at("value")[0].get<double>();
  const Outcome r = sinew("eval " + std::string(kQuail) + " potential --set r_d=0.003 --json" + q);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("recompiling"), std::string::npos) << r.err;
  const double U3 = json::parse(r.out).at("value")[0].get<double>();
  EXPECT_NEAR(U3 - U, 0.001, 1e-12);

  const double l = eval_json("cable_lengths" + q).at("value")[0].get<double>();
  const double l3 = eval_json("cable_lengths --set r_d=0.003" + q).at("value")[0].get<double>();
  EXPECT_GT(std::abs(l3 - l), 1e-4) << l << " vs " << l3;
}

TEST_F(Cli, EvalSetOfAFoldedParameterRecompilesAndSaysSo) {
  const std::string q = " --q " + std::string(kMeasuredQ);
  const std::vector<double> g = flatten(eval_json("potential_gradient" + q).at("value"));
  const Outcome r =
      sinew("eval " + std::string(kQuail) + " potential_gradient --set l_p=0.033 --json" + q);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("sinew: recompiling specs/quail_leg.yaml with folded parameter(s) "
                       "l_p=0.033"),
            std::string::npos)
      << r.err;
  const std::vector<double> g33 = flatten(json::parse(r.out).at("value"));
  ASSERT_EQ(g33.size(), 4u);
  EXPECT_GT(std::abs(g33[0] - g[0]), 1e-6) << "dU/dq1 depends on the foot length l_p";
  const json interpreted = eval_json("potential_gradient --interpreted --set l_p=0.033" + q);
  expect_near_all(g33, flatten(interpreted.at("value")), 1e-12);
}

TEST_F(Cli, EvalRejectsAConfigurationOfTheWrongSize) {
  const Outcome r = sinew("eval " + std::string(kQuail) + " potential_gradient --q 1,2,3");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("<command line>: error: --q: kernel 'potential_gradient' of model "
                       "'quail_leg' expects 4 values (q1,q2,q3,q4), got 3"),
            std::string::npos)
      << r.err;
}

TEST_F(Cli, EvalNamesTheKnownKernelsForAnUnknownOne) {
  const Outcome r = sinew("eval " + std::string(kQuail) + " potential_gradiant --q 1,2,3,4");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("error: kernel 'potential_gradiant': model 'quail_leg' has no such kernel"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("known kernels: potential, potential_gradient, potential_hessian,"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("cable_lengths"), std::string::npos) << r.err;
}

TEST_F(Cli, EvalSaysWhichEntryIsNotANumber) {
  const Outcome r = sinew("eval " + std::string(kQuail) + " potential_gradient --q 1,abc,3,4");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("error: --q entry 2: 'abc' is not a finite number"), std::string::npos)
      << r.err;
}

TEST_F(Cli, EvalRequiresAConfiguration) {
  const Outcome r = sinew("eval " + std::string(kQuail) + " potential_gradient");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("error: --q: a configuration is required"), std::string::npos) << r.err;
}

TEST_F(Cli, EvalRejectsAnUnknownSetName) {
  const Outcome r =
      sinew("eval " + std::string(kQuail) + " potential_gradient --q 1,2,3,4 --set zz=1");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("error: parameter 'zz': --set names an unknown parameter"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("known parameters: l_p, l_j, l_c, r_d,"), std::string::npos) << r.err;
}

// An unknown --set name is an error before anything is recompiled (open_session checks the
// names against the spec first).
TEST_F(Cli, EvalDoesNotAnnounceARecompileForAnUnknownSetName) {
  const Outcome r =
      sinew("eval " + std::string(kQuail) + " potential_gradient --q 1,2,3,4 --set zz=1");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.err.find("recompiling"), std::string::npos) << r.err;
}

// Negative first entries: `--q=-0.1,...` is the documented form; CLI11 2.1 also takes
// `--q -0.1,...` (a leading '-' followed by a digit is read as a value, not as an option).
TEST_F(Cli, EvalTakesNegativeNumbersInBothOptionForms) {
  const std::string q = "-0.1,-0.5055,1.1088,-1.4057";
  const json eq = eval_json("potential_gradient --q=" + q);
  const json space = eval_json("potential_gradient --q " + q);
  ASSERT_EQ(eq.at("value").size(), 4u);
  EXPECT_EQ(eq, space);
  EXPECT_NE(eq, eval_json("potential_gradient --q " + std::string(kMeasuredQ)));
}

// ---- reproduce ----------------------------------------------------------------------------

TEST_F(Cli, ReproduceBirdLegWritesTheResultsAsJson) {
  const fs::path file = tmp_ / "b.json";
  const Outcome r = sinew("reproduce bird-leg --json " + quote(file.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("analyses:"), std::string::npos) << r.out;
  json j;
  ASSERT_NO_THROW(j = json::parse(read_file(file)));
  EXPECT_TRUE(j.at("l_meas").is_number());
  EXPECT_EQ(j.at("qe").size(), 4u);
  EXPECT_TRUE(j.at("Fe").is_number());
  EXPECT_TRUE(j.at("fig6").is_array());
  EXPECT_TRUE(j.at("K_min").is_number());
  EXPECT_EQ(j.at("minors_K20000").size(), 4u);
  for (const char* k : {"Rc", "Rd", "qe"}) EXPECT_TRUE(j.at("sec3").contains(k)) << k;
  for (const char* k : {"qe", "F", "K_min_identical"}) EXPECT_TRUE(j.at("sec4").contains(k)) << k;
  for (const char* side : {"plus", "minus"})
    for (const char* k : {"cases", "positive_definite"})
      EXPECT_TRUE(j.at("sec5").at(side).contains(k)) << side << "." << k;
}

TEST_F(Cli, ReproduceBirdLegWritesTablesAndFigureDataWithoutPlots) {
  const fs::path dir = tmp_ / "out";
  const Outcome r = sinew("reproduce bird-leg --no-plots --out " + quote(dir.string()));
  ASSERT_EQ(r.status, 0) << r.err;
  int csv = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (ext == ".csv") {
      ++csv;
      EXPECT_GT(fs::file_size(e.path()), 0u) << e.path();
    }
    EXPECT_NE(ext, ".png") << "--no-plots drew " << e.path();
    EXPECT_NE(ext, ".pdf") << "--no-plots drew " << e.path();
  }
  EXPECT_GE(csv, 1);
  json figures;
  ASSERT_NO_THROW(figures = json::parse(read_file(dir / "figures.json")));
  EXPECT_TRUE(figures.contains("figures"));
}

}  // namespace
