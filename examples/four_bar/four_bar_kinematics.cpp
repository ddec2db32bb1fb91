// sinew reproduce four-bar-kinematics: the crossed four-bar knee of Aoustin & Hamon (2013)
// from specs/four_bar_biped.yaml, over its whole flexion range. With the femur held (trunk
// and hip at 0), the actuated angle alpha_1 (bar AD on the femur) is swept; for each value
// the loop is closed by Newton (runtime/dynamics/assembly) for the tibia and bar BC, and we
// report the knee angle (tibia relative to femur), the transmission ratio d(knee)/d(alpha)
// and the instantaneous centre of rotation (ICR) of the tibia relative to the femur.
//
// The ICR is computed twice, independently: geometrically, as the intersection of the bar
// lines BC and AD (Kennedy's theorem for a four-bar whose ground link is the femur), and
// kinematically, as the point of the tibia with zero velocity for a loop-consistent velocity
// (the null space of the loop Jacobian; point velocities by differences of the point
// kernel). Their largest disagreement is printed and written to the JSON.
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "examples/common/loaded_model.h"
#include "examples/common/report_files.h"
#include "examples/reproduce.h"
#include "runtime/dynamics/assembly.h"
#include "runtime/dynamics/dynamic_model.h"

namespace sinew {
namespace {

constexpr double kDeg = 180.0 / M_PI;

using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

RowMat eval_kernel(const KernelModel& k, const std::string& name, const Eigen::VectorXd& q,
                   const Eigen::VectorXd& p) {
  const int id = k.require(name);
  RowMat out(k.shape(id).rows, k.shape(id).cols);
  k.eval(id, q.data(), nullptr, p.data(), out.data());
  return out;
}

// One assembled configuration of knee 1.
struct KneeSample {
  double alpha = 0;         // actuated angle alpha_1 (bar AD relative to the femur), rad
  double knee = 0;          // tibia angle relative to the femur, rad (0 = extended)
  double ratio = 0;         // d(knee)/d(alpha)
  Eigen::Vector2d icr;      // ICR of the tibia in the femur frame (origin at the hip), m
  double icr_check = 0;     // |geometric ICR - kinematic ICR|, m
  Eigen::Vector2d A, B, C, D;  // linkage points in the femur frame, m
  Eigen::VectorXd q;
};

class KneeSweep {
 public:
  KneeSweep(const LoadedModel& m, const DynamicModel& dm)
      : m_(m), dm_(dm), p_(m.defaults()),
        ia_(dm.coordinate("alpha_1")), it_(dm.coordinate("tibia_1")),
        ib_(dm.coordinate("bar_1")), ix_(dm.coordinate("x_h")), iy_(dm.coordinate("y_h")) {
    for (int i = 0; i < dm.nq(); ++i)
      if (i != it_ && i != ib_) independent_.push_back(i);
    for (const char* name : {"A_1", "B_1", "C_1", "D_1"}) point_row_.push_back(point(name));
    options_.solver.tol = 1e-13;
  }

  // The assembled knee at alpha, starting Newton from `guess`; nullopt at a dead point or
  // where the loop cannot close.
  std::optional<KneeSample> at(double alpha, Eigen::VectorXd guess) const {
    guess[ia_] = alpha;
    const AssemblyResult r = assemble(dm_, guess, p_, independent_, {}, options_);
    if (!r.converged || r.singular) return std::nullopt;
    KneeSample s;
    s.alpha = alpha;
    s.q = r.q;
    s.knee = r.q[ia_] + r.q[it_];
    fill_points(s);
    if (!crossed(s)) return std::nullopt;  // jumped to the open branch of the linkage
    // loop-consistent velocity with alpha_dot = 1, the other independent coordinates held
    const Eigen::MatrixXd J = dm_.constraint_jacobian(r.q, p_).topRows(2);
    Eigen::Matrix2d Jd;
    Jd << J(0, it_), J(0, ib_), J(1, it_), J(1, ib_);
    const Eigen::Vector2d dep = Jd.fullPivLu().solve(-J.col(ia_));
    Eigen::VectorXd qd = Eigen::VectorXd::Zero(dm_.nq());
    qd[ia_] = 1;
    qd[it_] = dep[0];
    qd[ib_] = dep[1];
    s.ratio = 1 + dep[0];
    s.icr = bar_intersection(s);
    // kinematic ICR: v_A = omega x (A - c)  =>  c = A - (v_y, -v_x) / omega
    const double h = 1e-6;
    const Eigen::Vector2d a_plus = world_point(r.q + h * qd, 0),
                          a_minus = world_point(r.q - h * qd, 0);
    const Eigen::Vector2d v = (a_plus - a_minus) / (2 * h);
    const Eigen::Vector2d icr_kin = s.A - Eigen::Vector2d(v.y(), -v.x()) / s.ratio;
    s.icr_check = (icr_kin - s.icr).norm();
    return s;
  }

  Eigen::VectorXd reference() const {
    return Eigen::Map<const Eigen::VectorXd>(m_.mech->reference_q.data(),
                                             static_cast<Eigen::Index>(m_.mech->reference_q.size()));
  }
  const Eigen::VectorXd& params() const { return p_; }

 private:
  int point(const std::string& name) const {
    for (size_t i = 0; i < m_.mech->points.size(); ++i)
      if (m_.mech->points[i].name == name) return static_cast<int>(i);
    throw std::runtime_error("four_bar_biped.yaml has no point '" + name + "'");
  }
  // point k of A, B, C, D in the femur frame: the femur is not rotated (trunk and hip at
  // 0), so its frame is the world frame moved to the hip
  Eigen::Vector2d world_point(const Eigen::VectorXd& q, int k) const {
    const RowMat pts = eval_kernel(*m_.kernels, "point_positions", q, p_);
    return Eigen::Vector2d(pts(point_row_[k], 0) - q[ix_], pts(point_row_[k], 1) - q[iy_]);
  }
  void fill_points(KneeSample& s) const {
    s.A = world_point(s.q, 0);
    s.B = world_point(s.q, 1);
    s.C = world_point(s.q, 2);
    s.D = world_point(s.q, 3);
  }
  static double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() * b.y() - a.y() * b.x();
  }
  // the bars BC and AD cross: A and D lie on opposite sides of the line BC
  static bool crossed(const KneeSample& s) {
    const double a = cross(s.C - s.B, s.A - s.B), d = cross(s.C - s.B, s.D - s.B);
    return a * d < 0;
  }
  static Eigen::Vector2d bar_intersection(const KneeSample& s) {
    // B + u (C - B) = A + w (D - A)
    Eigen::Matrix2d M;
    M.col(0) = s.C - s.B;
    M.col(1) = -(s.D - s.A);
    const Eigen::Vector2d uw = M.fullPivLu().solve(s.A - s.B);
    return s.B + uw[0] * (s.C - s.B);
  }

  const LoadedModel& m_;
  const DynamicModel& dm_;
  Eigen::VectorXd p_;
  int ia_, it_, ib_, ix_, iy_;
  std::vector<int> independent_, point_row_;
  AssemblyOptions options_;
};

nlohmann::json curve(const std::vector<double>& x, const std::vector<double>& y,
                     const std::string& label, const std::string& style = "line") {
  return {{"x", x}, {"y", y}, {"label", label}, {"style", style}};
}

nlohmann::json linkage_pose(const KneeSample& s, const std::vector<KneeSample>& all,
                            const std::string& label) {
  auto seg = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return nlohmann::json::array({a.x(), a.y(), b.x(), b.y()});
  };
  // femur: CD and a piece of its axis; tibia: AB and a piece of its axis; the two bars
  const Eigen::Vector2d femur_axis(0, s.C.y() + 0.03), mid_ab = (s.A + s.B) / 2;
  const Eigen::Vector2d ab = (s.B - s.A).normalized();
  const Eigen::Vector2d shin_dir(ab.y(), -ab.x());  // AB turned -90 degrees: down the tibia
  nlohmann::json lines = nlohmann::json::array(
      {seg(s.C, s.D), seg(Eigen::Vector2d(0, s.C.y()), femur_axis), seg(s.A, s.B),
       seg(mid_ab, mid_ab + 0.03 * shin_dir), seg(s.B, s.C), seg(s.A, s.D)});
  // the bar lines extended to the ICR, and the ICR's path (centrode) in the femur frame
  nlohmann::json red = nlohmann::json::array({seg(s.C, s.icr), seg(s.D, s.icr)});
  for (size_t i = 1; i < all.size(); ++i)
    if ((all[i].icr - all[i - 1].icr).norm() < 0.01) red.push_back(seg(all[i - 1].icr, all[i].icr));
  nlohmann::json joints = nlohmann::json::array();
  for (const Eigen::Vector2d* p : {&s.A, &s.B, &s.C, &s.D}) joints.push_back({p->x(), p->y()});
  joints.push_back({s.icr.x(), s.icr.y()});
  return {{"label", label}, {"lines", lines}, {"joints", joints}, {"cable_segments", red},
          {"text", "ICR (" + std::to_string(static_cast<int>(std::lround(s.icr.x() * 1000))) +
                       ", " + std::to_string(static_cast<int>(std::lround(s.icr.y() * 1000))) +
                       ") mm"}};
}

}  // namespace

int reproduce_four_bar_kinematics(const ReproduceOptions& opt) {
  const std::string spec = std::string(SINEW_SOURCE_DIR) + "/specs/four_bar_biped.yaml";
  const LoadedModel m = load_model(spec);
  const DynamicModel dm(*m.kernels, dynamic_model_info(*m.mech));
  const KneeSweep sweep(m, dm);

  // sweep alpha both ways from the extended knee, continuing each solution from the last
  const double step = 0.5 / kDeg;
  std::vector<KneeSample> samples;
  std::vector<std::string> ends;
  for (int dir : {-1, 1}) {
    std::vector<KneeSample> branch;
    Eigen::VectorXd guess = sweep.reference();
    for (int k = dir < 0 ? 1 : 0; k * step <= M_PI; ++k) {
      const std::optional<KneeSample> s = sweep.at(dir * k * step, guess);
      if (!s) {
        ends.push_back("alpha_1 = " + std::to_string(dir * k * step * kDeg) +
                       " deg: the loop no longer closes on the crossed branch (dead point)");
        break;
      }
      guess = s->q;
      branch.push_back(*s);
    }
    if (dir < 0) std::reverse(branch.begin(), branch.end());
    samples.insert(samples.end(), branch.begin(), branch.end());
  }
  if (samples.empty()) {
    std::cerr << "sinew: four-bar-kinematics: the knee does not assemble at the reference\n";
    return 1;
  }

  double check = 0, knee_lo = 1e9, knee_hi = -1e9;
  for (const KneeSample& s : samples) {
    check = std::max(check, s.icr_check);
    knee_lo = std::min(knee_lo, s.knee);
    knee_hi = std::max(knee_hi, s.knee);
  }
  const KneeSample& extended = *std::min_element(
      samples.begin(), samples.end(),
      [](const KneeSample& a, const KneeSample& b) { return std::abs(a.knee) < std::abs(b.knee); });

  std::cout << "Aoustin & Hamon (2013), crossed four-bar knee (specs/four_bar_biped.yaml):\n"
            << "knee angle = tibia relative to femur (negative = flexion), ICR of the tibia in\n"
            << "the femur frame (origin at the hip, y along the femur), mm\n\n"
            << std::fixed << std::setprecision(2) << std::setw(10) << "alpha_1" << std::setw(10)
            << "knee" << std::setw(12) << "dknee/da" << std::setw(10) << "ICR x" << std::setw(10)
            << "ICR y" << "\n";
  const size_t stride = std::max<size_t>(1, samples.size() / 24);
  for (size_t i = 0; i < samples.size(); i += stride) {
    const KneeSample& s = samples[i];
    std::cout << std::setw(10) << s.alpha * kDeg << std::setw(10) << s.knee * kDeg
              << std::setw(12) << std::setprecision(3) << s.ratio << std::setprecision(2)
              << std::setw(10) << s.icr.x() * 1000 << std::setw(10) << s.icr.y() * 1000 << "\n";
  }
  std::cout << "\nalpha_1 range [" << samples.front().alpha * kDeg << ", "
            << samples.back().alpha * kDeg << "] deg, knee range [" << knee_lo * kDeg << ", "
            << knee_hi * kDeg << "] deg (" << samples.size() << " assembled configurations)\n";
  for (const std::string& e : ends) std::cout << "end: " << e << "\n";
  std::cout << "ICR at full extension: (" << extended.icr.x() * 1000 << ", "
            << extended.icr.y() * 1000 << ") mm, " << (extended.C.y() - extended.icr.y()) * 1000
            << " mm below the femur's line CD, " << (extended.icr.y() - extended.A.y()) * 1000
            << " mm above the tibia's line AB\n"
            << std::scientific << std::setprecision(2)
            << "geometric vs kinematic ICR: max difference " << check << " m\n";

  nlohmann::json table = nlohmann::json::array();
  for (const KneeSample& s : samples)
    table.push_back({{"alpha_deg", s.alpha * kDeg}, {"knee_deg", s.knee * kDeg},
                     {"ratio", s.ratio}, {"icr_x_mm", s.icr.x() * 1000},
                     {"icr_y_mm", s.icr.y() * 1000}});
  const nlohmann::json result = {
      {"paper", "four-bar-kinematics"},
      {"spec", "specs/four_bar_biped.yaml"},
      {"alpha_range_deg", {samples.front().alpha * kDeg, samples.back().alpha * kDeg}},
      {"knee_range_deg", {knee_lo * kDeg, knee_hi * kDeg}},
      {"ends", ends},
      {"icr_extended_mm", {extended.icr.x() * 1000, extended.icr.y() * 1000}},
      {"icr_check_max_m", check},
      {"samples", table}};
  if (!opt.json.empty() && !write_json_file(opt.json, result)) return 1;
  if (!opt.out.empty()) {
    std::filesystem::create_directories(opt.out);
    std::ofstream csv(opt.out + "/four_bar_knee.csv");
    csv << "alpha_1_deg,knee_deg,dknee_dalpha,icr_x_mm,icr_y_mm\n" << std::setprecision(10);
    for (const KneeSample& s : samples)
      csv << s.alpha * kDeg << ',' << s.knee * kDeg << ',' << s.ratio << ','
          << s.icr.x() * 1000 << ',' << s.icr.y() * 1000 << '\n';
    std::vector<double> alpha, knee, ratio, icr_x, icr_y;
    for (const KneeSample& s : samples) {
      alpha.push_back(s.alpha * kDeg);
      knee.push_back(s.knee * kDeg);
      ratio.push_back(s.ratio);
      icr_x.push_back(s.icr.x() * 1000);
      icr_y.push_back(s.icr.y() * 1000);
    }
    nlohmann::json figures = nlohmann::json::array();
    figures.push_back(
        {{"id", "fourbar_alpha_knee"},
         {"kind", "curves"},
         {"title", "Crossed four-bar knee: actuated angle and knee angle"},
         {"xlabel", "alpha_1 (deg)"},
         {"panels",
          {{{"ylabel", "knee angle (deg)"}, {"series", {curve(alpha, knee, "knee")}}},
           {{"ylabel", "d knee / d alpha_1"}, {"series", {curve(alpha, ratio, "ratio")}},
            {"hlines", {1.0}}}}}});
    figures.push_back({{"id", "fourbar_icr"},
                       {"kind", "curves"},
                       {"title", "ICR of the tibia in the femur frame"},
                       {"xlabel", "knee angle (deg)"},
                       {"panels",
                        {{{"ylabel", "ICR x (mm)"}, {"series", {curve(knee, icr_x, "x")}}},
                         {{"ylabel", "ICR y (mm)"}, {"series", {curve(knee, icr_y, "y")}}}}}});
    nlohmann::json poses = nlohmann::json::array();
    const int shown = 6;
    for (int i = 0; i < shown; ++i) {
      const KneeSample& s = samples[i * (samples.size() - 1) / (shown - 1)];
      poses.push_back(linkage_pose(s, samples, "knee " + std::to_string(static_cast<int>(
                                                             std::lround(s.knee * kDeg))) +
                                                   " deg"));
    }
    figures.push_back({{"id", "fourbar_linkage"},
                       {"kind", "poses"},
                       {"layout", "grid"},
                       {"ground", false},
                       {"title", "Crossed four-bar knee in the femur frame; red: bar lines to "
                                 "the ICR and its path"},
                       {"poses", poses}});
    std::cerr << "sinew: wrote " << opt.out << "/four_bar_knee.csv\n";
    if (!write_figures(opt.out, "four-bar-kinematics",
                       "Aoustin & Hamon, Human like trajectory generation for a biped robot with "
                       "a four-bar linkage for the knees (2013)",
                       figures, opt.plots))
      return 1;
  }
  return 0;
}

}  // namespace sinew
