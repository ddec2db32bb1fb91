// Speed of the dynamics of the bipeds of Aoustin & Hamon (2013), and MuJoCo side by side:
//   BM_CompileFourBarBiped     derivation + code generation of specs/four_bar_biped.yaml
//                              (13 coordinates, all 31 kernels; compile_spec + emit_model)
//   BM_FourBar/<kernel>        one call of mass_matrix, bias, constraint_jacobian, ... of the
//                              linked generated model, through its function pointer
//   BM_FourBarKKT              forward_dynamics: M, h, the 4 loop rows and both feet flat
//                              (8 contact rows), one KKT solve
//   BM_FourBarImpact           plastic_impact of the swing toe, both outcomes evaluated
//   BM_RevoluteKnee/Sinew_M    revolute_knee_biped (9 coordinates, a tree): Sinew's M ...
//   BM_RevoluteKnee/Sinew_h    ... and h = C qd + G
//   BM_RevoluteKnee/MuJoCo_M   the same model as MJCF: mj_fwdPosition + mj_fullM
//   BM_RevoluteKnee/MuJoCo_h   mj_fwdPosition + mj_fwdVelocity (qfrc_bias)
//   BM_RevoluteKnee/MuJoCo_rne mj_rne alone on precomputed kinematics (a lower bound)
//   BM_GaitEvaluate/<knee>/<0|1>  GaitProblem::evaluate at the stored 2.2 km/h step: the
//                              criterion and every constraint row (0), and with their exact
//                              Jacobians in P (1)
//   BM_InverseDynamics/<knee>  M(q) qdd + h(q, qd) from the JIT kernels (mass_matrix, bias)
//   BM_InverseDynamicsDerivatives/<knee>  its derivatives: d/dq = dM/dq qdd + dh/dq,
//                              d/dqd = dh/dqd, d/dqdd = M (mass_matrix_dq, bias_dq, bias_dqd
//                              and the contraction); its ratio to the line above has the
//                              target <= 3 (Pinocchio's analytical RNEA derivatives)
//   BM_GaitKernel/four_bar_<k>  each of those kernels alone
// States: random, fixed seed; the same 64 states cycle through every benchmark. The MJCF
// comes from the spec through the converter the MuJoCo tests use
// (tests/unit/test_dynamics_models.h), so both sides have the same numbers.
// Results and the command: bench/README.md.
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "compiler/codegen/emit_cpp.h"
#include "compiler/mechanism/resolve.h"
#include "compiler/pipeline.h"
#include "examples/common/loaded_model.h"
#include "examples/four_bar_biped/gait_problem.h"
#include "examples/four_bar_biped/stored_steps.h"
#include "generated/registry.h"
#include "runtime/dynamics/assembly.h"
#include "runtime/dynamics/forward_dynamics.h"
#include "runtime/dynamics/impact.h"
#include "tests/unit/test_dynamics_models.h"

namespace {

std::string spec(const std::string& name) {
  return std::string(SINEW_SOURCE_DIR) + "/specs/" + name + ".yaml";
}

const sinew_model_info& info(const std::string& name) {
  const sinew_model_info* i = sinew::linked_model(name);
  if (!i) throw std::runtime_error(name + " is not linked into this program");
  return *i;
}

int kernel_index(const sinew_model_info& m, const std::string& name) {
  for (int k = 0; k < m.nkernels; ++k)
    if (name == m.kernels[k].name) return k;
  throw std::runtime_error(std::string(m.name) + " has no kernel " + name);
}

// 64 random states near the reference: q uniform +-0.5 rad about it, qd uniform +-2
struct States {
  std::vector<std::vector<double>> q, qd;
  explicit States(const std::vector<double>& reference) {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.5, 0.5), v(-2, 2);
    for (int s = 0; s < 64; ++s) {
      std::vector<double> a = reference, b(reference.size());
      for (double& x : a) x += u(rng);
      for (double& x : b) x = v(rng);
      q.push_back(a);
      qd.push_back(b);
    }
  }
};

const sinew::LoadedModel& four_bar() {
  static const sinew::LoadedModel m = sinew::load_model(spec("four_bar_biped"));
  return m;
}

void BM_CompileFourBarBiped(benchmark::State& state) {
  for (auto _ : state) {
    const sinew::CompiledSpec c = sinew::compile_spec(spec("four_bar_biped"));
    sinew::GeneratedFiles files = sinew::emit_model(c.kernels);
    benchmark::DoNotOptimize(files.source.data());
  }
}

void run_kernel(benchmark::State& state, const std::string& model, const std::string& kernel) {
  const sinew_model_info& m = info(model);
  const sinew_kernel_info& k = m.kernels[kernel_index(m, kernel)];
  const States states(sinew::load_mechanism(spec(model)).reference_q);
  std::vector<double> out(static_cast<size_t>(k.rows) * k.cols), p(m.np);
  size_t i = 0;
  for (auto _ : state) {
    k.fn(states.q[i].data(), states.qd[i].data(), p.data(), out.data());
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
    i = (i + 1) & 63;
  }
}

void BM_FourBar(benchmark::State& state, const std::string& kernel) {
  run_kernel(state, "four_bar_biped", kernel);
}

// an assembled double-support state with both feet flat: loops closed, heels and toes on
// the ground; qd in the null space of the stacked constraints
struct Stance {
  Eigen::VectorXd q, qd, p;
  sinew::ContactSet feet;
};

const Stance& stance(const sinew::DynamicModel& dm) {
  static const Stance s = [&] {
    Stance st;
    st.p = four_bar().defaults();
    const std::vector<double>& ref = four_bar().mech->reference_q;
    st.q = Eigen::Map<const Eigen::VectorXd>(ref.data(), static_cast<Eigen::Index>(ref.size()));
    st.feet.active = {dm.contact("heel_1"), dm.contact("toe_1"), dm.contact("heel_2"),
                      dm.contact("toe_2")};
    const sinew::ConstraintStack c = dm.stack(st.q, Eigen::VectorXd(), st.p, st.feet);
    const Eigen::MatrixXd N = Eigen::FullPivLU<Eigen::MatrixXd>(c.J).kernel();
    st.qd = N.col(0) * 0.5;
    return st;
  }();
  return s;
}

void BM_FourBarKKT(benchmark::State& state) {
  const sinew::DynamicModel dm(*four_bar().kernels, sinew::dynamic_model_info(*four_bar().kernels));
  const Stance& s = stance(dm);
  const Eigen::VectorXd tau = Eigen::VectorXd::Zero(dm.nq());
  for (auto _ : state) {
    const sinew::ForwardDynamics f = sinew::forward_dynamics(dm, s.q, s.qd, tau, s.p, s.feet);
    benchmark::DoNotOptimize(f.qdd.data());
  }
}

void BM_FourBarImpact(benchmark::State& state) {
  const sinew::DynamicModel dm(*four_bar().kernels, sinew::dynamic_model_info(*four_bar().kernels));
  const Stance& s = stance(dm);
  // single support on foot 1 (flat), the toe of foot 2 touching down with a downward speed
  sinew::ContactSet foot1, toe2;
  foot1.active = {dm.contact("heel_1"), dm.contact("toe_1")};
  toe2.active = {dm.contact("toe_2")};
  Eigen::VectorXd qd = s.qd;
  qd[1] -= 0.3;  // the hip (and the swing foot) moving down
  for (auto _ : state) {
    const sinew::ImpactOutcomes r = sinew::plastic_impact(dm, s.q, qd, s.p, toe2, foot1);
    benchmark::DoNotOptimize(&r);
  }
}

// ---- revolute-knee biped: Sinew and MuJoCo on the same model ----

struct Mujoco {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<int> qadr, vadr;
  Mujoco() {
    const sinew::Mechanism mech = sinew::load_mechanism(spec("revolute_knee_biped"));
    const std::string path = std::string(SINEW_BINARY_DIR) + "/revolute_knee_biped_bench.xml";
    std::ofstream(path) << sinew::testing::to_mjcf(sinew::testing::from_mechanism(mech));
    char error[1000] = "";
    m = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
    if (!m) throw std::runtime_error(std::string("MuJoCo: ") + error);
    d = mj_makeData(m);
    for (const sinew::Coordinate& c : mech.coords) {
      const int j = mj_name2id(m, mjOBJ_JOINT, c.name.c_str());
      qadr.push_back(m->jnt_qposadr[j]);
      vadr.push_back(m->jnt_dofadr[j]);
    }
  }
  ~Mujoco() {
    mj_deleteData(d);
    mj_deleteModel(m);
  }
  void set(const std::vector<double>& q, const std::vector<double>& qd) {
    for (size_t i = 0; i < q.size(); ++i) {
      d->qpos[qadr[i]] = q[i];
      d->qvel[vadr[i]] = qd[i];
    }
  }
};

enum class MjWork { FullM, Bias, Rne };

void BM_RevoluteKneeMujoco(benchmark::State& state, MjWork work) {
  Mujoco mj;
  const States states(sinew::load_mechanism(spec("revolute_knee_biped")).reference_q);
  std::vector<double> full(static_cast<size_t>(mj.m->nv) * mj.m->nv), rne(mj.m->nv);
  if (work == MjWork::Rne) {
    mj.set(states.q[0], states.qd[0]);
    mj_fwdPosition(mj.m, mj.d);
    mj_fwdVelocity(mj.m, mj.d);
  }
  size_t i = 0;
  for (auto _ : state) {
    if (work != MjWork::Rne) mj.set(states.q[i], states.qd[i]);
    switch (work) {
      case MjWork::FullM:
        mj_fwdPosition(mj.m, mj.d);
        mj_fullM(mj.m, full.data(), mj.d->qM);
        benchmark::DoNotOptimize(full.data());
        break;
      case MjWork::Bias:
        mj_fwdPosition(mj.m, mj.d);
        mj_fwdVelocity(mj.m, mj.d);
        benchmark::DoNotOptimize(mj.d->qfrc_bias);
        break;
      case MjWork::Rne:  // on the kinematics of the first state, computed once below
        mj_rne(mj.m, mj.d, 0, rne.data());
        benchmark::DoNotOptimize(rne.data());
        break;
    }
    benchmark::ClobberMemory();
    i = (i + 1) & 63;
  }
}

void BM_RevoluteKneeSinew(benchmark::State& state, const std::string& kernel) {
  run_kernel(state, "revolute_knee_biped", kernel);
}

// ---- the gait optimisation's functions and the inverse-dynamics derivative kernels -------

const sinew::biped::BipedKernels& gait_kernels(const std::string& knee) {
  static const sinew::biped::BipedKernels four(spec("four_bar_biped"));
  static const sinew::biped::BipedKernels rev(spec("revolute_knee_biped"));
  return knee == "four_bar" ? four : rev;
}

void BM_GaitEvaluate(benchmark::State& state, const std::string& knee) {
  const sinew::biped::BipedKernels& b = gait_kernels(knee);
  sinew::biped::GaitConfig cfg;
  cfg.speed = 2.2 / 3.6;
  const sinew::biped::GaitProblem prob(b, cfg);
  const Eigen::VectorXd P = sinew::biped::stored_step(knee);
  const bool derivatives = state.range(0) != 0;
  for (auto _ : state) {
    const sinew::biped::GaitEvaluation ev = prob.evaluate(P, derivatives);
    benchmark::DoNotOptimize(ev.criterion);
  }
  state.counters["rows"] = static_cast<double>(prob.evaluate(P, false).in.size());
}

// q, qd, qdd near the stored step's start: the plan's first state plus noise
struct IdStates {
  std::vector<Eigen::VectorXd> q, qd, qdd;
  explicit IdStates(int n) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.3, 0.3), v(-2, 2), a(-10, 10);
    for (int s = 0; s < 64; ++s) {
      Eigen::VectorXd x(n), y(n), z(n);
      for (int i = 0; i < n; ++i) {
        x[i] = u(rng);
        y[i] = v(rng);
        z[i] = a(rng);
      }
      q.push_back(x);
      qd.push_back(y);
      qdd.push_back(z);
    }
  }
};

void BM_InverseDynamics(benchmark::State& state, const std::string& knee) {
  const sinew::KernelModel& k = gait_kernels(knee).kernels();
  const int n = k.nq(), kM = k.require("mass_matrix"), kh = k.require("bias");
  const IdStates st(n);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(n, n);
  Eigen::VectorXd h(n), tau(n);
  int i = 0;
  for (auto _ : state) {
    k.eval(kM, st.q[i].data(), nullptr, nullptr, M.data());
    k.eval(kh, st.q[i].data(), st.qd[i].data(), nullptr, h.data());
    tau.noalias() = M * st.qdd[i];
    tau += h;
    benchmark::DoNotOptimize(tau.data());
    i = (i + 1) & 63;
  }
}

void BM_InverseDynamicsDerivatives(benchmark::State& state, const std::string& knee) {
  const sinew::KernelModel& k = gait_kernels(knee).kernels();
  const int n = k.nq(), kM = k.require("mass_matrix"), kMdq = k.require("mass_matrix_dq"),
            khq = k.require("bias_dq"), khqd = k.require("bias_dqd");
  const IdStates st(n);
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMat M(n, n), Mdq(n * n, n), hq(n, n), hqd(n, n), dq(n, n);
  int i = 0;
  for (auto _ : state) {
    k.eval(kM, st.q[i].data(), nullptr, nullptr, M.data());  // d tau / d qdd
    k.eval(kMdq, st.q[i].data(), nullptr, nullptr, Mdq.data());
    k.eval(khq, st.q[i].data(), st.qd[i].data(), nullptr, hq.data());
    k.eval(khqd, st.q[i].data(), st.qd[i].data(), nullptr, hqd.data());  // d tau / d qd
    // d tau_r / d q_c = sum_j dM_rj/dq_c qdd_j + dh_r/dq_c
    dq = hq;
    for (int r = 0; r < n; ++r)
      for (int j = 0; j < n; ++j) dq.row(r) += st.qdd[i][j] * Mdq.row(r * n + j);
    benchmark::DoNotOptimize(dq.data());
    benchmark::DoNotOptimize(hqd.data());
    benchmark::DoNotOptimize(M.data());
    i = (i + 1) & 63;
  }
}

// one JIT kernel of the gait optimisation's model, alone (the split of the two lines above)
void BM_GaitKernel(benchmark::State& state, const std::string& knee, const std::string& kernel) {
  const sinew::KernelModel& k = gait_kernels(knee).kernels();
  const int id = k.require(kernel), n = k.nq();
  const IdStates st(n);
  std::vector<double> out(static_cast<size_t>(k.shape(id).size()));
  int i = 0;
  for (auto _ : state) {
    k.eval(id, st.q[i].data(), st.qd[i].data(), nullptr, out.data());
    benchmark::DoNotOptimize(out.data());
    i = (i + 1) & 63;
  }
}

}  // namespace

BENCHMARK(BM_CompileFourBarBiped)->Unit(benchmark::kMillisecond)->Iterations(3)->UseRealTime();
BENCHMARK_CAPTURE(BM_FourBar, mass_matrix, std::string("mass_matrix"));
BENCHMARK_CAPTURE(BM_FourBar, bias, std::string("bias"));
BENCHMARK_CAPTURE(BM_FourBar, gravity, std::string("gravity"));
BENCHMARK_CAPTURE(BM_FourBar, constraint_jacobian, std::string("constraint_jacobian"));
BENCHMARK_CAPTURE(BM_FourBar, constraint_bias, std::string("constraint_bias"));
BENCHMARK_CAPTURE(BM_FourBar, contact_jacobian, std::string("contact_jacobian"));
BENCHMARK(BM_FourBarKKT);
BENCHMARK(BM_FourBarImpact);
BENCHMARK_CAPTURE(BM_RevoluteKneeSinew, M, std::string("mass_matrix"));
BENCHMARK_CAPTURE(BM_RevoluteKneeSinew, h, std::string("bias"));
BENCHMARK_CAPTURE(BM_RevoluteKneeMujoco, M, MjWork::FullM);
BENCHMARK_CAPTURE(BM_RevoluteKneeMujoco, h, MjWork::Bias);
BENCHMARK_CAPTURE(BM_RevoluteKneeMujoco, rne_only, MjWork::Rne);

BENCHMARK_CAPTURE(BM_GaitEvaluate, four_bar, std::string("four_bar"))->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_GaitEvaluate, revolute, std::string("revolute"))->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_InverseDynamics, four_bar, std::string("four_bar"));
BENCHMARK_CAPTURE(BM_InverseDynamicsDerivatives, four_bar, std::string("four_bar"));
BENCHMARK_CAPTURE(BM_InverseDynamics, revolute, std::string("revolute"));
BENCHMARK_CAPTURE(BM_InverseDynamicsDerivatives, revolute, std::string("revolute"));
BENCHMARK_CAPTURE(BM_GaitKernel, four_bar_M, std::string("four_bar"), std::string("mass_matrix"));
BENCHMARK_CAPTURE(BM_GaitKernel, four_bar_h, std::string("four_bar"), std::string("bias"));
BENCHMARK_CAPTURE(BM_GaitKernel, four_bar_M_dq, std::string("four_bar"), std::string("mass_matrix_dq"));
BENCHMARK_CAPTURE(BM_GaitKernel, four_bar_h_dq, std::string("four_bar"), std::string("bias_dq"));
BENCHMARK_CAPTURE(BM_GaitKernel, four_bar_h_dqd, std::string("four_bar"), std::string("bias_dqd"));

BENCHMARK_MAIN();
