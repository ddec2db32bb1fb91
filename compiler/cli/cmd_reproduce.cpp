// sinew reproduce <paper>: run a paper's analyses from the specs in specs/, print a table
// paper value | Sinew value | difference, and write JSON, CSV tables and figures.
#include <memory>

#include "compiler/cli/commands.h"
#include "examples/reproduce.h"

namespace sinew::cli {

Command add_reproduce(CLI::App& app) {
  struct Opts {
    std::string paper;
    ReproduceOptions r;
    bool no_plots = false;
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("reproduce", "reproduce a paper's analyses");
  sub->add_option("paper", o->paper, "which paper")
      ->required()
      ->check(CLI::IsMember({"bird-leg", "four-bar-kinematics"}));
  sub->add_option("--json", o->r.json, "write the results as JSON to FILE");
  sub->add_option("--out", o->r.out, "write CSV tables and figures to DIR");
  sub->add_flag("--no-plots", o->no_plots, "tables only, no figures");
  return {sub, [o] {
            o->r.plots = !o->no_plots;
            if (o->paper == "four-bar-kinematics") return reproduce_four_bar_kinematics(o->r);
            return reproduce_bird_leg(o->r);
          }};
}

}  // namespace sinew::cli
