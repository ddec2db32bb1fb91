// sinew eval SPEC KERNEL --q ... : evaluate one kernel of any spec at a configuration.
// Backend: the generated C++ compiled on the fly (JIT, cached) by default; --interpreted
// evaluates the same expressions with GiNaC instead. The backend is printed on stderr.
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "compiler/cli/cli_util.h"
#include "compiler/cli/commands.h"
#include "compiler/cli/session.h"

namespace sinew::cli {

namespace {

struct Opts {
  std::string spec, kernel, q, qd;
  std::vector<std::string> set;
  bool json = false, interpreted = false;
};

std::vector<double> vector_arg(const Opts& o, const std::string& text, const std::string& flag,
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

int run(const Opts& o) {
  Session s = open_session(o.spec, parse_assignments(o.set, "--set"),
                           o.interpreted ? Backend::Interpreted : Backend::Jit, false);
  const KernelModel& m = *s.model;
  const int k = m.find(o.kernel);
  if (k < 0) {
    std::string known;
    for (int i = 0; i < m.nkernels(); ++i) known += (i ? ", " : "") + m.kernel_name(i);
    throw UserError({}, "kernel '" + o.kernel + "'", "model '" + m.name() + "' has no such kernel",
                    "known kernels: " + known);
  }
  if (o.q.empty())
    throw UserError({}, "--q", "a configuration is required", "for example --q 0,0,0,0");
  const std::vector<double> q = vector_arg(o, o.q, "--q", m);
  std::vector<double> qd(m.nq(), 0.0);
  if (!o.qd.empty()) qd = vector_arg(o, o.qd, "--qd", m);
  const KernelShape sh = m.shape(k);
  std::vector<double> out(sh.size());
  m.eval(k, q.data(), qd.data(), s.p.data(), out.data());
  std::cerr << "sinew: " << m.name() << "." << o.kernel << " (" << m.backend() << ")\n";

  if (o.json) {
    nlohmann::json value;
    if (sh.cols == 1) {
      value = out;
    } else {
      value = nlohmann::json::array();
      for (int r = 0; r < sh.rows; ++r)
        value.push_back(std::vector<double>(out.begin() + r * sh.cols,
                                            out.begin() + (r + 1) * sh.cols));
    }
    nlohmann::json j = {{"kernel", o.kernel}, {"shape", {sh.rows, sh.cols}}, {"value", value}};
    std::cout << j.dump() << '\n';
    return 0;
  }
  std::cout << std::setprecision(12);
  for (int r = 0; r < sh.rows; ++r) {
    for (int c = 0; c < sh.cols; ++c) std::cout << (c ? "  " : "") << out[r * sh.cols + c];
    std::cout << '\n';
  }
  return 0;
}

}  // namespace

Command add_eval(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("eval", "evaluate a kernel of a spec");
  sub->add_option("spec", o->spec, "spec file (YAML)")->required();
  sub->add_option("kernel", o->kernel, "kernel name, e.g. potential_hessian")->required();
  sub->add_option("--q", o->q, "coordinates, comma-separated (rad, m)");
  sub->add_option("--qd", o->qd, "velocities, comma-separated (for velocity kernels)");
  sub->add_option("--set", o->set, "name=value for a parameter (repeatable)");
  sub->add_flag("--json", o->json, "print {\"kernel\", \"shape\", \"value\"}");
  sub->add_flag("--interpreted", o->interpreted,
                "evaluate with GiNaC instead of the JIT-compiled generated code");
  return {sub, [o] { return run(*o); }};
}

}  // namespace sinew::cli
