// sinew verify SPEC [--states N] [--seed S] [--json]: every kernel of the spec's compiled
// model (JIT) at N random states within the joint ranges, against the interpreted GiNaC
// path, its derivatives against central differences and the identities of
// runtime/verify/verify.h; a table of the largest error per kernel and check (or JSON),
// exit status 1 when a check fails (docs/verify.md).
#include <iostream>
#include <memory>

#include "compiler/cli/analyses.h"
#include "compiler/cli/cli_util.h"
#include "compiler/cli/commands.h"
#include "compiler/cli/session.h"
#include "compiler/mechanism/mechanism.h"
#include "compiler/open_model.h"
#include "compiler/verify_options.h"
#include "runtime/verify/verify.h"

namespace sinew::cli {

VerifyReport run_verify(const Session& s, int states, uint64_t seed, DynamicsMode dynamics) {
  OpenOptions interpreted_opt;
  interpreted_opt.backend = Backend::Interpreted;
  interpreted_opt.compile.build.dynamics = dynamics;
  const std::shared_ptr<KernelModel> reference = open_model(*s.mech, interpreted_opt);
  VerifyOptions opt;
  opt.states = states;
  opt.seed = seed;
  opt.p = s.p;
  opt.reference = reference.get();
  set_verify_ranges(*s.mech, s.model->nq(), opt);
  return verify_model(*s.model, opt);
}

Command add_verify(CLI::App& app) {
  struct Opts {
    std::string spec;
    int states = 8;
    uint64_t seed = 1;
    bool json = false;
    std::string dynamics = "auto";
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub =
      app.add_subcommand("verify",
                         "check every kernel at random states: against the interpreted GiNaC path, "
                         "derivatives against central differences, and the identities");
  sub->add_option("spec", o->spec, "spec file (YAML)")->required();
  sub->add_option("--states", o->states, "random states (q, qd) to check at (default 8)")
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", o->seed, "seed of the random states (default 1)");
  sub->add_flag("--json", o->json, "print the report as JSON instead of a table");
  add_dynamics_option(*sub, o->dynamics);
  return {
      sub, [o] {
        const DynamicsMode dynamics = dynamics_mode(o->dynamics);
        const Session s = open_session(o->spec, {}, Backend::Jit, false, dynamics);
        const VerifyReport r = run_verify(s, o->states, o->seed, dynamics);
        if (o->json) {
          std::cout << r.json().dump(2) << "\n";
        } else {
          std::cout << "model " << r.model << ": " << r.states << " states (seed " << r.seed
                    << "), " << s.model->backend() << " against interpreted (GiNaC)\n"
                    << r.table();
          int failed = 0;
          for (const VerifyRow& row : r.rows) failed += row.pass() ? 0 : 1;
          std::cout << (failed ? std::to_string(failed) + " checks FAILED" : "all checks passed")
                    << " (" << r.rows.size() << " checks)\n";
        }
        return r.ok() ? 0 : 1;
      }};
}

}  // namespace sinew::cli
