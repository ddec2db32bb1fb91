// The kernel table (compiler/model/kernel_table.h): a request derives the closure of what
// it needs and nothing else (counted through the DeriveContext's record of the intermediates
// it computed), a kernel derived alone has the value it has in the full set, and every entry
// reaches the ABI description of a compiled model that has it.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "compiler/codegen/codegen.h"
#include "compiler/codegen/interpret.h"
#include "compiler/mechanism/resolve.h"
#include "compiler/model/derive.h"
#include "compiler/model/kernel_table.h"
#include "generated/registry.h"
#include "runtime/kernel_model.h"
#include "test_dynamics_models.h"

namespace sinew {
namespace {

using namespace sinew::testing;

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}

// the looped floating chain of test_dynamics_models.h (seed 31)
Mechanism looped_chain() {
  std::mt19937 rng(31);
  return to_mechanism(planar_looped_chain(rng));
}

struct Derived {
  KernelSet ks;
  std::vector<std::string> intermediates;
};

Derived derive(const Mechanism& mech, std::vector<std::string> request, bool nlp = false) {
  BuildOptions opt;
  opt.dynamics = DynamicsMode::On;
  opt.nlp_derivatives = nlp;
  opt.kernels = std::move(request);
  Derived d;
  d.ks = derive_kernels(build_model(mech, opt), {}, &d.intermediates);
  return d;
}

TEST(KernelTable, ARequestDerivesOnlyTheClosureOfWhatItNeeds) {
  const Mechanism mech = looped_chain();
  const Derived gravity = derive(mech, {"gravity"});
  ASSERT_EQ(gravity.ks.kernels.size(), 1u);
  EXPECT_EQ(
      gravity.intermediates,
      (std::vector<std::string>{"recursive_gravity", "composite_inertias", "rigid_body_tree"}))
      << "gravity alone must not run the CRBA (crba) or the RNEA (rnea)";
  const Derived mass = derive(mech, {"mass_matrix"});
  EXPECT_TRUE(contains(mass.intermediates, "crba"));
  EXPECT_FALSE(contains(mass.intermediates, "rnea")) << joined(mass.intermediates);
  EXPECT_FALSE(contains(mass.intermediates, "recursive_gravity")) << joined(mass.intermediates);
  const Derived coriolis = derive(mech, {"coriolis_matrix"});
  EXPECT_EQ(coriolis.intermediates,
            (std::vector<std::string>{"recursive_coriolis", "rnea", "rigid_body_tree"}));
  // the static kernels need no dynamics at all, and the joint positions nothing shared
  EXPECT_EQ(derive(mech, {"potential_gradient"}).intermediates,
            std::vector<std::string>{"potential_gradient"});
  EXPECT_TRUE(derive(mech, {"joint_positions"}).intermediates.empty());
  // the closure is what the entries declare: every intermediate computed is in it
  for (const std::vector<std::string>& request :
       {std::vector<std::string>{"gravity"}, {"mass_matrix"}, {"coriolis_matrix"}}) {
    BuildOptions opt;
    opt.dynamics = DynamicsMode::On;
    const SymbolicModel m = build_model(mech, opt);
    const std::vector<std::string> closure = needs_closure(requested_entries(m, request));
    for (const std::string& i : derive(mech, request).intermediates)
      EXPECT_TRUE(contains(closure, i)) << i << " outside the closure of " << request[0];
  }
}

// Each kernel derived alone equals the same kernel of the full set (interpreted, at a
// random state): the closure leaves nothing out that a kernel's value depends on.
TEST(KernelTable, AKernelDerivedAloneEqualsItsValueInTheFullSet) {
  const Mechanism mech = looped_chain();
  const Derived all = derive(mech, {});
  const InterpretedModel full(all.ks);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const size_t n = mech.coords.size();
  std::vector<double> q(n), qd(n);
  for (size_t i = 0; i < n; ++i) q[i] = u(rng), qd[i] = u(rng);
  const std::vector<double> p(all.ks.in.p.size(), 0.5);
  for (const char* name : {"gravity", "mass_matrix", "bias", "coriolis_matrix", "com_bias",
                           "constraint_bias", "static_residual_jacobian"}) {
    const InterpretedModel alone(derive(mech, {name}).ks);
    ASSERT_EQ(alone.nkernels(), 1) << name;
    const int k = full.find(name);
    ASSERT_GE(k, 0) << name;
    const KernelShape s = full.shape(k);
    std::vector<double> a(s.size()), b(s.size());
    full.eval(k, q.data(), qd.data(), p.data(), a.data());
    alone.eval(0, q.data(), qd.data(), p.data(), b.data());
    for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-12) << name << "[" << i << "]";
  }
}

// The runtime learns each kernel's name from the ABI: every table entry that a linked model
// has (its spec's SymbolicModel decides, without deriving) is in that model's ABI table, in
// table order; the NLP derivatives and the wrap angles of a cable that may leave its pulley,
// which no committed spec has, are checked in the emitted ABI tables of the looped chain and
// of tests/specs/finger.yaml. Together they cover the whole table.
TEST(KernelTable, EveryEntryIsInTheAbiOfAModelCompiledWithIt) {
  std::set<std::string> covered;
  for (const std::string& name : linked_model_names()) {
    const Mechanism mech =
        load_mechanism(std::string(SINEW_SOURCE_DIR) + "/specs/" + name + ".yaml");
    std::vector<std::string> expected;
    for (const KernelEntry* e : requested_entries(build_model(mech), {}))
      expected.push_back(e->name);
    std::vector<std::string> abi;
    for (const KernelDescription& k : read_description(*linked_model(name)).kernels)
      abi.push_back(k.name);
    EXPECT_EQ(abi, expected) << name << ": regenerate generated/ (docs/build.md)";
    covered.insert(abi.begin(), abi.end());
  }
  // a cable that may leave its pulley (cable_wrap_angles) is in no committed spec either
  const Mechanism finger =
      load_mechanism(std::string(SINEW_SOURCE_DIR) + "/tests/specs/finger.yaml");
  for (const KernelSet& ks :
       {derive(looped_chain(), {}, true).ks, derive_kernels(build_model(finger))}) {
    const std::string source = emit_model(ks).source;
    for (const Kernel& k : ks.kernels) {
      EXPECT_NE(source.find("{\"" + k.name + "\", "), std::string::npos)
          << ks.model << ": " << k.name;
      covered.insert(k.name);
    }
  }
  std::vector<std::string> missing;
  for (const KernelEntry& e : kernel_table())
    if (!covered.count(e.name)) missing.push_back(e.name);
  EXPECT_TRUE(missing.empty()) << "entries no test model has: " << joined(missing);
}

}  // namespace
}  // namespace sinew
