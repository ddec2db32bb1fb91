// sinew::open_model and the self-describing ABI: a linked model is used only when it comes
// from the very spec text given (spec hash); an edited spec is recompiled with a message
// (or refused) and its kernels give the new value; the description read back from the ABI
// names what the kernels' rows and columns are.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/diagnostics.h"
#include "compiler/open_model.h"
#include "generated/registry.h"
#include "runtime/analysis/static_model.h"
#include "runtime/dynamics/dynamic_model.h"
#include "runtime/spec_hash.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

std::string spec(const std::string& name) {
  return std::string(SINEW_SOURCE_DIR) + "/specs/" + name + ".yaml";
}

std::string read(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

OpenOptions linked_options() {
  OpenOptions o;
  o.linked = linked_model;
  o.cache_dir = SINEW_TEST_CACHE_DIR;
  return o;
}

// joint_positions[body][axis] at q = 0 and the default parameters
double joint_position(const KernelModel& m, int body, int axis) {
  const int k = m.require("joint_positions");
  std::vector<double> q(static_cast<size_t>(m.nq()), 0.0), out(m.shape(k).size());
  m.eval(k, q.data(), nullptr, m.p_defaults().data(), out.data());
  return out[static_cast<size_t>(body * m.shape(k).cols + axis)];
}

// A copy of specs/quail_leg.yaml with the foot length l_p = 0.0329 m made 0.0330 m.
class OpenModelEdited : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinew-open-model-" + std::to_string(getpid()));
    fs::create_directories(dir_);
    std::string text = read(spec("quail_leg"));
    const std::string from = "l_p: {value: 0.0329,";
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), "l_p: {value: 0.0330,");
    path_ = (dir_ / "quail_leg.yaml").string();
    std::ofstream(path_, std::ios::binary) << text;
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string path_;
};

TEST(OpenModel, UnchangedSpecOpensTheLinkedKernels) {
  const auto m = open_model(spec("quail_leg"), linked_options());
  EXPECT_EQ(m->backend(), "generated (linked)");
  EXPECT_EQ(m->description().spec_hash, spec_hash(read(spec("quail_leg"))));
  EXPECT_EQ(m->description().abi_version, SINEW_ABI_VERSION);
}

TEST_F(OpenModelEdited, IsRecompiledWithAMessageAndGivesTheNewValue) {
  std::ostringstream messages;
  OpenOptions o = linked_options();
  o.messages = &messages;
  o.compile.build.kernels = {"joint_positions"};  // the one this test reads: a short compile
  const auto edited = open_model(path_, o);
  const auto linked = open_model(spec("quail_leg"), linked_options());
  EXPECT_NE(edited->backend(), "generated (linked)");
  EXPECT_NE(messages.str().find("generated from another version of " + path_), std::string::npos)
      << messages.str();
  // tibia origin (row 1) y = r_d + l_p at q = 0
  EXPECT_NEAR(joint_position(*linked, 1, 1), 0.002 + 0.0329, 1e-15);
  EXPECT_NEAR(joint_position(*edited, 1, 1), 0.002 + 0.0330, 1e-15);
  EXPECT_EQ(edited->description().spec_hash, spec_hash(read(path_)));
}

TEST_F(OpenModelEdited, IsRefusedWhenAsked) {
  OpenOptions o = linked_options();
  o.stale = OpenOptions::Stale::Refuse;
  try {
    open_model(path_, o);
    FAIL() << "a stale linked model was used";
  } catch (const UserError& e) {
    EXPECT_NE(std::string(e.what()).find("regenerate"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
  }
}

// A spec compiled before opens from the JIT cache without deriving (jit_cached says "spec
// unchanged"; a compile that finds its shared object says only "cached: yes"); an edited
// spec, or a record that names a missing file, derives again and gives the spec's value.
TEST_F(OpenModelEdited, ASpecCompiledBeforeOpensFromTheCacheWithoutDeriving) {
  OpenOptions o;
  o.cache_dir = (dir_ / "cache").string();
  o.verbose = true;
  o.compile.build.kernels = {"joint_positions"};
  auto open = [&](std::string* err) {
    ::testing::internal::CaptureStderr();
    auto m = open_model(path_, o);
    *err = ::testing::internal::GetCapturedStderr();
    return m;
  };
  std::string err;
  const auto first = open(&err);
  EXPECT_EQ(err, "compiling quail_leg kernels (cached: no)\n");
  const auto second = open(&err);
  EXPECT_EQ(err, "compiling quail_leg kernels (cached: yes, spec unchanged)\n");
  EXPECT_EQ(second->backend(), first->backend());
  EXPECT_NEAR(joint_position(*second, 1, 1), 0.002 + 0.0330, 1e-15);

  std::string text = read(path_);
  text.replace(text.find("l_p: {value: 0.0330,"), 20, "l_p: {value: 0.0331,");
  std::ofstream(path_, std::ios::binary) << text;
  const auto edited = open(&err);
  EXPECT_EQ(err, "compiling quail_leg kernels (cached: no)\n");
  EXPECT_NEAR(joint_position(*edited, 1, 1), 0.002 + 0.0331, 1e-15);

  for (const auto& record : fs::directory_iterator(dir_ / "cache" / "by-spec"))
    std::ofstream(record.path()) << "no-such-dir/libquail_leg.so\n";
  const auto rederived = open(&err);
  EXPECT_EQ(err, "compiling quail_leg kernels (cached: yes)\n");  // derived, object found
  EXPECT_NEAR(joint_position(*rederived, 1, 1), 0.002 + 0.0331, 1e-15);
}

TEST(OpenModel, SharedObjectOfAnotherSpecIsRefused) {
  // the JIT cache's object of the spec (compiled, or found, by open_model without linking)
  OpenOptions o;
  o.cache_dir = SINEW_TEST_CACHE_DIR;
  o.compile.build.kernels = {"potential"};  // a small compile
  const auto m = open_model(spec("quail_leg"), o);
  const std::string b = m->backend();
  const std::string so = b.substr(b.find(": ") + 2, b.size() - b.find(": ") - 3);
  EXPECT_NO_THROW(open_model_library(so, "", m->description().spec_hash));
  EXPECT_THROW(open_model_library(so, "", "0123456789abcdef"), std::runtime_error);
}

// The names the analyses use come from the ABI and agree with the kernels' own rows.
TEST(OpenModel, DescriptionNamesRowsOfTheKernels) {
  const auto biped = open_model(spec("four_bar_biped"), linked_options());
  const ModelDescription& d = biped->description();
  auto rows = [&](const char* kernel) {
    return biped->description().kernels[static_cast<size_t>(biped->require(kernel))].row_names;
  };
  EXPECT_EQ(d.loop_row_names, rows("constraints"));
  EXPECT_EQ(d.contact_names, rows("contact_positions"));
  EXPECT_FALSE(d.loop_row_names.empty());
  EXPECT_EQ(d.actuator_names,
            d.kernels[static_cast<size_t>(biped->require("actuation_matrix"))].col_names);
  const DynamicModelInfo di = dynamic_model_info(*biped);
  EXPECT_EQ(di.constraint_names, d.loop_row_names);
  EXPECT_EQ(di.contact_dim, 2);
  // what each kernel reads
  EXPECT_TRUE(d.kernels[static_cast<size_t>(biped->require("bias"))].reads & SINEW_READS_QD);
  EXPECT_FALSE(d.kernels[static_cast<size_t>(biped->require("mass_matrix"))].reads &
               SINEW_READS_QD);
  EXPECT_EQ(d.kernels[static_cast<size_t>(biped->require("mass_matrix"))].unit, "");

  const auto leg = open_model(spec("quail_leg"), linked_options());
  const StaticModelInfo si = static_model_info(*leg);
  ASSERT_EQ(si.cable_names, std::vector<std::string>{"long"});
  EXPECT_TRUE(si.inextensible[0]);
  ASSERT_EQ(si.cable_params.size(), 1u);
  EXPECT_EQ(leg->p_names()[static_cast<size_t>(si.cable_params[0])], "F_long");
  ASSERT_TRUE(si.support_x.has_value());
  EXPECT_EQ((*si.support_x)[0], -0.02);
  EXPECT_EQ((*si.support_x)[1], 0.04);
  EXPECT_EQ(leg->description().kernels[static_cast<size_t>(leg->require("potential"))].unit,
            "J");
  EXPECT_EQ(leg->description().q_units, std::vector<std::string>(4, "rad"));
}

}  // namespace
}  // namespace sinew
