#include "python/python_model.h"

#include <dlfcn.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "compiler/cli/analyses.h"
#include "compiler/cli/session.h"
#include "compiler/diagnostics.h"
#include "compiler/model/symbolic_model.h"
#include "compiler/open_model.h"
#include "runtime/checked_eval.h"
#include "runtime/dynamics/dynamic_model.h"
#include "runtime/dynamics/forward_dynamics.h"
#include "runtime/dynamics/inverse_dynamics.h"
#include "runtime/dynamics/simulate.h"
#include "runtime/parallel_for.h"

namespace sinew::python {

struct Session {
  cli::Session cli;  // the spec, its kernels and p, as the program opens them
  std::map<std::string, double> set;
  DynamicsMode mode = DynamicsMode::On;
  ModelLabels labels;
  std::unique_ptr<DynamicModel> dynamics;  // null when the model has no mass_matrix / bias
  std::string dynamics_error;              // why, for the message
  // the static analyses' view of the same kernels, made at the first static analysis
  std::unique_ptr<cli::StaticSession> statics;
};

namespace {

// Runs f, turning the compiler's and the runtime's exceptions into Errors with the message
// the program prints for them (compiler/cli/program.cpp).
template <class F>
auto translated(F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const Error&) {
    throw;
  } catch (const UserError& e) {
    throw Error(Error::Kind::User, e.what());
  } catch (const DomainError& e) {
    throw Error(Error::Kind::Domain, std::string("sinew: no value: ") + e.what());
  } catch (const std::invalid_argument& e) {
    throw Error(Error::Kind::User, std::string("sinew: error: ") + e.what());
  } catch (const std::exception& e) {
    throw Error(Error::Kind::Other, std::string("sinew: error: ") + e.what());
  }
}

Eigen::VectorXd vec(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
std::vector<double> std_vec(const Eigen::VectorXd& v) { return {v.data(), v.data() + v.size()}; }

const DynamicModel& dynamics_of(const Session& s) {
  if (!s.dynamics)
    throw Error(Error::Kind::User, "sinew: error: model '" + s.cli.model->name() +
                                       "' has no dynamics (" + s.dynamics_error +
                                       "): open it with dynamics=\"on\"");
  return *s.dynamics;
}

void check_size(const std::vector<double>& v, int n, const std::string& what) {
  if (static_cast<int>(v.size()) != n)
    throw Error(Error::Kind::User, "sinew: error: " + what + " has " + std::to_string(v.size()) +
                                       " values, the model expects " + std::to_string(n));
}

// The static analyses' view of the model, made once (the GIL serialises the calls that make it).
const cli::StaticSession& statics_of(const Model& m, Session& s) {
  if (!s.statics)
    s.statics = std::make_unique<cli::StaticSession>(cli::static_session(s.cli, s.set, m.spec()));
  return *s.statics;
}

nlohmann::json forces_json(const DynamicModel& d, const std::vector<ContactForce>& forces) {
  nlohmann::json a = nlohmann::json::array();
  for (const ContactForce& f : forces)
    a.push_back({{"contact", d.contact_name(f.contact)},
                 {"force", std_vec(f.force)},
                 {"normal", f.normal}});
  return a;
}

}  // namespace

Model::Model(const std::string& spec, const std::map<std::string, double>& set,
             const std::string& dynamics, bool interpreted)
    : spec_(spec), s_(std::make_unique<Session>()) {
  translated([&] {
    if (dynamics == "on")
      s_->mode = DynamicsMode::On;
    else if (dynamics == "off")
      s_->mode = DynamicsMode::Off;
    else if (dynamics == "auto")
      s_->mode = DynamicsMode::Auto;
    else
      throw Error(Error::Kind::User, "sinew: error: dynamics=\"" + dynamics +
                                         "\": give \"auto\", \"on\" or \"off\"");
    // set: a kernel input changes p, a folded spec parameter recompiles (the program's --set;
    // its note on the recompile is not printed)
    std::ostringstream notes;
    s_->cli = cli::open_session(spec, set, interpreted ? Backend::Interpreted : Backend::Jit, false,
                                s_->mode, &notes);
    s_->set = set;
    // everything else from what the model says about itself (the ABI), as every analysis
    const ModelDescription& d = s_->cli.model->description();
    for (const KernelDescription& k : d.kernels) {
      kernels_.push_back({k.name, k.doc, k.rows, k.cols, k.row_names, k.col_names,
                          (k.reads & SINEW_READS_QD) != 0});
      s_->labels.kernels[k.name] = KernelLabels{k.row_names, k.col_names};
    }
    s_->labels.cables = d.cable_names;
    try {
      const KernelModel& k = *s_->cli.model;
      s_->dynamics = std::make_unique<DynamicModel>(k, dynamic_model_info(k));
    } catch (const std::exception& e) {
      s_->dynamics_error = e.what();
    }
    return 0;
  });
}

Model::~Model() = default;

const std::string& Model::name() const { return s_->cli.model->name(); }
std::string Model::backend() const { return s_->cli.model->backend(); }
int Model::nq() const { return s_->cli.model->nq(); }
int Model::np() const { return s_->cli.model->np(); }
const std::vector<std::string>& Model::q_names() const { return s_->cli.model->q_names(); }
const std::vector<std::string>& Model::p_names() const { return s_->cli.model->p_names(); }
const std::vector<double>& Model::p() const { return s_->cli.p; }

int Model::kernel(const std::string& name) const {
  const int k = s_->cli.model->find(name);
  if (k >= 0) return k;
  // the message of `sinew eval`
  throw Error(Error::Kind::User, unknown_kernel(*s_->cli.model, name, "dynamics=\"on\"").what());
}

std::vector<double> Model::with_params(const std::map<std::string, double>& values) const {
  std::vector<double> p = s_->cli.p;
  for (const auto& [n, v] : values) {
    const int i = s_->cli.model->find_param(n);
    if (i < 0)
      throw Error(Error::Kind::User, "sinew: error: model '" + name() +
                                         "' has no kernel parameter '" + n +
                                         "'; its parameters: " + join_names(p_names()));
    p[i] = v;
  }
  return p;
}

void Model::eval(int k, const double* q, const double* qd, const double* p, double* out) const {
  translated([&] {
    eval_checked(*s_->cli.model, k, q, qd, p, out, &s_->labels);
    return 0;
  });
}

void Model::eval_batch(int k, size_t n, const double* q, const double* qd, const double* p,
                       double* out, unsigned threads) const {
  const KernelModel& m = *s_->cli.model;
  const size_t nq = static_cast<size_t>(m.nq()), size = static_cast<size_t>(m.shape(k).size());
  // blocks of states per task: one atomic increment per block, not per state
  const size_t block = 256, blocks = (n + block - 1) / block;
  parallel_for(blocks, threads, [&](size_t b) {
    for (size_t i = b * block; i < std::min(n, (b + 1) * block); ++i)
      m.eval(k, q + i * nq, qd ? qd + i * nq : nullptr, p, out + i * size);
  });
}

// The program next to this module: $SINEW_EXE when set, else <dir>/../sinew (the build tree:
// build/python/sinew*.so, build/sinew) or <dir>/../../../bin/sinew (installed:
// P/lib/python3.X/site-packages/, P/bin/sinew).
std::string program() {
  if (const char* e = std::getenv("SINEW_EXE"); e && *e) return e;
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&run_program), &info) && info.dli_fname) {
    const std::filesystem::path dir = std::filesystem::absolute(info.dli_fname).parent_path();
    for (const auto& p : {dir / ".." / "sinew", dir / ".." / ".." / ".." / "bin" / "sinew"})
      if (access(p.c_str(), X_OK) == 0) return std::filesystem::weakly_canonical(p).string();
  }
  throw Error(Error::Kind::Other,
              "sinew: error: the sinew program is not next to the Python module (looked for "
              "../sinew and ../../../bin/sinew from its folder): set SINEW_EXE to its path");
}

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

int run_program(const std::vector<std::string>& args, std::string& out, std::string& err) {
  const std::string exe = program();
  char out_path[] = "/tmp/sinew-py-out-XXXXXX", err_path[] = "/tmp/sinew-py-err-XXXXXX";
  const int out_fd = mkstemp(out_path), err_fd = mkstemp(err_path);
  if (out_fd < 0 || err_fd < 0) throw Error(Error::Kind::Other, "sinew: error: no scratch file");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out_fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
  std::vector<char*> argv = {const_cast<char*>(exe.c_str())};
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, exe.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  int status = 0;
  if (spawned == 0) waitpid(pid, &status, 0);
  close(out_fd);
  close(err_fd);
  out = slurp(out_path);
  err = slurp(err_path);
  unlink(out_path);
  unlink(err_path);
  if (spawned != 0) throw Error(Error::Kind::Other, "sinew: error: cannot run " + exe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 2;
}

nlohmann::json Model::equilibrium(const std::vector<std::string>& cable, const std::string& guess,
                                  bool respect_ranges) const {
  return translated([&] {
    const cli::StaticSession& s = statics_of(*this, *s_);
    std::ostringstream notes;  // the program's notes on stderr; the document has its warnings
    return cli::equilibrium_json(s, cli::run_equilibrium(s, {cable, guess, respect_ranges}, notes));
  });
}

nlohmann::json Model::stability(const std::string& q, const std::string& order,
                                const std::vector<std::string>& stiffness,
                                bool respect_ranges) const {
  return translated([&] {
    std::ostringstream notes;
    return cli::run_stability(statics_of(*this, *s_), {q, order, stiffness, respect_ranges}, notes);
  });
}

nlohmann::json Model::sweep(const std::string& vary, const std::vector<std::string>& cable,
                            const std::string& guess, const std::vector<std::string>& stiffness,
                            const std::string& method, bool respect_ranges) const {
  return translated([&] {
    cli::check_vary(vary);  // before the first static analysis opens its view, as the program
    std::ostringstream notes;
    cli::SweepArgs a;
    a.vary = vary;
    a.guess = guess;
    a.method = method.empty() ? "auto" : method;
    a.cable = cable;
    a.stiffness = stiffness;
    a.respect_ranges = respect_ranges;
    cli::SweepRun run = cli::run_sweep(statics_of(*this, *s_), a, notes);
    if (!run.failure.empty()) throw Error(Error::Kind::Domain, run.failure);
    return std::move(run.doc);
  });
}

nlohmann::json Model::verify(int states, unsigned long long seed) const {
  return translated([&] {
    if (states < 1)
      throw Error(Error::Kind::User, "sinew: error: states: give a positive number of states");
    return cli::run_verify(s_->cli, states, seed, s_->mode).json();
  });
}

nlohmann::json Model::forward_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                       const std::vector<double>& tau, const std::vector<double>& p,
                                       const std::vector<std::string>& contacts) const {
  return translated([&] {
    const DynamicModel& d = dynamics_of(*s_);
    check_size(q, nq(), "q");
    check_size(qd, nq(), "qd");
    check_size(tau, nq(), "tau");
    const ForwardDynamics f = sinew::forward_dynamics(d, vec(q), vec(qd), vec(tau), vec(p),
                                                      cli::contacts_by_name(d, contacts));
    return nlohmann::json{{"qdd", std_vec(f.qdd)},
                          {"loop_forces", std_vec(f.loop_forces)},
                          {"contact_forces", forces_json(d, f.contact_forces)},
                          {"constraint_rows", f.constraint_rows},
                          {"rank", f.rank},
                          {"constraint_residual", f.constraint_residual}};
  });
}

nlohmann::json Model::inverse_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                       const std::vector<double>& qdd, const std::vector<double>& p,
                                       const std::vector<std::string>& actuated,
                                       const std::vector<std::string>& contacts) const {
  return translated([&] {
    const DynamicModel& d = dynamics_of(*s_);
    check_size(q, nq(), "q");
    check_size(qd, nq(), "qd");
    check_size(qdd, nq(), "qdd");
    // actuated coordinates by name; none given: the model's actuation_matrix, else all
    Eigen::MatrixXd B;
    if (!actuated.empty()) {
      std::vector<int> idx;
      for (const std::string& n : actuated) idx.push_back(d.coordinate(n));
      B = selection_matrix(nq(), idx);
    } else if (d.has_actuation_matrix()) {
      B = d.actuation_matrix(vec(q), vec(p));
    } else {
      B = Eigen::MatrixXd::Identity(nq(), nq());
    }
    const InverseDynamics r = sinew::inverse_dynamics(d, vec(q), vec(qd), vec(qdd), vec(p), B,
                                                      cli::contacts_by_name(d, contacts));
    return nlohmann::json{{"u", std_vec(r.u)},
                          {"tau", std_vec(r.tau)},
                          {"loop_forces", std_vec(r.loop_forces)},
                          {"contact_forces", forces_json(d, r.contact_forces)},
                          {"unknowns", r.unknowns},
                          {"rank", r.rank},
                          {"residual", r.residual},
                          {"constraint_residual", r.constraint_residual},
                          {"exact", r.exact},
                          {"message", r.message}};
  });
}

nlohmann::json Model::simulate(const std::vector<double>& q0, const std::vector<double>& qd0,
                               const std::vector<double>& times, const std::vector<double>& tau,
                               const std::vector<double>& p,
                               const std::vector<std::string>& contacts, double rtol,
                               double atol) const {
  return translated([&] {
    const DynamicModel& d = dynamics_of(*s_);
    check_size(q0, nq(), "q0");
    check_size(qd0, nq(), "qd0");
    const Mechanism& mech = *s_->cli.mech;
    const SimulationOptions opt = cli::simulate_options(mech, rtol, atol);
    Controller control;
    if (!tau.empty()) {
      check_size(tau, nq(), "tau");
      const Eigen::VectorXd t = vec(tau);
      control = [t](double, const Eigen::VectorXd&, const Eigen::VectorXd&) { return t; };
    }
    const Trajectory tr = sinew::simulate(d, vec(q0), vec(qd0), vec(p),
                                          cli::contacts_by_name(d, contacts), times, opt, control);
    return cli::simulation_json(mech, d, tr);
  });
}

}  // namespace sinew::python
