// sinew eval SPEC KERNEL --q ... : evaluate one kernel of any spec at a configuration.
// Backend: the generated C++ compiled on the fly (JIT, cached) by default; --interpreted
// evaluates the same expressions with GiNaC instead. The backend is printed on stderr.
// The evaluation is checked (runtime/checked_eval.h): a NaN or Inf entry is reported with
// the entry, the cable whose geometry fails and the configuration, exit status 3;
// --unchecked prints the values as they are.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compiler/cli/cli_util.h"
#include "compiler/cli/commands.h"
#include "compiler/cli/session.h"
#include "compiler/open_model.h"

namespace sinew::cli {

namespace {

std::vector<double> vector_arg(const EvalArgs& o, const std::string& text, const std::string& flag,
                               const KernelModel& m) {
  std::vector<double> v = parse_vector(text, flag);
  if (static_cast<int>(v.size()) != m.nq()) {
    std::string names;
    for (int i = 0; i < m.nq(); ++i) names += (i ? "," : "") + m.q_names()[i];
    throw UserError({}, flag, "kernel '" + o.kernel + "' of model '" + m.name() + "' expects " +
                                  std::to_string(m.nq()) + " values (" + names + "), got " +
                                  std::to_string(v.size()),
                    "give " + flag + " as " + std::to_string(m.nq()) +
                        " comma-separated numbers");
  }
  return v;
}

}  // namespace

void add_eval_options(CLI::App& sub, EvalArgs& o) {
  sub.add_option("spec", o.spec, "spec file (YAML)")->required();
  sub.add_option("kernel", o.kernel, "kernel name, e.g. potential_hessian")->required();
  sub.add_option("--q", o.q, "coordinates, comma-separated (rad, m)");
  sub.add_option("--qd", o.qd, "velocities, comma-separated (for velocity kernels)");
  sub.add_option("--set", o.set, "name=value for a parameter (repeatable)");
  sub.add_flag("--json", o.json, "print {\"kernel\", \"shape\", \"value\"}");
  sub.add_flag("--interpreted", o.interpreted,
               "evaluate with GiNaC instead of the JIT-compiled generated code");
  add_dynamics_option(sub, o.dynamics);
  sub.add_flag("--unchecked", o.unchecked,
               "print NaN or Inf entries instead of reporting the configuration as infeasible");
}

EvalInputs eval_inputs(const EvalArgs& o, const KernelModel& m) {
  EvalInputs in;
  in.kernel = m.find(o.kernel);
  if (in.kernel < 0) throw unknown_kernel(m, o.kernel, "--dynamics on");
  if (o.q.empty())
    throw UserError({}, "--q", "a configuration is required", "for example --q 0,0,0,0");
  in.q = vector_arg(o, o.q, "--q", m);
  in.qd.assign(m.nq(), 0.0);
  if (!o.qd.empty()) in.qd = vector_arg(o, o.qd, "--qd", m);
  return in;
}

int run_eval(const EvalArgs& o, const Session& s, std::ostream& out, std::ostream& err) {
  const KernelModel& m = *s.model;
  const EvalInputs in = eval_inputs(o, m);
  const KernelShape sh = m.shape(in.kernel);
  std::vector<double> value(sh.size());
  if (o.unchecked) {
    m.eval(in.kernel, in.q.data(), in.qd.data(), s.p.data(), value.data());
  } else {
    const ModelLabels labels = labels_of(m);
    // qd only where it is an input, so a domain error of a static kernel does not list it
    const std::vector<KernelDescription>& kd = m.description().kernels;
    const bool reads_qd = in.kernel >= static_cast<int>(kd.size()) ||
                          (kd[static_cast<size_t>(in.kernel)].reads & SINEW_READS_QD) != 0;
    const double* qd = !o.qd.empty() || reads_qd ? in.qd.data() : nullptr;
    try {
      eval_checked(m, in.kernel, in.q.data(), qd, s.p.data(), value.data(), &labels);
    } catch (const DomainError& e) {
      err << "sinew: " << m.name() << "." << o.kernel << " (" << m.backend() << ")\n";
      err << "sinew: no value: " << e.what() << "\n";
      return 3;
    }
  }
  err << "sinew: " << m.name() << "." << o.kernel << " (" << m.backend() << ")\n";
  const std::vector<std::string> warnings = switch_warnings(s, in.q, s.p);
  for (const std::string& w : warnings) err << "sinew: warning: " << w << '\n';

  if (o.json) {
    nlohmann::json v;
    if (sh.cols == 1) {
      v = value;
    } else {
      v = nlohmann::json::array();
      for (int r = 0; r < sh.rows; ++r)
        v.push_back(std::vector<double>(value.begin() + r * sh.cols,
                                        value.begin() + (r + 1) * sh.cols));
    }
    nlohmann::json j = {{"kernel", o.kernel}, {"shape", {sh.rows, sh.cols}}, {"value", v}};
    if (!warnings.empty()) j["warnings"] = warnings;
    out << j.dump() << '\n';
    return 0;
  }
  const auto precision = out.precision(12);
  for (int r = 0; r < sh.rows; ++r) {
    for (int c = 0; c < sh.cols; ++c) out << (c ? "  " : "") << value[r * sh.cols + c];
    out << '\n';
  }
  out.precision(precision);
  return 0;
}

Command add_eval(CLI::App& app) {
  auto o = std::make_shared<EvalArgs>();
  CLI::App* sub = app.add_subcommand("eval", "evaluate a kernel of a spec");
  add_eval_options(*sub, *o);
  return {sub, [o] {
            const Session s = open_session(o->spec, parse_assignments(o->set, "--set"),
                                           o->interpreted ? Backend::Interpreted : Backend::Jit,
                                           false, dynamics_mode(o->dynamics));
            return run_eval(*o, s, std::cout, std::cerr);
          }};
}

}  // namespace sinew::cli
