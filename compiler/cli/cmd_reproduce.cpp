// sinew reproduce <paper>: run a paper's analyses from the specs in specs/, print a table
// paper value | Sinew value | difference, and write JSON, CSV tables and figures.
#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>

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
      ->check(CLI::IsMember({"all", "bird-leg", "four-bar-kinematics", "linear-motor"}));
  sub->add_option("--json", o->r.json, "write the results as JSON to FILE (not with all)");
  sub->add_option("--out", o->r.out,
                  "write CSV tables and figures to DIR (all: DIR/<paper>/ and DIR/<paper>.json, "
                  "default out)");
  sub->add_flag("--no-plots", o->no_plots, "tables only, no figures");
  return {sub, [o] {
            o->r.plots = !o->no_plots;
            if (o->paper == "four-bar-kinematics") return reproduce_four_bar_kinematics(o->r);
            if (o->paper == "bird-leg") return reproduce_bird_leg(o->r);
            if (o->paper == "linear-motor") return reproduce_linear_motor(o->r);
            // all: each paper's JSON to OUT/<paper>.json, its tables and figures to OUT/<paper>/
            const std::string out = o->r.out.empty() ? "out" : o->r.out;
            int status = 0;
            for (const auto& [name, run] :
                 {std::pair<std::string, int (*)(const ReproduceOptions&)>{"bird-leg",
                                                                          reproduce_bird_leg},
                  {"four-bar-kinematics", reproduce_four_bar_kinematics},
                  {"linear-motor", reproduce_linear_motor}}) {
              ReproduceOptions r = o->r;
              r.json = out + "/" + name + ".json";
              r.out = out + "/" + name;
              std::filesystem::create_directories(r.out);
              std::cout << "\n==== sinew reproduce " << name << " ====\n" << std::flush;
              status |= run(r);
            }
            return status;
          }};
}

}  // namespace sinew::cli
