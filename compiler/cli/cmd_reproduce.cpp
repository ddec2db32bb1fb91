// sinew reproduce <paper>: run a paper's analyses from the specs in specs/, print a table
// paper value | Sinew value | difference, and write JSON, CSV tables and figures.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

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
  std::vector<std::string> names = {"all"};
  std::string help = "which paper: all";
  for (const Reproduction& r : reproductions()) {
    names.push_back(r.name);
    help += std::string(", ") + r.name + " (" + r.doc + ")";
  }
  CLI::App* sub = app.add_subcommand("reproduce", "reproduce a paper's analyses");
  sub->add_option("paper", o->paper, help)->required()->check(CLI::IsMember(names));
  sub->add_option("--json", o->r.json, "write the results as JSON to FILE (not with all)");
  sub->add_option("--out", o->r.out,
                  "write CSV tables and figures to DIR (all: DIR/<paper>/ and DIR/<paper>.json, "
                  "default out)");
  sub->add_flag("--no-plots", o->no_plots, "tables only, no figures");
  sub->add_flag("--quick", o->r.quick,
                "reduced runs that still write every JSON field and file (fewer grid points and "
                "speeds, a few iterations from stored results): a test of the output, not the "
                "paper's numbers");
  return {sub, [o] {
            o->r.plots = !o->no_plots;
            for (const Reproduction& r : reproductions())
              if (o->paper == r.name) return r.run(o->r);
            // all: each paper's JSON to OUT/<paper>.json, its tables and figures to OUT/<paper>/
            const std::string out = o->r.out.empty() ? "out" : o->r.out;
            int status = 0;
            for (const Reproduction& paper : reproductions()) {
              ReproduceOptions r = o->r;
              r.json = out + "/" + paper.name + ".json";
              r.out = out + "/" + paper.name;
              std::filesystem::create_directories(r.out);
              std::cout << "\n==== sinew reproduce " << paper.name << " ====\n" << std::flush;
              status |= paper.run(r);
            }
            return status;
          }};
}

}  // namespace sinew::cli
