// Checked evaluation (runtime/checked_eval.h): numerical domain errors reported with the
// kernel, the entry, the element and the configuration. A kernel returning NaN, a cable
// whose geometry is infeasible (the generated quail leg with its toe pulley grown over the
// ankle pulley, and an attachment inside a pulley through the interpreted backend), a mass
// matrix that is not positive definite, and singular and unreachable loop closures.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "compiler/codegen/interpret.h"
#include "compiler/mechanism/resolve.h"
#include "compiler/model/derive.h"
#include "generated/registry.h"
#include "runtime/checked_eval.h"
#include "tests/support/toy_dynamics.h"

namespace sinew {
namespace {

using Eigen::VectorXd;

VectorXd vec(std::initializer_list<double> v) {
  VectorXd x(static_cast<int>(v.size()));
  int i = 0;
  for (double d : v) x[i++] = d;
  return x;
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

// ---- a kernel table with a kernel that is NaN for q1 > 1 ------------------------------------
void sqrt_kernel(const double* q, const double*, const double* p, double* out) {
  out[0] = q[0] + q[1];
  out[1] = std::sqrt(1 - q[0]) * p[0];  // NaN for q1 > 1
}
void inf_kernel(const double* q, const double*, const double*, double* out) {
  out[0] = 1 / q[1];  // +Inf at q2 = 0
}
const char* const kQ[] = {"q1", "q2"};
const char* const kP[] = {"k"};
const double kPDefault[] = {2.0};
const sinew_kernel_info kKernels[] = {
    {"lengths", 2, 1, sqrt_kernel, "two lengths, m", "m", nullptr, nullptr, SINEW_READS_P},
    {"inverse", 1, 1, inf_kernel, "1/q2", "", nullptr, nullptr, 0}};
sinew_model_info toy_table() {
  sinew_model_info m{};  // a hand-written table: every count not set here is 0
  m.abi_version = SINEW_ABI_VERSION;
  m.name = "toy_nan";
  m.dim = 2;
  m.nq = 2;
  m.q_names = kQ;
  m.np = 1;
  m.p_names = kP;
  m.p_defaults = kPDefault;
  m.nkernels = 2;
  m.kernels = kKernels;
  return m;
}
const sinew_model_info kToy = toy_table();

TEST(RuntimeChecked, FiniteOutputPassesThrough) {
  FunctionTableModel m(&kToy, "table");
  double out[2];
  const double q[] = {0.75, 1.0}, p[] = {2.0};
  eval_checked(m, 0, q, nullptr, p, out);
  EXPECT_DOUBLE_EQ(out[0], 1.75);
  EXPECT_DOUBLE_EQ(out[1], 1.0);
}

TEST(RuntimeChecked, NanEntryNamesKernelEntryAndConfiguration) {
  FunctionTableModel m(&kToy, "table");
  ModelLabels labels;
  labels.kernels["lengths"] = {{"sum", "root"}, {}};
  double out[2];
  const double q[] = {1.5, -0.25}, p[] = {3.0};
  try {
    eval_checked(m, 0, q, nullptr, p, out, &labels);
    FAIL() << "no error";
  } catch (const DomainError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.info().kernel, "lengths");
    EXPECT_EQ(e.info().row, 1);
    EXPECT_EQ(e.info().col, 0);
    EXPECT_EQ(e.info().entry, "[root]");
    EXPECT_TRUE(std::isnan(e.info().value));
    EXPECT_EQ(e.info().q, std::vector<double>({1.5, -0.25}));
    EXPECT_TRUE(contains(what, "model 'toy_nan': kernel 'lengths' entry [root] is NaN")) << what;
    EXPECT_TRUE(contains(what, "at q = (q1 = 1.5, q2 = -0.25), p = (k = 3)")) << what;
  }
  // without labels the entry is named by its index
  try {
    eval_checked(m, 0, q, nullptr, p, out);
    FAIL() << "no error";
  } catch (const DomainError& e) {
    EXPECT_EQ(e.info().entry, "[1]") << e.what();
  }
}

TEST(RuntimeChecked, InfIsReportedToo) {
  FunctionTableModel m(&kToy, "table");
  try {
    eval_checked(m, "inverse", vec({0.5, 0.0}), VectorXd(), vec({2.0}));
    FAIL() << "no error";
  } catch (const DomainError& e) {
    EXPECT_TRUE(std::isinf(e.info().value));
    EXPECT_TRUE(contains(e.what(), "kernel 'inverse' is +Inf")) << e.what();
  }
}

TEST(RuntimeChecked, CheckedModelThrowsWhereTheUncheckedOneReturnsNan) {
  auto inner = std::make_shared<FunctionTableModel>(&kToy, "table");
  CheckedKernelModel checked(inner);
  const double q[] = {2.0, 1.0}, p[] = {1.0};
  double out[2];
  inner->eval(0, q, nullptr, p, out);
  EXPECT_TRUE(std::isnan(out[1]));
  EXPECT_THROW(checked.eval(0, q, nullptr, p, out), DomainError);
  EXPECT_EQ(checked.backend(), "table, checked");
  EXPECT_EQ(checked.nq(), 2);
}

// ---- cable geometry: the generated quail legs ------------------------------------------------
struct Linked {
  FunctionTableModel model;
  ModelLabels labels;
  explicit Linked(const std::string& name) : model(linked_model(name), "linked") {
    std::ifstream in(std::string(SINEW_SOURCE_DIR) + "/generated/" + name + "/" + name + ".json");
    labels = ModelLabels::from_json(nlohmann::json::parse(in));
  }
  VectorXd p(double r_d) const {
    VectorXd v = Eigen::Map<const VectorXd>(model.p_defaults().data(), model.np());
    v[model.find_param("r_d")] = r_d;
    return v;
  }
};

const VectorXd kMeasuredQ = vec({0.0493, -0.5055, 1.1088, -1.4057});

void expect_cable_long_infeasible(const Linked& m, const std::string& kernel) {
  try {
    eval_checked(m.model, kernel, kMeasuredQ, VectorXd(), m.p(0.05), &m.labels);
    ADD_FAILURE() << kernel << ": no error";
  } catch (const DomainError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.info().kernel, kernel);
    EXPECT_EQ(e.info().element, "cable 'long'") << what;
    EXPECT_TRUE(contains(what, "cable 'long' has no geometry here (segment long/1, between path "
                               "elements 2 and 3, is not finite"))
        << what;
    EXPECT_TRUE(contains(what, "a point inside a pulley or two overlapping pulleys")) << what;
    EXPECT_TRUE(contains(what, "at q = (q1 = 0.0493, q2 = -0.5055, q3 = 1.1088, q4 = -1.4057)"))
        << what;
    EXPECT_TRUE(contains(what, "r_d = 0.05")) << what;
  }
}

TEST(RuntimeChecked, LabelsFromTheJsonSidecar) {
  Linked quail("quail_leg");
  ASSERT_NE(quail.labels.find("cable_lengths"), nullptr);
  EXPECT_EQ(quail.labels.find("cable_lengths")->rows, std::vector<std::string>({"long"}));
  EXPECT_EQ(quail.labels.cables, std::vector<std::string>({"long"}));
  EXPECT_EQ(quail.labels.find("no_such_kernel"), nullptr);
}

TEST(RuntimeChecked, InfeasibleCableGeometryNamesTheCable) {
  // a toe pulley of radius 0.05 m around (0, 0.05) swallows the ankle pulley (0.033 m up):
  // no tangent between the two (segment 1 of the long cable)
  Linked quail("quail_leg");
  EXPECT_NO_THROW(eval_checked(quail.model, "cable_lengths", kMeasuredQ, VectorXd(),
                               quail.p(0.002), &quail.labels));
  for (const char* kernel : {"cable_lengths", "cable_segments"})
    expect_cable_long_infeasible(quail, kernel);
  // the same segment has a constant length, so the moment arms stay finite, but they are
  // moment arms of a cable that is not there: a finite cable kernel is an error too when a
  // cable has no geometry (a stability verdict built on them would be a silent wrong number)
  for (const char* kernel : {"cable_length_jacobian", "cable_length_hessian"}) {
    std::vector<double> out(quail.model.shape(quail.model.require(kernel)).size());
    quail.model.eval(quail.model.require(kernel), kMeasuredQ.data(), nullptr, quail.p(0.05).data(),
                     out.data());
    for (double v : out) EXPECT_TRUE(std::isfinite(v)) << kernel << ": finite unchecked";
    expect_cable_long_infeasible(quail, kernel);
  }
  // kernels that do not depend on the cables keep their values
  EXPECT_NO_THROW(eval_checked(quail.model, "joint_positions", kMeasuredQ, VectorXd(),
                               quail.p(0.05), &quail.labels));
  // an elastic long cable is in the potential: its NaN spreads to the energy and the
  // residual, and the error still names the cable (found through cable_segments)
  Linked three("quail_leg_3cables");
  for (const char* kernel : {"potential", "static_residual", "cable_tensions"})
    expect_cable_long_infeasible(three, kernel);
  // the checked model (for analyses at a given configuration) says the same
  auto inner = std::make_shared<FunctionTableModel>(linked_model("quail_leg"), "linked");
  CheckedKernelModel checked(inner, quail.labels);
  std::vector<double> out(1);
  const VectorXd p = quail.p(0.05);
  EXPECT_THROW(checked.eval(checked.require("cable_lengths"), kMeasuredQ.data(), nullptr,
                            p.data(), out.data()),
               DomainError);
}

// ---- cable geometry through the interpreted backend (complex values, not NaN) ----------------
constexpr const char* kPulleySpec = R"(model: pulley_toy
parameters:
  r: {value: 0.01, symbolic: true}
bodies:
  - name: arm
    parent: ground
    joint: {name: q1}
    mass: 0.1
    com: [0, 0.05]
    points: {tip: [0, 0.05]}
pulleys:
  - {name: hub, body: ground, center: [0, 0.1], radius: r}
cables:
  - name: cord
    path: [{attach: ground, at: [0, 0.2]}, {pulley: hub, side: right, wrap: always}, {point: tip}]
)";

TEST(RuntimeChecked, AttachmentInsideAPulleyThroughTheInterpretedBackend) {
  const Mechanism mech = parse_mechanism(kPulleySpec, "pulley_toy.yaml");
  const KernelSet ks = derive_kernels(build_model(mech));
  InterpretedModel m(ks);
  ModelLabels labels;
  for (const Kernel& k : ks.kernels) labels.kernels[k.name] = {k.row_names, k.col_names};
  labels.cables = {"cord"};
  VectorXd p = Eigen::Map<const VectorXd>(m.p_defaults().data(), m.np());
  EXPECT_NO_THROW(eval_checked(m, "cable_lengths", vec({0.3}), VectorXd(), p, &labels));
  p[m.find_param("r")] = 0.08;  // the hub now reaches past the tip at 0.05 m from its centre
  try {
    eval_checked(m, "cable_lengths", vec({0.3}), VectorXd(), p, &labels);
    FAIL() << "no error";
  } catch (const DomainError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.info().element, "cable 'cord'") << what;
    EXPECT_TRUE(contains(what, "kernel 'cable_lengths' cannot be evaluated")) << what;
    EXPECT_TRUE(contains(what, "segment cord/1, between path elements 2 and 3")) << what;
    EXPECT_TRUE(contains(what, "at q = (q1 = 0.3), p = (r = 0.08")) << what;
  }
}

// ---- mass matrix --------------------------------------------------------------------------------
TEST(RuntimeChecked, MassMatrixNotPositiveDefiniteNamesTheCoordinate) {
  // the second link has no mass and no inertia: nothing moves with q_b
  toy::TreeConfig c = toy::chain({1.0, 1.0}, {1.0, 0.0});
  toy::PlanarTree tree(c);
  DynamicModel m(tree);
  const VectorXd q = vec({0.2, 0.4}), qd = vec({0, 0}), p = m.default_params();
  try {
    checked_mass_matrix(m, q, p);
    FAIL() << "no error";
  } catch (const DomainError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.info().element, "mass matrix");
    EXPECT_TRUE(contains(what, "the mass matrix is not positive definite")) << what;
    EXPECT_TRUE(contains(what, "largest on coordinate 'q_link2'")) << what;
    EXPECT_TRUE(contains(what, "at q = (q_link1 = 0.2, q_link2 = 0.4)")) << what;
  }
  // forward dynamics throws the same error instead of NaN accelerations
  EXPECT_THROW(checked_forward_dynamics(m, q, qd, vec({0, 0}), p), DomainError);
  // a proper chain passes
  toy::PlanarTree ok(toy::chain({1.0, 1.0}, {1.0, 1.0}));
  DynamicModel mo(ok);
  EXPECT_NO_THROW(checked_mass_matrix(mo, q, mo.default_params()));
  const ForwardDynamics fd =
      checked_forward_dynamics(mo, q, vec({0.1, -0.1}), vec({0, 0}), mo.default_params());
  EXPECT_TRUE(fd.qdd.allFinite());
}

TEST(RuntimeChecked, ForwardDynamicsWithNonFiniteTorqueIsReported) {
  toy::PlanarTree ok(toy::chain({1.0, 1.0}, {1.0, 1.0}));
  DynamicModel m(ok);
  try {
    checked_forward_dynamics(m, vec({0.1, 0.2}), vec({0, 0}), vec({NAN, 0}), m.default_params());
    FAIL() << "no error";
  } catch (const DomainError& e) {
    EXPECT_TRUE(contains(e.what(), "forward dynamics: acceleration of 'q_link1' is NaN")) << e.what();
    EXPECT_TRUE(contains(e.what(), "(tau is not finite)")) << e.what();
  }
}

// ---- loop closures -----------------------------------------------------------------------------
TEST(RuntimeChecked, SingularLoopClosureIsReportedWithTheConfiguration) {
  // coupler and rocker stretched into one line at q1 = pi: a dead point of the four-bar
  toy::PlanarTree tree(toy::four_bar(1.0, 2.0, 1.5, 2.5));
  DynamicModel m(tree);
  AssemblyOptions opt;
  opt.solver.tol = 1e-9;
  opt.rank_tol = 1e-3;
  const VectorXd q0 = vec({M_PI, -M_PI + 0.05, -0.05});
  try {
    checked_assemble(m, q0, m.default_params(), {0}, {}, opt);
    FAIL() << "no error";
  } catch (const DomainError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.info().element, "loop closure");
    EXPECT_TRUE(contains(what, "singular loop closure (2 equations, 2 dependent coordinates, "
                               "holding q_crank)"))
        << what;
    EXPECT_TRUE(contains(what, "the closure is singular there")) << what;
    EXPECT_TRUE(contains(what, "at q = (q_crank = 3.14159265")) << what;
  }
  // allowed, the same call returns the singular result
  const AssemblyResult r = checked_assemble(m, q0, m.default_params(), {0}, {}, opt, true);
  EXPECT_TRUE(r.singular);
}

TEST(RuntimeChecked, UnreachableLoopClosureGivesResidualAndIterations) {
  toy::PlanarTree tree(toy::four_bar(1.0, 1.0, 1.0, 4.0));  // a + b + c < d
  DynamicModel m(tree);
  try {
    checked_assemble(m, vec({0.2, 0.1, 0.1}), m.default_params(), {0});
    FAIL() << "no error";
  } catch (const DomainError& e) {
    const std::string what = e.what();
    EXPECT_TRUE(contains(what, "loop closure failed")) << what;
    EXPECT_TRUE(contains(what, "closure unreachable")) << what;
    EXPECT_TRUE(contains(what, "worst row 'Phi 0'")) << what;
    EXPECT_TRUE(contains(what, " iterations")) << what;
    EXPECT_GT(e.info().value, 0.5);  // the residual
  }
}

}  // namespace
}  // namespace sinew
