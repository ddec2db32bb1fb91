// Internal to the bird-leg reproduction (examples/bird_leg/*.cpp): the shared report that
// every section fills, and the paper's printed numbers.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "examples/common/loaded_model.h"

namespace sinew::bird_leg {

// One line of the printed table: the paper's value, Sinew's, and why they differ.
struct Row {
  std::string quantity;
  double paper = 0;
  double sinew = 0;
  std::string note;  // short reason when they differ (details in docs/paper-errata.md)
};

struct Report {
  std::vector<Row> rows;
  nlohmann::json json = nlohmann::json::object();     // the --json document
  nlohmann::json figures = nlohmann::json::array();   // docs/figures.md entries
  std::vector<std::string> failures;                  // analyses that did not converge
  std::string out_dir;                                // "" = write no tables

  void row(const std::string& q, double paper, double sinew, const std::string& note = {}) {
    rows.push_back({q, paper, sinew, note});
  }
  // writes out_dir/<name>.csv (header + rows) when out_dir is set
  void table(const std::string& name, const std::vector<std::string>& header,
             const std::vector<std::vector<double>>& data) const;
};

// the paper's measured configuration (sec 2.4) and printed results
inline const Eigen::Vector4d kMeasuredQ(0.0493, -0.5055, 1.1088, -1.4057);

std::string spec_path(const std::string& name);  // specs/<name>.yaml of the program (compiler/program_files.h)
std::vector<double> to_std(const Eigen::VectorXd& v);
// lower-triangular ones: absolute segment angles from relative joint angles
Eigen::MatrixXd absolute_angles(int n);

void section2(Report& r);  // one long cable: equilibrium, sweeps, stability (sec 2.1-2.7)
void section2_s031(Report& r);  // the same cable attached at S031 (sec 2.4.1, qualitative)
void section3(Report& r);  // two added single-joint ligaments (sec 3)
void section4(Report& r);  // four bio-inspired ligaments (sec 4)
void section5(Report& r);  // double pendulum, both routings (sec 5)

}  // namespace sinew::bird_leg
