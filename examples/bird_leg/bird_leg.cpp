// Reproduction of Chevallereau & Abourachid, "Modeling of bird leg" (2021), sections 2-5:
// `sinew reproduce bird-leg [--json FILE] [--out DIR]`. Every number comes from the specs in
// specs/ through Sinew's derived kernels; the paper's printed equations are re-solved only
// to show where the paper's numbers come from (paper_equations.h).
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "compiler/program_files.h"
#include "examples/bird_leg/bird_leg.h"
#include "examples/common/report_files.h"
#include "examples/reproduce.h"

namespace sinew {
namespace bird_leg {

std::string spec_path(const std::string& name) {
  return data_file("specs/" + name + ".yaml");
}

std::vector<double> to_std(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

Eigen::MatrixXd absolute_angles(int n) {
  return Eigen::MatrixXd::Ones(n, n).triangularView<Eigen::Lower>();
}

void Report::table(const std::string& name, const std::vector<std::string>& header,
                   const std::vector<std::vector<double>>& data) const {
  if (out_dir.empty()) return;
  std::ofstream f(out_dir + "/" + name + ".csv");
  for (size_t i = 0; i < header.size(); ++i) f << (i ? "," : "") << header[i];
  f << '\n' << std::setprecision(12);
  for (const auto& row : data) {
    for (size_t i = 0; i < row.size(); ++i) {
      if (i) f << ',';
      if (std::isfinite(row[i])) f << row[i];  // empty cell: no solution there
    }
    f << '\n';
  }
}

namespace {

std::string fmt(double v) {
  if (std::isnan(v)) return "-";
  std::ostringstream s;
  s << std::setprecision(5) << v;
  return s.str();
}

void print_table(const Report& r, std::ostream& out) {
  out << std::left << std::setw(52) << "quantity" << std::right << std::setw(12) << "paper"
      << std::setw(12) << "Sinew" << std::setw(12) << "difference"
      << "  note\n";
  out << std::string(100, '-') << '\n';
  for (const Row& row : r.rows) {
    const double d = row.sinew - row.paper;
    out << std::left << std::setw(52) << row.quantity << std::right << std::setw(12)
        << fmt(row.paper) << std::setw(12) << fmt(row.sinew) << std::setw(12) << fmt(d) << "  "
        << row.note << '\n';
  }
}

bool make_dir(const std::string& path) {
  std::string partial;
  std::stringstream ss(path);
  std::string piece;
  if (!path.empty() && path[0] == '/') partial = "/";
  while (std::getline(ss, piece, '/')) {
    if (piece.empty()) continue;
    partial += piece + "/";
    mkdir(partial.c_str(), 0755);
  }
  struct stat st;
  return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

}  // namespace
}  // namespace bird_leg

int reproduce_bird_leg(const ReproduceOptions& opt) {
  using namespace bird_leg;
  const auto t0 = std::chrono::steady_clock::now();
  Report r;
  if (!opt.out.empty()) {
    if (!make_dir(opt.out)) {
      std::cerr << "sinew: cannot create output directory '" << opt.out << "'\n";
      return 1;
    }
    r.out_dir = opt.out;
  }
  const std::pair<const char*, void (*)(Report&)> sections[] = {
      {"section 2: one long cable", section2},
      {"section 2.4.1: attachment at S031", section2_s031},
      {"section 3: two added ligaments", section3},
      {"section 4: four bio-inspired ligaments", section4},
      {"section 5: double pendulum, both routings", section5},
  };
  for (const auto& [name, run] : sections) {
    std::cerr << "sinew: bird-leg " << name << "...\n";
    run(r);
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::cout << "Chevallereau & Abourachid, Modeling of bird leg (2021): paper vs Sinew\n"
            << "(forces as F/mg, lengths in m, angles in rad; notes: docs/paper-errata.md)\n\n";
  print_table(r, std::cout);
  std::cout << "\nanalyses: " << std::fixed << std::setprecision(3) << seconds << " s\n";
  for (const std::string& f : r.failures) std::cout << "FAILED: " << f << '\n';

  r.json["paper"] = "bird-leg";
  r.json["failures"] = r.failures;
  if (!opt.json.empty() && !write_json_file(opt.json, r.json)) return 1;
  if (!opt.out.empty()) {
    std::cerr << "sinew: wrote " << opt.out << "/*.csv\n";
    if (!write_figures(opt.out, "bird-leg", "Chevallereau & Abourachid, Modeling of bird leg (2021)",
                       r.figures, opt.plots))
      return 1;
  }
  return r.failures.empty() ? 0 : 1;
}

}  // namespace sinew
