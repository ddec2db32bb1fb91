// libFuzzer harness for `sinew eval`'s command line (docs/fuzzing.md). The input is split
// into arguments at newlines (and NUL bytes): one argv entry per line, as after the word
// `eval`. They go through the command's own option declarations (add_eval_options, CLI11),
// --set parsing (parse_assignments, folded_assignments), the kernel / --q / --qd checks
// (eval_inputs) and a checked evaluation (run_eval) on a fixed small model compiled once
// (kSpec below, interpreted backend). The SPEC positional is parsed but not opened, and a
// --set of a folded parameter is checked but not recompiled (the spec fuzzer covers the
// front end).
//
// Allowed outcomes: success, CLI::ParseError (CLI11 reports it, exit status from
// app.exit), sinew::UserError with a hint (exit status 1) and exit status 3 (a domain error
// at that configuration, reported by run_eval). Anything else is a finding.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <string>
#include <typeinfo>
#include <vector>

#include "compiler/cli/cli_util.h"
#include "compiler/cli/session.h"
#include "compiler/codegen/interpret.h"
#include "compiler/model/derive.h"

namespace {

// A two-link leg with a pulley at the knee and an elastic cable: r (symbolic) large makes
// the cable's end point fall inside the pulley, so NaN geometry is reachable from --set. The
// actuated hip gives it the dynamics kernels too (mass_matrix, bias, ...).
const char* const kSpec = R"(model: fuzz_eval
parameters:
  r: {value: 0.01, symbolic: true}
  K: {value: 1000, symbolic: true}
  l: 0.05
bodies:
  - name: a
    parent: ground
    joint: {name: q1, actuated: true}
    mass: 0.1
    com: [0, l/2]
  - name: b
    parent: a
    joint: {name: q2, at: [0, l]}
    mass: 0.1
    com: [0, l/2]
    inertia: 1e-5
    points: {tip: [0, l]}
pulleys:
  - {name: knee, body: a, center: [0, l], radius: r}
cables:
  - name: c
    path: [{attach: ground, at: [0.02, 0]}, {pulley: knee, side: right}, {point: tip}]
    model: {elastic: {stiffness: K, rest_length: 0.08}}
)";

sinew::cli::Session make_session() {
  sinew::cli::Session s;
  s.mech = std::make_shared<sinew::Mechanism>(sinew::parse_mechanism(kSpec, "fuzz_eval.yaml"));
  s.model = std::make_shared<sinew::InterpretedModel>(
      sinew::derive_kernels(sinew::build_model(*s.mech)));
  s.p = s.model->p_defaults();
  return s;
}

[[noreturn]] void finding(const std::string& what, const std::vector<std::string>& args) {
  std::fprintf(stderr, "fuzz_eval_args: FINDING: %s\n--- arguments ---\n", what.c_str());
  for (const auto& a : args) std::fprintf(stderr, "[%s]\n", a.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return -1;
  static const sinew::cli::Session base = make_session();
  std::vector<std::string> args{"eval"};
  std::string cur;
  for (size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n' || c == '\0') {
      args.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!cur.empty()) args.push_back(cur);
  if (args.size() > 64) return -1;
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());

  std::ostream null(nullptr);
  try {
    CLI::App app{"sinew eval (fuzz)"};
    sinew::cli::EvalArgs o;
    sinew::cli::add_eval_options(app, o);
    app.parse(static_cast<int>(argv.size()), argv.data());
    const auto set = sinew::cli::parse_assignments(o.set, "--set");
    sinew::cli::folded_assignments(*base.mech, set);  // checks the names; no recompile here
    sinew::cli::Session s = base;
    for (const auto& [name, value] : set) {
      const int i = s.model->find_param(name);
      if (i >= 0) s.p[i] = value;
    }
    const int status = sinew::cli::run_eval(o, s, null, null);
    if (status != 0 && status != 3) finding("exit status " + std::to_string(status), args);
  } catch (const CLI::ParseError&) {
  } catch (const sinew::UserError& e) {
    if (e.hint().empty() || e.message().empty())
      finding(std::string("UserError without message or hint: ") + e.what(), args);
  } catch (const std::exception& e) {
    finding(std::string("exception ") + typeid(e).name() + ": " + e.what(), args);
  } catch (...) {
    finding("non-standard exception", args);
  }
  return 0;
}
