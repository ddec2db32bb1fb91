// sinew check SPEC: parse and check a spec, print its summary.
#include <iostream>
#include <memory>

#include "compiler/cli/commands.h"
#include "compiler/mechanism/resolve.h"

namespace sinew::cli {

Command add_check(CLI::App& app) {
  auto spec = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand("check", "validate a spec and print a summary");
  sub->add_option("spec", *spec, "spec file (YAML)")->required();
  return {sub, [spec] {
            const Mechanism mech = load_mechanism(*spec);
            std::cout << summarize(mech);
            std::cout << *spec << ": ok\n";
            return 0;
          }};
}

}  // namespace sinew::cli
