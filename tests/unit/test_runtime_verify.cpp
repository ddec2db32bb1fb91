// sinew verify (runtime/verify/verify.h): every committed spec's linked kernels pass every
// check at a few random states within the joint ranges, against the interpreted GiNaC path
// too; a kernel with one sign flipped is caught, by the reference and by the differences
// or identities; the GoogleTest helper (runtime/verify/testing.h) and the CLI command.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compiler/codegen/interpret.h"
#include "compiler/pipeline.h"
#include "compiler/verify_options.h"
#include "generated/registry.h"
#include "runtime/verify/testing.h"

namespace sinew {
namespace {

const std::string kRoot = SINEW_SOURCE_DIR;

std::vector<std::string> committed_specs() {
  std::vector<std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(kRoot + "/specs"))
    if (e.path().extension() == ".yaml") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// One entry of one kernel with its sign flipped: the corrupted kernel a user could ship.
class FlippedModel : public ForwardingKernelModel {
 public:
  FlippedModel(const KernelModel& m, int kernel, int entry)
      : ForwardingKernelModel(m), k_(kernel), e_(entry) {}
  void eval(int k, const double* q, const double* qd, const double* p, double* out) const override {
    inner().eval(k, q, qd, p, out);
    if (k == k_) out[e_] = -out[e_];
  }
  std::string backend() const override { return "corrupted"; }

 private:
  int k_, e_;
};

const VerifyRow* row(const VerifyReport& r, const std::string& kernel, const std::string& check) {
  for (const VerifyRow& x : r.rows)
    if (x.kernel == kernel && x.check == check) return &x;
  return nullptr;
}

TEST(RuntimeVerify, EveryCommittedSpecPassesAgainstTheInterpretedPathAndItsIdentities) {
  const std::vector<std::string> specs = committed_specs();
  ASSERT_GE(specs.size(), 10u);
  for (const std::string& spec : specs) {
    const CompiledSpec c = compile_spec(spec);
    const sinew_model_info* info = linked_model(c.kernels.model);
    ASSERT_NE(info, nullptr) << spec;
    const FunctionTableModel linked(info, "generated (linked)");
    const InterpretedModel interpreted(c.kernels);
    VerifyOptions o;
    o.states = 2;
    o.seed = 7;
    o.reference = &interpreted;
    set_verify_ranges(*c.mech, linked.nq(), o);
    const VerifyReport r = verify_model(linked, o);
    EXPECT_TRUE(r.ok()) << spec << "\n" << r.table();
    // every kernel is compared with the interpreted path at both states
    for (int k = 0; k < linked.nkernels(); ++k) {
      const VerifyRow* ref = row(r, linked.kernel_name(k), "reference");
      ASSERT_NE(ref, nullptr) << spec << " " << linked.kernel_name(k);
    }
  }
}

TEST(RuntimeVerify, AFlippedSignIsCaught) {
  const sinew_model_info* info = linked_model("quail_leg");
  ASSERT_NE(info, nullptr);
  const FunctionTableModel linked(info, "generated (linked)");
  const CompiledSpec c = compile_spec(kRoot + "/specs/quail_leg.yaml");
  const InterpretedModel interpreted(c.kernels);
  VerifyOptions o;
  o.states = 3;
  set_verify_ranges(*c.mech, linked.nq(), o);
  EXPECT_TRUE(sinew::testing::KernelsVerify(linked, o));  // the helper passes the real one

  // potential_gradient[1] with its sign flipped: the differences of potential catch it
  const FlippedModel bad(linked, linked.require("potential_gradient"), 1);
  const VerifyReport r = verify_model(bad, o);
  EXPECT_FALSE(r.ok());
  const VerifyRow* d = row(r, "potential_gradient", "d/dq potential");
  ASSERT_NE(d, nullptr);
  EXPECT_FALSE(d->pass()) << r.table();
  EXPECT_FALSE(sinew::testing::KernelsVerify(bad, o));
  // and the interpreted path catches it
  o.reference = &interpreted;
  const VerifyReport with_ref = verify_model(bad, o);
  const VerifyRow* ref = row(with_ref, "potential_gradient", "reference");
  ASSERT_NE(ref, nullptr);
  EXPECT_FALSE(ref->pass());
  EXPECT_GT(ref->max_error, 1e-3);

  // an off-diagonal entry of the Hessian: symmetry catches it without any reference
  o.reference = nullptr;
  const FlippedModel asym(linked, linked.require("potential_hessian"), 1);
  const VerifyReport s = verify_model(asym, o);
  const VerifyRow* sym = row(s, "potential_hessian", "symmetric");
  ASSERT_NE(sym, nullptr);
  EXPECT_FALSE(sym->pass()) << s.table();
}

TEST(RuntimeVerify, DynamicsIdentitiesCatchAFlippedMassMatrixEntry) {
  // a spec with dynamics kernels (mass matrix, bias, Coriolis): every identity runs
  const std::string spec = kRoot + "/specs/four_bar_biped.yaml";
  const CompiledSpec c = compile_spec(spec);
  const FunctionTableModel linked(linked_model(c.kernels.model), "generated (linked)");
  VerifyOptions o;
  o.states = 2;
  set_verify_ranges(*c.mech, linked.nq(), o);
  const VerifyReport good = verify_model(linked, o);
  EXPECT_TRUE(good.ok()) << good.table();
  for (const auto& [kernel, check] : std::vector<std::pair<std::string, std::string>>{
           {"mass_matrix", "symmetric"},
           {"mass_matrix", "positive semi-definite"},
           {"kinetic_energy", "= 1/2 qd'M qd"},
           {"bias", "h(q, 0) = potential_gradient"},
           {"coriolis_matrix", "C qd = h(q, qd) - h(q, 0)"},
           {"coriolis_matrix", "Mdot - 2C skew"},
           {"coriolis_matrix", "Christoffel symbols of M"},
           {"constraint_jacobian", "d/dq constraints"},
           {"constraint_bias", "= d(constraint_jacobian)/dt qd"}}) {
    const VerifyRow* x = row(good, kernel, check);
    ASSERT_NE(x, nullptr) << kernel << " " << check << "\n" << good.table();
    EXPECT_EQ(x->states, 2) << kernel << " " << check;
  }
  // the diagonal entry M[0][0] flipped: M is no longer positive semi-definite, T disagrees
  const FlippedModel bad(linked, linked.require("mass_matrix"), 0);
  const VerifyReport r = verify_model(bad, o);
  EXPECT_FALSE(row(r, "mass_matrix", "positive semi-definite")->pass()) << r.table();
  EXPECT_FALSE(row(r, "kinetic_energy", "= 1/2 qd'M qd")->pass()) << r.table();
}

TEST(RuntimeVerify, CliPrintsTheTableAndJsonAndExitsZeroOnAGoodSpec) {
  const std::string out = std::string(SINEW_BINARY_DIR) + "/verify-cli";
  const std::string cmd = std::string(SINEW_SINEW_EXE) + " verify " + kRoot +
                          "/tests/specs/finger.yaml --states 3 --seed 2 --json > " + out +
                          ".json 2> " + out + ".err";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  std::ifstream in(out + ".json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("model"), "finger");
  EXPECT_EQ(j.at("states"), 3);
  EXPECT_TRUE(j.at("ok").get<bool>());
  bool has_reference = false, has_difference = false;
  for (const auto& r : j.at("rows")) {
    has_reference |= r.at("check") == "reference";
    has_difference |= r.at("check") == "d/dq potential";
  }
  EXPECT_TRUE(has_reference);
  EXPECT_TRUE(has_difference);
}

}  // namespace
}  // namespace sinew
