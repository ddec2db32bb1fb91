// The recursive derivation (compiler/model/recursive_dynamics.h: CRBA, RNEA, C = 1/2 dh/dqd
// through Let temporaries) against the Lagrangian one (derive_dynamics.cpp), which shares
// no code with it beyond the joint transforms: M, G, h, T and C at random states, on planar
// and spatial trees with every joint type (revolute about +-z and with offsets, prismatic,
// fixed, planar floating, free), a spring, and the 13-coordinate biped. Also what the
// recursion buys: fewer operations than the Lagrangian kernels.
//
// Let itself: differentiation through temporaries against GiNaC's diff of the expanded
// expression, and the sharing of equal definitions.
#include <gtest/gtest.h>

#include <Eigen/Dense>

#include "compiler/codegen/codegen.h"
#include "compiler/codegen/jit.h"
#include "compiler/codegen/lower.h"
#include "compiler/codegen/schedule.h"
#include "compiler/model/let.h"
#include "test_dynamics_models.h"

namespace sinew::testing {
namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Vecd = std::vector<double>;

KernelSet kernels(const Mechanism& mech, DynamicsFormulation f) {
  BuildOptions opt;
  opt.dynamics = DynamicsMode::On;
  opt.formulation = f;
  return derive_kernels(build_model(mech, opt));
}

std::shared_ptr<KernelModel> jit(const KernelSet& ks) {
  JitOptions jo;
  jo.cache_dir = std::string(SINEW_TEST_CACHE_DIR) + "/jit";
  jo.extra_flags = {"-O0"};
  return jit_compile(ks, jo);
}

Mat eval(const KernelModel& m, const std::string& k, const Vecd& q, const Vecd& qd) {
  const int id = m.require(k);
  Mat out(m.shape(id).rows, m.shape(id).cols);
  m.eval(id, q.data(), qd.data(), nullptr, out.data());
  return out;
}

int ops_of(const KernelSet& ks, const std::string& name) {
  for (size_t k = 0; k < ks.kernels.size(); ++k)
    if (ks.kernels[k].name == name) {
      const codegen::Program p = codegen::lower(ks, {static_cast<int>(k)});
      return codegen::count_ops(codegen::schedule(p)).total();
    }
  ADD_FAILURE() << "no kernel " << name;
  return 0;
}

const char* const kCompared[] = {"mass_matrix", "gravity", "bias", "kinetic_energy",
                                 "coriolis_matrix"};

// returns the (recursive, Lagrangian) op counts of mass_matrix + bias
std::pair<int, int> compare(const TestModel& t, unsigned seed, int states = 20) {
  const Mechanism mech = to_mechanism(t);
  const KernelSet rec = kernels(mech, DynamicsFormulation::Recursive);
  const KernelSet lag = kernels(mech, DynamicsFormulation::Lagrangian);
  EXPECT_FALSE(rec.temporaries.empty()) << t.name;
  EXPECT_TRUE(lag.temporaries.empty()) << t.name;
  const auto r = jit(rec), l = jit(lag);
  std::mt19937 rng(seed);
  const size_t n = mech.coords.size();
  for (int s = 0; s < states; ++s) {
    Vecd q(n), qd(n);
    for (size_t i = 0; i < n; ++i) {
      q[i] = uniform(rng, -1.5, 1.5);
      qd[i] = uniform(rng, -2, 2);
    }
    for (const char* k : kCompared) {
      const Mat a = eval(*r, k, q, qd), b = eval(*l, k, q, qd);
      const double scale = 1 + b.cwiseAbs().maxCoeff();
      EXPECT_LE((a - b).cwiseAbs().maxCoeff(), 1e-12 * scale)
          << t.name << " " << k << " state " << s << "\n"
          << a << "\nvs\n"
          << b;
    }
  }
  return {ops_of(rec, "mass_matrix") + ops_of(rec, "bias"),
          ops_of(lag, "mass_matrix") + ops_of(lag, "bias")};
}

// revolute about -z with an offset, prismatic along a slanted axis, a fixed body
TestModel planar_mixed(std::mt19937& rng) {
  TestModel t;
  t.name = "planar_mixed";
  t.bodies.push_back(planar_link(rng, "r1", 0, {0.1, 0.2, 0}));
  t.bodies.push_back(planar_link(rng, "s2", 1, {0.0, 0.4, 0}));
  t.bodies.back().type = JointType::Prismatic;
  t.bodies.back().axis = unit({0.6, 0.8, 0});
  t.bodies.back().offset = 0.1;
  t.bodies.push_back(planar_link(rng, "r3", 2, {0.05, 0.3, 0}));
  t.bodies.back().axis = {0, 0, -1};
  t.bodies.back().offset = -0.7;
  t.bodies.push_back(planar_link(rng, "w4", 3, {0.2, 0.1, 0}));
  t.bodies.back().type = JointType::Fixed;
  t.bodies.back().offset = 0.5;
  t.bodies.push_back(planar_link(rng, "r5", 4, {0.0, 0.2, 0}));
  t.bodies.push_back(planar_link(rng, "r6", 1, {-0.1, 0.3, 0}));  // a branch
  return t;
}

TEST(DynamicsRecursive, PlanarChainMatchesLagrangian) {
  std::mt19937 rng(1);
  const auto [rec, lag] = compare(planar_chain(rng, 6), 11);
  std::printf("planar chain (6): ops M + h recursive %d, Lagrangian %d\n", rec, lag);
  EXPECT_LT(rec, lag);
}

TEST(DynamicsRecursive, PlanarMixedJointsMatchLagrangian) {
  std::mt19937 rng(2);
  compare(planar_mixed(rng), 12);
}

// Trees of depth 4 and more get M and G in world-aligned frames (rigid_body_tree.cpp):
// the same checks on deep trees with every planar joint type.
TEST(DynamicsRecursive, DeepPlanarTreesInWorldAlignedFramesMatchLagrangian) {
  std::mt19937 rng(21);
  compare(planar_chain(rng, 8), 31);
  TestModel mixed = planar_mixed(rng);
  for (int i = 0; i < 3; ++i)  // r5 is 5 deep: three more links make it 8
    mixed.bodies.push_back(
        planar_link(rng, "d" + std::to_string(i), i == 0 ? 5 : 6 + i, {0.02, 0.3, 0}));
  mixed.name = "planar_mixed_deep";
  compare(mixed, 32);
  compare(planar_floating_chain(rng, 7), 33);
}

TEST(DynamicsRecursive, PlanarFloatingWithSpringMatchesLagrangian) {
  std::mt19937 rng(3);
  TestModel t = planar_floating_chain(rng, 3);
  Spring s;
  s.name = "s";
  s.from = point_ref(1, {0.05, 0.1, 0}, 2);
  s.to = point_ref(3, {-0.02, 0.2, 0}, 2);
  s.stiffness = 40;
  s.rest_length = 0.3;
  t.springs.push_back(s);
  compare(t, 13);
}

TEST(DynamicsRecursive, SpatialTreeMatchesLagrangian) {
  std::mt19937 rng(4);
  compare(spatial_tree(rng), 14);
}

TEST(DynamicsRecursive, SpatialFloatingMatchesLagrangian) {
  std::mt19937 rng(5);
  compare(spatial_floating_tree(rng), 15);
}

TEST(DynamicsRecursive, ThirteenCoordinatesMatchLagrangian) {
  std::mt19937 rng(27);
  const auto [rec, lag] = compare(planar_biped(rng), 16, 5);
  std::printf("planar biped (13): ops M + h recursive %d, Lagrangian %d\n", rec, lag);
  EXPECT_LT(2 * rec, lag);
}

// ---- Let ------------------------------------------------------------------------------------

// The progress hook of `sinew compile --progress` (docs/limits.md): derive_kernels names each
// kernel it keeps, once, in the order of the KernelSet, as soon as its value is there.
TEST(DynamicsRecursive, DeriveReportsEachKernelInOrder) {
  std::mt19937 rng(7);
  const Mechanism mech = to_mechanism(planar_chain(rng, 3));
  BuildOptions opt;
  opt.dynamics = DynamicsMode::On;
  std::vector<std::string> seen;
  const KernelSet ks =
      derive_kernels(build_model(mech, opt), [&](const std::string& k) { seen.push_back(k); });
  ASSERT_EQ(seen.size(), ks.kernels.size());
  for (size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], ks.kernels[i].name);
  // with --kernels only the kept ones are reported
  opt.kernels = {"gravity", "mass_matrix"};
  seen.clear();
  derive_kernels(build_model(mech, opt), [&](const std::string& k) { seen.push_back(k); });
  EXPECT_EQ(seen, (std::vector<std::string>{"mass_matrix", "gravity"}));
}

TEST(Let, DifferentiatesThroughTemporaries) {
  KernelSet ks;
  GiNaC::symbol x("x"), y("y");
  Let let(ks);
  const GiNaC::ex a = let(GiNaC::sin(x) * y + x * x);  // a temporary
  const GiNaC::ex b = let(a * a + GiNaC::cos(a) * x);  // refers to a
  const GiNaC::ex c = let(b * y - a);
  ASSERT_EQ(ks.temporaries.size(), 3u);
  // the same expression written out, for GiNaC's own diff
  const GiNaC::ex ea = GiNaC::sin(x) * y + x * x;
  const GiNaC::ex eb = ea * ea + GiNaC::cos(ea) * x;
  const GiNaC::ex ec = eb * y - ea;
  GiNaC::exmap values{{x, GiNaC::numeric(7, 10)}, {y, GiNaC::numeric(-13, 10)}};
  auto value = [&](const GiNaC::ex& e) {
    GiNaC::exmap v = values;
    for (const auto& [t, def] : ks.temporaries) v[t] = def.subs(v);
    return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(v))).to_double();
  };
  for (const GiNaC::symbol& s : {x, y}) {
    const GiNaC::ex d = let.diff(c, s);
    const double want =
        GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(ec.diff(s).subs(values))).to_double();
    EXPECT_NEAR(value(d), want, 1e-12 * (1 + std::fabs(want)));
  }
  // the derivative temporaries are memoised: a second diff adds nothing
  const size_t before = ks.temporaries.size();
  let.diff(c, x);
  EXPECT_EQ(ks.temporaries.size(), before);
}

TEST(Let, SharesEqualAndOppositeDefinitions) {
  KernelSet ks;
  GiNaC::symbol x("x"), y("y");
  Let let(ks);
  const GiNaC::ex a = let(x * y + 1);
  EXPECT_TRUE(let(x * y + 1).is_equal(a));
  EXPECT_TRUE(let(-x * y - 1).is_equal(-a));
  EXPECT_TRUE(let(x).is_equal(x));  // trivial: no temporary
  EXPECT_TRUE(let(3 * y).is_equal(3 * y));
  EXPECT_EQ(ks.temporaries.size(), 1u);
}

// a - x*y*sin(x) with a holding x*y*sin(x): GiNaC cannot cancel it, lowering does
TEST(Let, LoweringCancelsATemporaryAgainstItsValue) {
  KernelSet ks;
  ks.model = "m";
  GiNaC::symbol x("x"), y("y");
  ks.in.q = {x, y};
  ks.in.q_names = {"x", "y"};
  Let let(ks);
  const GiNaC::ex a = let(x * y * GiNaC::sin(x));
  GiNaC::matrix v(1, 1);
  v(0, 0) = a - x * y * GiNaC::sin(x) + y;
  ks.kernels.push_back({"k", "test", "", v, {}, {}, false});
  const codegen::Function f = codegen::schedule(codegen::lower(ks, {0}));
  EXPECT_EQ(codegen::count_ops(f).total(), 0);  // just y
}

}  // namespace
}  // namespace sinew::testing
