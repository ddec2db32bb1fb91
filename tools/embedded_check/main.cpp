// sinew-embedded-check: the embedded-readiness checker (embedded_check.h) as a program.
//   sinew-embedded-check FILE...             check each file, print every broken rule
//   sinew-embedded-check --model DIR MODEL   check DIR/MODEL/MODEL.{h,cpp} and compare the
//                                            operation counts with DIR/MODEL/MODEL.json
//   --counts                                 also print each function's operation count
// Exit status 0 when everything holds, 1 when a rule is broken or a count disagrees, 2 on
// bad arguments.
#include <iostream>
#include <string>
#include <vector>

#include "tools/embedded_check/embedded_check.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  bool counts = false;
  std::vector<std::string> files;
  std::string dir, model;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--counts") {
      counts = true;
    } else if (args[i] == "--model" && i + 2 < args.size()) {
      dir = args[i + 1];
      model = args[i + 2];
      i += 2;
    } else if (!args[i].empty() && args[i][0] == '-') {
      std::cerr << "usage: sinew-embedded-check [--counts] FILE... | --model DIR MODEL\n";
      return 2;
    } else {
      files.push_back(args[i]);
    }
  }
  if (files.empty() && model.empty()) {
    std::cerr << "usage: sinew-embedded-check [--counts] FILE... | --model DIR MODEL\n";
    return 2;
  }
  int bad = 0;
  if (!model.empty()) {
    for (const std::string& p : sinew::embedded::check_model_dir(dir, model)) {
      std::cout << p << "\n";
      ++bad;
    }
    if (counts) files.push_back(dir + "/" + model + "/" + model + ".cpp");
  }
  for (const std::string& f : files) {
    const sinew::embedded::FileReport r = sinew::embedded::check_file(f);
    if (model.empty())
      for (const auto& v : r.violations) {
        std::cout << v.str() << "\n";
        ++bad;
      }
    if (counts)
      for (const auto& [fn, c] : r.functions) {
        std::cout << fn << ": " << c.add << " add, " << c.mul << " mul, " << c.div << " div";
        for (const auto& [name, n] : c.calls) std::cout << ", " << n << " " << name;
        std::cout << " (total " << c.total() << ")\n";
      }
  }
  if (bad == 0) std::cout << "embedded-ready\n";
  return bad ? 1 : 0;
}
