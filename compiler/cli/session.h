// Opening a spec for a command: load it, open its kernels with sinew::open_model
// (compiler/open_model.h: compiled just in time and cached; the program's linked models are
// not used, so a command always runs the kernels of the spec it is given), and apply --set.
// A --set of a kernel input (a symbolic parameter, F_<cable>, active_<cable>) only changes
// the parameter vector p; a --set of a folded parameter recompiles the spec with the new
// value (the JIT cache keeps one shared object per distinct source) and says so.
#pragma once

#include <iosfwd>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "compiler/pipeline.h"
#include "runtime/checked_eval.h"

namespace CLI {
class App;
}

namespace sinew::cli {

struct Session {
  std::shared_ptr<const Mechanism> mech;  // the spec as loaded, folded --set values applied
  std::shared_ptr<KernelModel> model;     // its kernels (open_model)
  std::vector<double> p;                  // kernel parameters with the --set values applied
};

// dynamics: whether the dynamics kernels are derived (BuildOptions::dynamics); notes: where
// the note on a recompile goes (null: std::cerr).
Session open_session(const std::string& path, const std::map<std::string, double>& set,
                     Backend backend, bool verbose, DynamicsMode dynamics = DynamicsMode::Auto,
                     std::ostream* notes = nullptr);

// The --set assignments that name folded spec parameters (they need a recompile), checked
// against the spec and its kernel parameters (kernel_parameter_names): UserError "--set
// names an unknown parameter" for a name that is neither a spec parameter nor a kernel
// input. Kernel inputs are left out.
std::map<std::string, double> folded_assignments(const Mechanism& mech,
                                                 const std::map<std::string, double>& set);

// Row and column names of every kernel and the cable names, for checked evaluation
// (runtime/checked_eval.h), from the model's description (the ABI).
ModelLabels labels_of(const KernelModel& model);

// Warnings for a configuration on a lift-off switch: every wrap (cable_wrap_angles, models
// with a wrap: when_touching) whose angle is within tol rad of 0, where the cable is about
// to leave or meet its pulley and the length's curvature (the stiffness) jumps. Empty for
// models without the kernel or with a non-finite angle.
std::vector<std::string> switch_warnings(const Session& s, const std::vector<double>& q,
                                         const std::vector<double>& p, double tol = 1e-6);

// ---- sinew eval (cmd_eval.cpp) ----------------------------------------------------------
// The command line of `sinew eval`, split from running it so that the argument fuzzer
// (fuzz/fuzz_eval_args.cpp) can drive the same parsing and checks on a fixed model.
struct EvalArgs {
  std::string spec, kernel, q, qd;
  std::string dynamics = "auto";  // --dynamics auto|on|off
  std::vector<std::string> set;
  bool json = false, interpreted = false, unchecked = false;
};

// Declares eval's positionals and options on `sub` (the `eval` subcommand, or a bare app).
void add_eval_options(CLI::App& sub, EvalArgs& args);

// The checked inputs of one evaluation: the kernel index, q and qd (nq each). UserError
// naming the option: unknown kernel (listing the known ones), missing --q, a --q or --qd that
// is not nq finite numbers.
struct EvalInputs {
  int kernel = -1;
  std::vector<double> q, qd;
};
EvalInputs eval_inputs(const EvalArgs& args, const KernelModel& m);

// Evaluates and prints (text or --json) to out, the backend line to err; returns the exit
// status: 0, or 3 when the kernel has no value at q (NaN/Inf: the DomainError's message,
// naming the entry, the cable and the configuration, goes to err) unless --unchecked.
int run_eval(const EvalArgs& args, const Session& s, std::ostream& out, std::ostream& err);

}  // namespace sinew::cli
