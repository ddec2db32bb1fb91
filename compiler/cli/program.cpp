// sinew: the command-line program.
//   sinew check SPEC                      validate, print a summary
//   sinew compile SPEC -o DIR             write DIR/<model>/<model>.{h,cpp,json}
//   sinew eval SPEC KERNEL --q ... [--qd ...] [--set n=v]... [--json] [--interpreted]
//   sinew equilibrium SPEC [--set n=v]... [--cable NAME=LENGTH]... [--guess ...] [--json]
//   sinew stability SPEC --q ... [--order ...] [--stiffness CABLE=K]... [--json]
//   sinew sweep SPEC --vary NAME=FROM:TO:STEPS [--json FILE] [--plot FILE.png]
//   sinew simulate SPEC --t T [--dt DT] [--q ...] [--qd ...] [--contacts ...] [--json]
//   sinew reproduce bird-leg [--json FILE] [--out DIR]
//   sinew verify SPEC [--states N] [--seed S] [--json]
// (docs/cli.md)
// User errors print "file:line:col: error: element: message" and a hint, exit status 1;
// a numerical domain error (runtime/checked_eval.h) prints its element and configuration, 3.
// (main.cpp calls run_program: the commands and this are the sinew_cli library, compiled
// once with its precompiled header.)
#include "compiler/cli/program.h"

#include <CLI/CLI.hpp>
#include <iostream>

#include "compiler/cli/commands.h"
#include "compiler/diagnostics.h"
#include "runtime/checked_eval.h"

int sinew::cli::run_program(int argc, char** argv) {
  CLI::App app{"sinew: a model compiler for mechanisms with cables, pulleys and closed loops"};
  app.require_subcommand(1);
  const std::vector<sinew::cli::Command> commands = sinew::cli::register_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const auto& c : commands)
      if (c.sub->parsed()) return c.run();
    return 2;
  } catch (const sinew::UserError& e) {
    std::cerr << e.what() << '\n';
    return 1;
  } catch (const sinew::DomainError& e) {
    // a kernel has no value at the configuration a command reports on (a cable without
    // geometry, NaN): the same status as "no equilibrium", never a printed number
    std::cerr << "sinew: no value: " << e.what() << '\n';
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "sinew: error: " << e.what() << '\n';
    return 2;
  }
}
