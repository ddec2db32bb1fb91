// `sinew equilibrium`, `sinew stability` and `sinew sweep` as a user runs them: each test
// starts the real program (SINEW_SINEW_EXE) from the source tree and compares what it prints
// with the runtime's own results computed in this process from the committed generated
// kernels (examples/common/loaded_model.h), so parsing, JIT, option handling and printing
// are all checked against code they do not share. Also the bird-leg paper's section 2.5
// special cases through the command line, and the error messages.
//
// The JIT cache (XDG_CACHE_HOME) is a private temporary directory, set once for the whole
// program: each spec is compiled once, the later runs load the cached shared object.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "tests/unit/cli_process.h"
#include "examples/common/loaded_model.h"
#include "runtime/analysis/continuation.h"
#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace sinew;

constexpr const char* kQuail = "specs/quail_leg.yaml";
constexpr const char* kLeft = "specs/quail_leg_finger_left.yaml";
constexpr const char* k3Cables = "specs/quail_leg_3cables.yaml";
// rest lengths of quail_leg_3cables near its lengths at reference_q: an equilibrium nearby
constexpr const char* k3CablesRest = "--set l_v=0.17639 --set l_vd=0.0304 --set l_vc=0.0272";
constexpr const char* kMeasuredQ = "0.0493,-0.5055,1.1088,-1.4057";  // paper, sec 2.4
constexpr double kTol = 1e-9;

const fs::path& g_tmp = sinew::testing::cli_scratch();  // scratch and JIT cache

using sinew::testing::Outcome;
using sinew::testing::quote;
using sinew::testing::read_file;
inline Outcome sinew(const std::string& args) { return sinew::testing::run_sinew(args); }

// The one JSON document on stdout (json::parse rejects anything after it but white space).
json parse(const Outcome& r) {
  try {
    return json::parse(r.out);
  } catch (const json::exception& e) {
    ADD_FAILURE() << "stdout is not one JSON document (" << e.what() << "):\n" << r.out;
    return json();
  }
}

json run_json(const std::string& args, int status = 0) {
  const Outcome r = sinew(args);
  EXPECT_EQ(r.status, status) << args << "\n" << r.err;
  return parse(r);
}

// Full precision for the command line.
std::string text(const Eigen::VectorXd& v) {
  std::string s;
  char buf[32];
  for (int i = 0; i < v.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%.17g", v[i]);
    s += (i ? "," : "") + std::string(buf);
  }
  return s;
}
std::string text(double v) { return text(Eigen::VectorXd::Constant(1, v)); }

Eigen::VectorXd vec(const json& a) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (size_t i = 0; i < a.size(); ++i) v[static_cast<Eigen::Index>(i)] = a[i].get<double>();
  return v;
}

void expect_near(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double tol,
                 const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (int i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], tol) << what << " entry " << i;
}

std::string spec(const char* path) { return std::string(SINEW_SOURCE_DIR) + "/" + path; }

const LoadedModel& quail() {
  static const LoadedModel m = load_model(spec(kQuail));
  return m;
}
const LoadedModel& three_cables() {
  static const LoadedModel m = load_model(spec(k3Cables));
  return m;
}
Eigen::VectorXd three_cables_p() {
  const LoadedModel& m = three_cables();
  Eigen::VectorXd p = m.defaults();
  p = m.with(p, "l_v", 0.17639);
  p = m.with(p, "l_vd", 0.0304);
  return m.with(p, "l_vc", 0.0272);
}
Eigen::VectorXd reference_q(const LoadedModel& m) {
  return Eigen::Map<const Eigen::VectorXd>(m.mech->reference_q.data(),
                                           static_cast<Eigen::Index>(m.mech->reference_q.size()));
}

// The runtime's equilibrium of quail_leg with cable 'long' at `length`, from q0.
EquilibriumResult quail_equilibrium(const Eigen::VectorXd& p, double length,
                                    const Eigen::VectorXd& q0) {
  EquilibriumInput in;
  in.p = p;
  in.target_lengths = Eigen::VectorXd::Constant(1, length);
  in.q0 = q0;
  return solve_equilibrium(*quail().statics, in);
}

void expect_equilibrium(const json& j, const EquilibriumResult& e) {
  ASSERT_TRUE(e.valid) << e.message;
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_EQ(j.at("valid"), true);
  expect_near(vec(j.at("q")), e.q, kTol, "q");
  for (const CableTension& t : e.tensions)
    EXPECT_NEAR(j.at("tensions").at(t.name).get<double>(), t.tension, kTol) << t.name;
  expect_near(vec(j.at("com")), e.com, kTol, "com");
  EXPECT_LT(j.at("residual").get<double>(), 1e-10);
  EXPECT_GT(j.at("iterations").get<int>(), 0);
}

// ---- equilibrium ---------------------------------------------------------------------

TEST(CliEquilibrium, QuailLegHoldsTheCableAtItsReferenceLengthByDefault) {
  const Outcome r = sinew("equilibrium " + std::string(kQuail) + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  const json j = parse(r);
  const LoadedModel& m = quail();
  const Eigen::VectorXd p = m.defaults(), q_ref = reference_q(m);
  const double L = m.statics->cable_lengths(q_ref, p)[0];
  expect_equilibrium(j, quail_equilibrium(p, L, q_ref));
  EXPECT_EQ(j.at("coordinates"), json({"q1", "q2", "q3", "q4"}));
  EXPECT_EQ(j.at("com_over_support"), true);
  EXPECT_TRUE(
      r.err_has("sinew: cable 'long' held at 0.169 m, its length at the spec's "
                "reference_q (give --cable long=LENGTH to choose)"))
      << r.err;
}

TEST(CliEquilibrium, HoldsTheGivenLengthFromTheGivenGuess) {
  const Outcome r = sinew("equilibrium " + std::string(kQuail) +
                          " --cable long=0.17 --guess 0.15,-0.33,0.6,-1.67 --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(r.err_has("held at")) << r.err;
  const json j = parse(r);
  const Eigen::VectorXd q0 = (Eigen::VectorXd(4) << 0.15, -0.33, 0.6, -1.67).finished();
  expect_equilibrium(j, quail_equilibrium(quail().defaults(), 0.17, q0));
  EXPECT_NEAR(quail().statics->cable_lengths(vec(j.at("q")), quail().defaults())[0], 0.17, 1e-12);
}

TEST(CliEquilibrium, TextOutputNamesTheCoordinatesAndTheSupport) {
  const Outcome r = sinew("equilibrium " + std::string(kQuail));
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* line : {"q:\n  q1 = ", "  q4 = ", "tensions (N):\n  long = ",
                           "x over the support [-0.02, 0.04]", "static equilibrium: converged"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << " missing in\n" << r.out;
}

TEST(CliEquilibrium, ElasticSpecGivesTheCriticalPointOfThePotential) {
  const Outcome r = sinew("equilibrium " + std::string(k3Cables) + " " + k3CablesRest + " --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(
      r.err_has("quail_leg_3cables has no inextensible cable: solving for a critical "
                "point of the potential"))
      << r.err;
  const EquilibriumResult e =
      solve_critical_point(*three_cables().statics, three_cables_p(), reference_q(three_cables()));
  expect_equilibrium(parse(r), e);
}

TEST(CliEquilibrium, ANonConvergedSolveGivesNoAnswerAndExitStatus3) {
  // the spec's default rest lengths are far shorter than the cables: no equilibrium nearby
  const Outcome r = sinew("equilibrium " + std::string(k3Cables) + " --json");
  EXPECT_EQ(r.status, 3) << r.err;
  const json j = parse(r);
  EXPECT_EQ(j.at("converged"), false);
  EXPECT_EQ(j.at("valid"), false);
  EXPECT_TRUE(j.at("q").is_null());
  EXPECT_EQ(j.at("last_iterate").size(), 4u);
  EXPECT_TRUE(r.err_has("sinew: no equilibrium found: critical point: did not converge")) << r.err;
  const EquilibriumResult e = solve_critical_point(
      *three_cables().statics, three_cables().defaults(), reference_q(three_cables()));
  EXPECT_FALSE(e.converged);

  const Outcome t = sinew("equilibrium " + std::string(k3Cables));
  EXPECT_EQ(t.status, 3);
  EXPECT_NE(t.out.find("last iterate (NOT an equilibrium: the solve did not converge)"),
            std::string::npos)
      << t.out;
  EXPECT_EQ(t.out.find("\nq:"), std::string::npos) << t.out;
}

TEST(CliEquilibrium, AnInextensibleCableInCompressionIsNotAValidEquilibrium) {
  // a large toe pulley with the cable at its nominal length: the cable would have to push
  const Outcome r =
      sinew("equilibrium " + std::string(kQuail) + " --set r_d=0.0074 --cable long=0.169 --json");
  EXPECT_EQ(r.status, 3) << r.err;
  const json j = parse(r);
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_EQ(j.at("valid"), false);
  EXPECT_LT(j.at("tensions").at("long").get<double>(), 0);
  EXPECT_TRUE(r.err_has("sinew: not a valid equilibrium: ")) << r.err;
  EXPECT_TRUE(r.err_has("no equilibrium with this cable taut")) << r.err;
}

TEST(CliEquilibrium, AFoldedSetRecompilesASymbolicOneDoesNot) {
  const Outcome r = sinew("equilibrium " + std::string(kQuail) + " --set r_c=0.005 --json");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(
      r.err_has("sinew: recompiling specs/quail_leg.yaml with folded parameter(s) r_c=0.005"))
      << r.err;
  EXPECT_EQ(parse(r).at("valid"), true);

  // a symbolic parameter is a kernel input: same kernels, no recompile, the runtime's answer
  const Outcome s = sinew("equilibrium " + std::string(kQuail) + " --set r_d=0.003 --json");
  EXPECT_EQ(s.status, 0) << s.err;
  EXPECT_FALSE(s.err_has("recompiling")) << s.err;
  const LoadedModel& m = quail();
  const Eigen::VectorXd p = m.with(m.defaults(), "r_d", 0.003), q_ref = reference_q(m);
  expect_equilibrium(parse(s), quail_equilibrium(p, m.statics->cable_lengths(q_ref, p)[0], q_ref));
}

// The support interval follows a --set of a symbolic parameter it depends on (the
// support_interval kernel, evaluated at the session's p), without a recompile. That this is
// the interval of a recompile with the new default: SupportKernel in
// test_runtime_support.cpp.
TEST(CliEquilibrium, TheSupportFollowsASetOfItsSymbolicParameter) {
  std::string text = read_file(fs::path(SINEW_SOURCE_DIR) / "tests/specs/finger.yaml");
  text.replace(text.find("parameters:\n"), 12,
               "support: [-0.01, s_front]\nparameters:\n  s_front: {value: 0.02, unit: m, "
               "symbolic: true}\n");
  const fs::path spec = g_tmp / "finger_support.yaml";
  std::ofstream(spec) << text;
  const Outcome r = sinew("equilibrium " + quote(spec.string()) + " --set s_front=0.035");
  EXPECT_FALSE(r.err_has("recompiling")) << r.err;
  EXPECT_NE(r.out.find(" the support [-0.01, 0.035]"), std::string::npos) << r.out << r.err;
}

// ---- eval --dynamics ---------------------------------------------------------------------

// specs/double_pendulum_plus.yaml has no loops, contacts or actuators, so `auto` derives no
// dynamics; --dynamics on does. Its only mass is the point m = 1/g at l_c along the thigh, so
// M(q) = m [l_j^2 + l_c^2 + 2 l_j l_c cos q2, l_c^2 + l_j l_c cos q2; ., l_c^2].
TEST(CliEval, DynamicsOnDerivesTheMassMatrixOfASpecWithoutDynamics) {
  const char* spec = "specs/double_pendulum_plus.yaml";
  const Outcome none = sinew(std::string("eval ") + spec + " mass_matrix --q 0.3,-0.7");
  EXPECT_NE(none.status, 0);
  EXPECT_TRUE(none.err_has("with --dynamics on")) << none.err;
  const json j = run_json(std::string("eval ") + spec + " mass_matrix --q 0.3,-0.7 --json --dynamics on");
  const double m = 1 / 9.81, lj = 0.0511, lc = 0.04, c2 = std::cos(-0.7);
  const double M[2][2] = {{m * (lj * lj + lc * lc + 2 * lj * lc * c2), m * (lc * lc + lj * lc * c2)},
                          {m * (lc * lc + lj * lc * c2), m * lc * lc}};
  ASSERT_EQ(j.at("shape"), json::array({2, 2})) << j.dump();
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 2; ++c)
      EXPECT_NEAR(j.at("value")[r][c].get<double>(), M[r][c], 1e-15) << r << "," << c;
}

// ---- the bird-leg paper, section 2.5, through the command line -------------------------

// The long cable's length at the measured configuration for the given spec and r_d.
double measured_length(const char* path, const std::string& rd) {
  const json j = run_json("eval " + std::string(path) + " cable_lengths --q " + kMeasuredQ +
                          " --set r_d=" + rd + " --json");
  return j.at("value").at(0).get<double>();
}

json special_case(const char* path, const std::string& rd) {
  return run_json("equilibrium " + std::string(path) + " --set r_d=" + rd +
                  " --cable long=" + text(measured_length(path, rd)) + " --json");
}

TEST(CliBirdLeg, KneeAboveTheFingerJointWhenRdEqualsRg) {
  const json e = special_case(kQuail, "0.0074");
  ASSERT_EQ(e.at("valid"), true) << e.dump();
  const json jp = run_json("eval " + std::string(kQuail) + " joint_positions --q " +
                           text(vec(e.at("q"))) + " --set r_d=0.0074 --json");
  const json& rows = jp.at("value");  // tarsus (finger joint), tibia, femur (knee), trunk
  EXPECT_NEAR(rows[0][0].get<double>(), 0.0, 1e-15);
  EXPECT_NEAR(rows[2][0].get<double>() - rows[0][0].get<double>(), 0.0, 1e-12);
}

TEST(CliBirdLeg, CentreOfMassAboveTheFingerJointWhenRdIsZero) {
  const json e = special_case(kQuail, "0");
  ASSERT_EQ(e.at("valid"), true) << e.dump();
  EXPECT_NEAR(e.at("com")[0].get<double>(), 0.0, 1e-12);  // the finger joint is at x = 0
}

TEST(CliBirdLeg, VerticalFootWhenTheCableIsLeftOfAToePulleyOfRadiusRc) {
  const json e = special_case(kLeft, "0.0047");
  ASSERT_EQ(e.at("valid"), true) << e.dump();
  EXPECT_NEAR(e.at("q")[0].get<double>(), 0.0, 1e-12);
}

// ---- stability -----------------------------------------------------------------------

TEST(CliStability, QuailLegAtItsEquilibriumMatchesTheRuntime) {
  const LoadedModel& m = quail();
  const Eigen::VectorXd q_ref = reference_q(m);
  const EquilibriumResult e =
      quail_equilibrium(m.defaults(), m.statics->cable_lengths(q_ref, m.defaults())[0], q_ref);
  ASSERT_TRUE(e.valid);
  const double F = e.tensions[0].tension;
  const std::string base = "stability " + std::string(kQuail) + " --q " + text(e.q) +
                           " --set F_long=" + text(F) + " --json";

  // the cable as a constant force
  const Outcome r = sinew(base);
  EXPECT_EQ(r.status, 0) << r.err;
  const json j = parse(r);
  const Eigen::MatrixXd H = equilibrium_stiffness(*m.statics, e.q, e.p);
  const StabilityResult s = analyse_stability(H);
  expect_near(vec(j.at("minors")), Eigen::Map<const Eigen::VectorXd>(s.minors.data(), 4), kTol,
              "minors");
  expect_near(vec(j.at("eigenvalues")), s.eigenvalues, kTol, "eigenvalues");
  EXPECT_EQ(j.at("stable"), s.stable);
  EXPECT_EQ(j.at("cables").at("long").at("treated_as"), "constant force");
  EXPECT_TRUE(r.err_has("cable 'long' is treated as a constant force")) << r.err;
  EXPECT_FALSE(r.err_has("F_long not given")) << r.err;
  EXPECT_LT(j.at("static_residual").get<double>(), 1e-9);

  // a cable of stiffness K adds K J^T J; minors in the order q4, q3, q2, q1
  const Outcome rk = sinew(base + " --stiffness long=20000 --order q4,3,2,1");
  EXPECT_EQ(rk.status, 0) << rk.err;
  const json jk = parse(rk);
  const Eigen::RowVectorXd J = m.statics->cable_length_jacobian(e.q, e.p).row(0);
  StabilityOptions opt;
  opt.order = {3, 2, 1, 0};
  const StabilityResult sk = analyse_stability(H + 20000 * J.transpose() * J, opt);
  expect_near(vec(jk.at("minors")), Eigen::Map<const Eigen::VectorXd>(sk.minors.data(), 4), kTol,
              "minors");
  expect_near(vec(jk.at("eigenvalues")), sk.eigenvalues, kTol, "eigenvalues");
  EXPECT_EQ(jk.at("stable"), sk.stable);
  EXPECT_EQ(jk.at("order"), json({3, 2, 1, 0}));
  EXPECT_EQ(jk.at("order_names"), json({"q4", "q3", "q2", "q1"}));
  EXPECT_EQ(jk.at("cables").at("long").at("stiffness"), 20000.0);
  EXPECT_FALSE(rk.err_has("constant force")) << rk.err;
}

TEST(CliStability, WarnsWhenTheCableForceOrTheBalanceIsMissing) {
  const Outcome r = sinew("stability " + std::string(kQuail) + " --q " + kMeasuredQ);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(r.err_has("sinew: warning: F_long not given: using 0 N")) << r.err;
  EXPECT_TRUE(r.err_has("sinew: warning: q is not a static equilibrium")) << r.err;
  EXPECT_NE(r.out.find("leading principal minors (order q1 q2 q3 q4):"), std::string::npos)
      << r.out;
}

TEST(CliStability, ElasticSpecAtItsEquilibriumMatchesTheRuntime) {
  const EquilibriumResult e =
      solve_critical_point(*three_cables().statics, three_cables_p(), reference_q(three_cables()));
  ASSERT_TRUE(e.valid) << e.message;
  const json j = run_json("stability " + std::string(k3Cables) + " " + k3CablesRest + " --q " +
                          text(e.q) + " --order 4,3,2,1 --json");
  StabilityOptions opt;
  opt.order = {3, 2, 1, 0};
  const StabilityResult s =
      analyse_stability(three_cables().statics->potential_hessian(e.q, e.p), opt);
  expect_near(vec(j.at("minors")), Eigen::Map<const Eigen::VectorXd>(s.minors.data(), 4),
              1e-9 * std::abs(s.minors[3]) + kTol, "minors");
  expect_near(vec(j.at("eigenvalues")), s.eigenvalues, kTol, "eigenvalues");
  EXPECT_EQ(j.at("stable"), s.stable);
  EXPECT_EQ(j.at("cables").at("finger").at("kind"), "elastic");
}

// ---- sweep ---------------------------------------------------------------------------

TEST(CliSweep, CableLengthByArclengthGivesTheRuntimeEquilibria) {
  const Outcome r =
      sinew("sweep " + std::string(kQuail) + " --vary cable:long=0.168:0.172:8 --json -");
  EXPECT_EQ(r.status, 0) << r.err;
  const json j = parse(r);
  EXPECT_EQ(j.at("method"), "arclength");
  EXPECT_EQ(j.at("completed"), true);
  EXPECT_EQ(j.at("quantity"), "length of cable 'long'");
  const json& pts = j.at("points");
  ASSERT_GE(pts.size(), 9u);
  EXPECT_DOUBLE_EQ(pts.front().at("value").get<double>(), 0.168);
  EXPECT_DOUBLE_EQ(pts.back().at("value").get<double>(), 0.172);
  for (const json& pt : pts) {
    const EquilibriumResult e =
        quail_equilibrium(quail().defaults(), pt.at("value").get<double>(), vec(pt.at("q")));
    expect_equilibrium(pt, e);
    EXPECT_FALSE(pt.contains("stable"));  // an inextensible cable without --stiffness
  }
  EXPECT_TRUE(r.err_has("stability not analysed: inextensible cable 'long' has no stiffness"))
      << r.err;
}

TEST(CliSweep, NaturalSweepIsTheRuntimesSweep) {
  const json j = run_json("sweep " + std::string(kQuail) +
                          " --vary cable:long=0.168:0.172:4 --method natural --json -");
  EXPECT_EQ(j.at("method"), "natural");
  const LoadedModel& m = quail();
  EquilibriumInput base;
  base.p = m.defaults();
  base.target_lengths = Eigen::VectorXd::Constant(1, 0.168);
  base.q0 = reference_q(m);
  const SweepResult s = sweep_equilibrium(
      *m.statics, base, SweepQuantity::cable_length(*m.statics, "long"), 0.168, 0.172, 4);
  ASSERT_EQ(j.at("points").size(), s.points.size());
  for (size_t i = 0; i < s.points.size(); ++i) {
    EXPECT_NEAR(j.at("points")[i].at("value").get<double>(), s.points[i].value, 1e-15);
    expect_equilibrium(j.at("points")[i], s.points[i].equilibrium);
  }
}

TEST(CliSweep, SymbolicParameterOfAnElasticSpecWithStability) {
  const json j = run_json("sweep " + std::string(k3Cables) + " " + k3CablesRest +
                          " --vary K=15000:25000:4 --json -");
  EXPECT_EQ(j.at("stability"), true);
  EXPECT_EQ(j.at("completed"), true);
  const LoadedModel& m = three_cables();
  for (const json& pt : j.at("points")) {
    const Eigen::VectorXd p = m.with(three_cables_p(), "K", pt.at("value").get<double>());
    const EquilibriumResult e = solve_critical_point(*m.statics, p, vec(pt.at("q")));
    expect_equilibrium(pt, e);
    const StabilityResult s = analyse_stability(equilibrium_stiffness(*m.statics, e.q, e.p));
    EXPECT_NEAR(pt.at("min_eigenvalue").get<double>(), s.min_eigenvalue, kTol);
    EXPECT_EQ(pt.at("stable"), s.stable);
  }
}

TEST(CliSweep, WritesJsonAndAFigure) {
  const fs::path js = g_tmp / "sweep.json", png = g_tmp / "sweep.png";
  const Outcome r = sinew("sweep " + std::string(kQuail) +
                          " --vary r_d=0.002:0.004:4 --stiffness long=20000 --json " +
                          quote(js.string()) + " --plot " + quote(png.string()));
  EXPECT_EQ(r.status, 0) << r.err;
  const json j = json::parse(read_file(js));
  EXPECT_EQ(j.at("varied"), "r_d");
  EXPECT_EQ(j.at("stability"), true);
  EXPECT_TRUE(j.at("points")[0].contains("min_eigenvalue"));
  EXPECT_EQ(read_file(png).substr(1, 3), "PNG");
  EXPECT_NE(r.out.find("min_eig stable valid"), std::string::npos) << r.out;  // the table
}

// ---- errors --------------------------------------------------------------------------

TEST(CliAnalysesErrors, UnknownCable) {
  const Outcome r = sinew("equilibrium " + std::string(kQuail) + " --cable nope=0.1");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(
      r.err_has("<command line>: error: --cable nope: model 'quail_leg' has no cable "
                "'nope'\n  hint: known cables: long"))
      << r.err;
}

TEST(CliAnalysesErrors, BadVarySyntax) {
  const Outcome r = sinew("sweep " + std::string(kQuail) + " --vary r_d=0:1");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(
      r.err_has("<command line>: error: --vary r_d=0:1: expected NAME=FROM:TO:STEPS, "
                "got 2 field(s) after '='"))
      << r.err;
  const Outcome n = sinew("sweep " + std::string(kQuail) + " --vary r_d");
  EXPECT_TRUE(n.err_has("error: --vary r_d: expected NAME=FROM:TO:STEPS\n  hint: for example"))
      << n.err;
  const Outcome s = sinew("sweep " + std::string(kQuail) + " --vary r_d=0:1:2.5");
  EXPECT_TRUE(
      s.err_has("error: --vary r_d=0:1:2.5: STEPS must be a whole number from 1 to "
                "100000, got '2.5'"))
      << s.err;
}

TEST(CliAnalysesErrors, WrongGuessSize) {
  const Outcome r = sinew("equilibrium " + std::string(kQuail) + " --guess 0,0,0");
  EXPECT_EQ(r.status, 1);
  EXPECT_TRUE(
      r.err_has("<command line>: error: --guess: model 'quail_leg' has 4 coordinates "
                "(q1, q2, q3, q4), got 3 values"))
      << r.err;
}

TEST(CliAnalysesErrors, WhatCannotBeSweptOrStiffened) {
  const Outcome folded = sinew("sweep " + std::string(kQuail) + " --vary l_p=0.03:0.04:2");
  EXPECT_EQ(folded.status, 1);
  EXPECT_TRUE(
      folded.err_has("--vary l_p=0.03:0.04:2: parameter 'l_p' is folded into the "
                     "kernels (not symbolic)\n  hint: declare it 'symbolic: true'"))
      << folded.err;
  const Outcome force = sinew("sweep " + std::string(kQuail) + " --vary F_long=0:1:2");
  EXPECT_TRUE(force.err_has("parameter 'F_long' is the tension of inextensible cable 'long'"))
      << force.err;
  const Outcome elastic = sinew("stability " + std::string(k3Cables) + " --q " + kMeasuredQ +
                                " --stiffness finger=100");
  EXPECT_EQ(elastic.status, 1);
  EXPECT_TRUE(
      elastic.err_has("--stiffness finger: cable 'finger' is elastic: its stiffness is "
                      "part of the potential"))
      << elastic.err;
  const Outcome order =
      sinew("stability " + std::string(kQuail) + " --q " + kMeasuredQ + " --order 1,2,5,3");
  EXPECT_TRUE(order.err_has("--order 1,2,5,3: '5' is not a coordinate")) << order.err;
}

}  // namespace
