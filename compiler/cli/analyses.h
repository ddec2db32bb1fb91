// The analyses of the sinew program as functions of an opened spec: what `sinew
// equilibrium`, `stability`, `sweep`, `simulate` and `verify` compute and the JSON documents
// they print (docs/cli.md). The commands (cmd_*.cpp) add the option parsing, the text output
// and the exit status; the Python module (python/python_model.cpp) calls the same functions,
// so both give the same fields, the same numbers and the same messages.
// The options are the commands' own, spelled as on the command line (the strings are parsed
// here: an error is a UserError naming the option); the notes and warnings the program prints
// on stderr go to `notes`.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "compiler/cli/static_session.h"
#include "runtime/analysis/continuation.h"
#include "runtime/dynamics/simulate.h"
#include "runtime/verify/verify.h"

namespace sinew::cli {

// Exit status of an analysis that ran but has no valid answer: no equilibrium, a sweep or a
// run that stopped early (the program's status 3, as a DomainError).
constexpr int kNoResult = 3;

// ---- sinew equilibrium (cmd_equilibrium.cpp) -----------------------------------------------
struct EquilibriumArgs {
  std::vector<std::string> cable;  // --cable NAME=LENGTH
  std::string guess;               // --guess, comma-separated ("": reference_q)
  bool respect_ranges = false;     // --respect-ranges
};
// The reviewed equilibrium (review_equilibrium); its document is equilibrium_json(s, r).
EquilibriumResult run_equilibrium(const StaticSession& s, const EquilibriumArgs& a,
                                  std::ostream& notes);

// ---- sinew stability (cmd_stability.cpp) ---------------------------------------------------
struct StabilityArgs {
  std::string q, order;                // --q (required), --order
  std::vector<std::string> stiffness;  // --stiffness CABLE=K
  bool respect_ranges = false;
};
// The document of `sinew stability --json` (the text output is printed from it).
nlohmann::json run_stability(const StaticSession& s, const StabilityArgs& a, std::ostream& notes);

// ---- sinew sweep (cmd_sweep.cpp) -----------------------------------------------------------
struct SweepArgs {
  std::string vary, guess, method = "auto";  // --vary NAME=FROM:TO:STEPS, --guess, --method
  std::vector<std::string> cable, stiffness;
  bool respect_ranges = false;
};
// UserError for a missing or malformed --vary (checked before the spec is opened).
void check_vary(const std::string& vary);
struct SweepRun {
  SweepResult result;
  std::string name;      // the swept parameter or cable, as --vary names it
  bool bounded = false;  // solved with the joint ranges as bounds
  // the document of `sinew sweep --json -`; null when there is no equilibrium at FROM to
  // start an arclength trace from (`failure` says so; the program prints no document)
  nlohmann::json doc;
  std::string failure;
};
SweepRun run_sweep(const StaticSession& s, const SweepArgs& a, std::ostream& notes);

// ---- sinew simulate (cmd_simulate.cpp) -----------------------------------------------------
// The solver options of `sinew simulate`: the tolerances and the spec's joint ranges as
// stops with each joint's 'stops' law.
SimulationOptions simulate_options(const Mechanism& mech, double rtol, double atol);
// Contacts by name (UserError naming --contacts for an unknown one).
ContactSet contacts_by_name(const DynamicModel& model, const std::vector<std::string>& names);
// The document of `sinew simulate --json`.
nlohmann::json simulation_json(const Mechanism& mech, const DynamicModel& model,
                               const Trajectory& tr);

// ---- sinew verify (cmd_verify.cpp) ---------------------------------------------------------
// Every kernel of s.model at `states` random states against the interpreted path of the same
// spec (opened with `dynamics`, as s.model was), at s.p; its document is report.json().
VerifyReport run_verify(const Session& s, int states, uint64_t seed, DynamicsMode dynamics);

}  // namespace sinew::cli
