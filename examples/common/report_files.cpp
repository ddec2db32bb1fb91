#include "examples/common/report_files.h"

#include <cstdlib>
#include <fstream>
#include <iostream>

#include "compiler/program_files.h"

namespace sinew {

bool write_json_file(const std::string& path, const nlohmann::json& doc) {
  std::ofstream f(path);
  if (!f) {
    std::cerr << "sinew: cannot write '" << path << "'\n";
    return false;
  }
  f << doc.dump(2) << '\n';
  std::cerr << "sinew: wrote " << path << '\n';
  return true;
}

bool write_figures(const std::string& dir, const std::string& paper, const std::string& source,
                   const nlohmann::json& figures, bool draw) {
  const std::string path = dir + "/figures.json";
  std::ofstream(path) << nlohmann::json{{"paper", paper}, {"source", source}, {"figures", figures}}
                             .dump(1)
                      << '\n';
  std::cerr << "sinew: wrote " << path << '\n';
  if (!draw) return true;
  const std::string cmd = "/usr/bin/python3 '" + data_file("examples/plot_figures.py") + "' '" +
                          path + "' '" + dir + "'";
  if (std::system(cmd.c_str()) != 0) {
    std::cerr << "sinew: drawing the figures failed (needs /usr/bin/python3 with "
                 "python3-matplotlib); the tables are written\n";
    return false;
  }
  return true;
}

}  // namespace sinew
