// What the Python module (sinew_python.cpp) sees of Sinew: a spec opened as the program opens
// it (compiler/cli/session.h: its kernels JIT-compiled by sinew::open_model, names and shapes
// from the model's ABI description), checked and batched evaluation, the dynamics, and the
// program's analyses run in-process on the same kernels (compiler/cli/analyses.h: the
// functions the commands call, so the same options, JSON documents and messages). Plain C++
// types and JSON only, so that the pybind11 translation unit does not parse GiNaC or Eigen;
// every error leaves here as a python::Error carrying the message the program prints.
#pragma once

#include <cstddef>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace sinew::python {

class Error : public std::runtime_error {
 public:
  // user: a user error (a bad spec, name or size; exit status 1 of the program);
  // domain: a kernel has no value at the state (exit status 3); other: anything else (2).
  enum class Kind { User, Domain, Other };
  Error(Kind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

struct KernelDesc {
  std::string name, doc;
  int rows = 0, cols = 0;
  std::vector<std::string> row_names, col_names;
  bool uses_qd = false;
};

struct Session;  // the compiled spec and its kernels (python_model.cpp)

class Model {
 public:
  // set: parameter overrides (kernel inputs change p; folded parameters recompile, as
  // `--set` of the program); dynamics: "auto", "on" or "off" (`sinew compile --dynamics`).
  Model(const std::string& spec, const std::map<std::string, double>& set,
        const std::string& dynamics, bool interpreted);
  ~Model();

  const std::string& spec() const { return spec_; }
  const std::string& name() const;
  std::string backend() const;
  int nq() const;
  int np() const;
  const std::vector<std::string>& q_names() const;
  const std::vector<std::string>& p_names() const;
  const std::vector<double>& p() const;  // the defaults with `set` applied
  const std::vector<KernelDesc>& kernels() const { return kernels_; }
  // index of a kernel; Error(User) listing the known kernels
  int kernel(const std::string& name) const;
  // p with the named entries replaced; Error(User) for an unknown name
  std::vector<double> with_params(const std::map<std::string, double>& values) const;

  // One state, checked like `sinew eval`: Error(Domain) with the program's message for a
  // NaN or Inf entry. qd may be null for kernels that do not use it.
  void eval(int k, const double* q, const double* qd, const double* p, double* out) const;
  // n states (row-major n x nq; qd null or n x nq), out n x rows*cols, on `threads` threads
  // (0: one per hardware thread). Unchecked: an entry without a value is NaN.
  void eval_batch(int k, size_t n, const double* q, const double* qd, const double* p,
                  double* out, unsigned threads) const;

  // The program's analyses on this model, their options as the command line spells them
  // (cable "NAME=LENGTH", a configuration "0.1,0.2", ...): the document `sinew <command>
  // --json` prints. A solve that does not converge returns its document ("valid": false);
  // Error with the program's message where the program prints none.
  nlohmann::json equilibrium(const std::vector<std::string>& cable, const std::string& guess,
                             bool respect_ranges) const;
  nlohmann::json stability(const std::string& q, const std::string& order,
                           const std::vector<std::string>& stiffness, bool respect_ranges) const;
  nlohmann::json sweep(const std::string& vary, const std::vector<std::string>& cable,
                       const std::string& guess, const std::vector<std::string>& stiffness,
                       const std::string& method, bool respect_ranges) const;
  nlohmann::json verify(int states, unsigned long long seed) const;

  // The dynamics (runtime/dynamics/), results as JSON objects; contacts by name.
  nlohmann::json forward_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                  const std::vector<double>& tau, const std::vector<double>& p,
                                  const std::vector<std::string>& contacts) const;
  nlohmann::json inverse_dynamics(const std::vector<double>& q, const std::vector<double>& qd,
                                  const std::vector<double>& qdd, const std::vector<double>& p,
                                  const std::vector<std::string>& actuated,
                                  const std::vector<std::string>& contacts) const;
  // The document of `sinew simulate --json` (the spec's joint ranges as stops), at the given
  // output times, p and constant generalized forces tau (empty: none).
  nlohmann::json simulate(const std::vector<double>& q0, const std::vector<double>& qd0,
                          const std::vector<double>& times, const std::vector<double>& tau,
                          const std::vector<double>& p, const std::vector<std::string>& contacts,
                          double rtol, double atol) const;

 private:
  std::string spec_;
  std::unique_ptr<Session> s_;
  std::vector<KernelDesc> kernels_;
};

// `sinew <args>` with stdout and stderr captured; returns the exit status (sinew.run).
int run_program(const std::vector<std::string>& args, std::string& out, std::string& err);
// The path of the program: $SINEW_EXE, else found next to the module (build tree, prefix).
std::string program();

}  // namespace sinew::python
