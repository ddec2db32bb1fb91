// Subcommand registration for the sinew program (one file per command: cmd_*.cpp).
// Each add_* declares its options on a new subcommand and returns the runner that main
// calls after parsing, so user errors are reported in one place (program.cpp).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <vector>

namespace sinew::cli {

struct Command {
  CLI::App* sub;
  std::function<int()> run;  // returns the exit status
};

Command add_check(CLI::App& app);
Command add_compile(CLI::App& app);
Command add_eval(CLI::App& app);
Command add_reproduce(CLI::App& app);
Command add_equilibrium(CLI::App& app);
Command add_stability(CLI::App& app);
Command add_simulate(CLI::App& app);
Command add_sweep(CLI::App& app);
Command add_verify(CLI::App& app);

inline std::vector<Command> register_commands(CLI::App& app) {
  return {add_check(app),       add_compile(app),   add_eval(app), add_reproduce(app),
          add_equilibrium(app), add_stability(app), add_sweep(app), add_simulate(app),
          add_verify(app)};
}

}  // namespace sinew::cli
