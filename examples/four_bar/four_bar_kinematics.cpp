// sinew reproduce four-bar-kinematics: the crossed four-bar knee of Aoustin & Hamon (2013)
// from specs/four_bar_biped.yaml, over its whole flexion range. With the femur held (trunk
// and hip at 0), the actuated angle alpha_1 (bar AD on the femur) is swept; for each value
// the loop is closed by Newton (runtime/dynamics/assembly) for the tibia and bar BC, and we
// report the knee angle (tibia relative to femur), the transmission ratio d(knee)/d(alpha)
// and the instantaneous centre of rotation (ICR) of the tibia relative to the femur.
//
// Table 1's bars make a Grashof linkage whose shortest bar is the one on the femur (CD): a
// drag-link, which closes at every alpha_1 and has no dead point (checked over a full turn:
// the loop Jacobian's smallest singular value is printed). What ends the knee's range is
// geometric, not kinematic: the bars BC and AD stop crossing (their crossing point reaches a
// pivot, C or D). The sweep reports the range over which the bars cross, the events that end
// it (found by bisection), and where the crossing point of the bar lines (the ICR) leaves
// bar AD (further out in flexion: the bars have stopped crossing by then).
//
// The ICR is computed twice, independently: geometrically, as the intersection of the bar
// lines BC and AD (Kennedy's theorem for a four-bar whose ground link is the femur), and
// kinematically, as the point of the tibia with zero velocity for a loop-consistent velocity
// (the null space of the loop Jacobian; point velocities by differences of the point
// kernel). Their largest disagreement is printed and written to the JSON.
#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "compiler/program_files.h"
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
  double jacobian_sigma = 0;  // smallest singular value of the loop Jacobian (tibia, bar BC), m
  Eigen::Vector2d A, B, C, D;  // linkage points in the femur frame, m
  Eigen::VectorXd q;
};

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Signed areas whose zeros end or change the crossed configuration, m^2. The bars BC and AD
// cross (as segments) while line BC separates A from D and line AD separates B from C.
struct Sides {
  double A_BC, D_BC, B_AD, C_AD;
  explicit Sides(const KneeSample& s)
      : A_BC(cross2(s.C - s.B, s.A - s.B)), D_BC(cross2(s.C - s.B, s.D - s.B)),
        B_AD(cross2(s.D - s.A, s.B - s.A)), C_AD(cross2(s.D - s.A, s.C - s.A)) {}
  bool icr_on_ad() const { return A_BC * D_BC < 0; }  // bar lines meet between A and D
  bool icr_on_bc() const { return B_AD * C_AD < 0; }  // ... and between B and C
  bool bars_cross() const { return icr_on_ad() && icr_on_bc(); }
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

  // The assembled knee at alpha, starting Newton from `guess`; nullopt where the loop does
  // not close or its Jacobian is singular (a dead point: none for this drag-link).
  std::optional<KneeSample> at(double alpha, Eigen::VectorXd guess) const {
    guess[ia_] = alpha;
    const AssemblyResult r = assemble(dm_, guess, p_, independent_, {}, options_);
    if (!r.converged || r.singular) return std::nullopt;
    KneeSample s;
    s.alpha = alpha;
    s.q = r.q;
    s.knee = r.q[ia_] + r.q[it_];
    fill_points(s);
    // loop-consistent velocity with alpha_dot = 1, the other independent coordinates held
    const Eigen::MatrixXd J = dm_.constraint_jacobian(r.q, p_).topRows(2);
    Eigen::Matrix2d Jd;
    Jd << J(0, it_), J(0, ib_), J(1, it_), J(1, ib_);
    s.jacobian_sigma = Jd.jacobiSvd().singularValues().minCoeff();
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
  const std::string spec = data_file("specs/four_bar_biped.yaml");
  const LoadedModel m = load_model(spec);
  const DynamicModel dm(*m.kernels, dynamic_model_info(*m.kernels));
  const KneeSweep sweep(m, dm);

  // Grashof class of Table 1's bars (s + l against p + q, and which bar is the shortest)
  auto bar = [&](const char* name) {  // the spec folds these into the kernels: read its values
    const int i = m.mech->find_param(name);
    if (i < 0) throw std::runtime_error(std::string("four_bar_biped.yaml has no '") + name + "'");
    return m.mech->params[i].value;
  };
  const std::pair<const char*, double> bars[4] = {{"AB (tibia)", bar("l_a")},
                                                  {"BC", bar("l_b")},
                                                  {"CD (femur)", bar("l_c")},
                                                  {"AD (actuated)", bar("l_d")}};
  const auto [shortest, longest] = std::minmax_element(
      std::begin(bars), std::end(bars), [](const auto& a, const auto& b) { return a.second < b.second; });
  double sum = 0;
  for (const auto& b : bars) sum += b.second;
  const double s_plus_l = shortest->second + longest->second, p_plus_q = sum - s_plus_l;
  std::string grashof;
  if (s_plus_l > p_plus_q) grashof = "non-Grashof (triple rocker: every bar stops at dead points)";
  else if (s_plus_l == p_plus_q) grashof = "change point (s + l = p + q)";
  else if (shortest == &bars[2]) grashof = "Grashof drag-link (double crank): the shortest bar is the femur's, AD and BC turn fully, no dead point";
  else if (shortest == &bars[0]) grashof = "Grashof double rocker (the shortest bar is the tibia's)";
  else grashof = "Grashof crank-rocker (the shortest bar is pivoted on the femur)";

  // Sweep alpha both ways from the extended knee over a full turn, continuing each solution
  // from the last. The kept samples are those where the bars cross (the crossed
  // configuration); each sign change of a side function is an event, located by bisection.
  const double step = 0.5 / kDeg;
  struct Event {
    double alpha, knee;
    std::string what;
  };
  std::vector<KneeSample> samples;
  std::vector<std::string> ends;
  std::vector<Event> events;
  double min_sigma = 1e9, icr_on_ad[2] = {0, 0}, folded_alpha = std::nan("");
  Event crossed_end[2] = {{0, 0, ""}, {0, 0, ""}};  // where the bars stop crossing, each way
  int assembled = 0, tried = 0;
  const char* const reasons[4] = {
      "A on line BC (the bar lines meet at A)",
      "D on line BC: B, C, D aligned, the bar lines meet at pivot D",
      "B on line AD (the bar lines meet at B)",
      "C on line AD: D, A, C aligned, the bar lines meet at pivot C"};
  auto side_values = [](const KneeSample& s) {
    const Sides d(s);
    return std::array<double, 4>{d.A_BC, d.D_BC, d.B_AD, d.C_AD};
  };
  for (int dir : {-1, 1}) {
    std::vector<KneeSample> branch;
    Eigen::VectorXd guess = sweep.reference();
    std::optional<KneeSample> last;
    bool crossing = true, on_ad = true;
    for (int k = dir < 0 ? 1 : 0; k * step <= 2 * M_PI + 1e-12; ++k) {
      ++tried;
      const std::optional<KneeSample> s = sweep.at(dir * k * step, guess);
      if (!s) {
        ends.push_back("alpha_1 = " + std::to_string(dir * k * step * kDeg) +
                       " deg: the loop does not close (dead point)");
        break;
      }
      ++assembled;
      min_sigma = std::min(min_sigma, s->jacobian_sigma);
      if (last && std::isnan(folded_alpha) && std::abs(s->knee) >= M_PI)
        folded_alpha = s->alpha;  // the tibia's axis turns past the femur's
      if (last) {
        const auto a = side_values(*last), b = side_values(*s);
        for (int f = 0; f < 4; ++f) {
          if ((a[f] < 0) == (b[f] < 0)) continue;
          // bisection on alpha for the zero of side function f
          double lo = last->alpha, hi = s->alpha;
          KneeSample at_lo = *last;
          for (int it = 0; it < 50; ++it) {
            const double mid = 0.5 * (lo + hi);
            const std::optional<KneeSample> t = sweep.at(mid, at_lo.q);
            if (!t) break;
            if ((side_values(*t)[f] < 0) == (a[f] < 0)) lo = mid, at_lo = *t;
            else hi = mid;
          }
          events.push_back({at_lo.alpha, at_lo.knee, reasons[f]});
        }
      }
      if (crossing && !Sides(*s).bars_cross()) {
        crossing = false;
        crossed_end[dir > 0] = events.back();
        ends.push_back("alpha_1 = " + std::to_string(events.back().alpha * kDeg) +
                       " deg, knee " + std::to_string(events.back().knee * kDeg) +
                       " deg: the bars stop crossing (" + events.back().what + ")");
      }
      if (on_ad && !Sides(*s).icr_on_ad()) {
        on_ad = false;
        icr_on_ad[dir > 0] = events.back().alpha;
      }
      if (crossing) branch.push_back(*s);
      guess = s->q;
      last = s;
    }
    if (dir < 0) std::reverse(branch.begin(), branch.end());
    samples.insert(samples.end(), branch.begin(), branch.end());
  }
  if (samples.empty()) {
    std::cerr << "sinew: four-bar-kinematics: the knee does not assemble at the reference\n";
    return 1;
  }
  std::sort(events.begin(), events.end(),
            [](const Event& a, const Event& b) { return a.alpha < b.alpha; });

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
  std::cout << "\ncrossed configuration (the bars cross): alpha_1 in [" << crossed_end[0].alpha * kDeg
            << ", " << crossed_end[1].alpha * kDeg << "] deg, knee in [" << crossed_end[0].knee * kDeg
            << ", " << crossed_end[1].knee * kDeg << "] deg (" << samples.size()
            << " configurations in the table, knee " << knee_lo * kDeg << " to " << knee_hi * kDeg
            << " deg)\n";
  for (const std::string& e : ends) std::cout << "end: " << e << "\n";
  std::cout << "linkage: " << grashof << " (s + l = " << s_plus_l * 1000 << " mm, p + q = "
            << p_plus_q * 1000 << " mm); assembled at " << assembled << " of " << tried
            << " values of alpha_1 over a full turn each way, smallest singular value of the "
               "loop Jacobian "
            << min_sigma * 1000 << " mm\n";
  std::cout << "the bar lines meet on bar AD (ICR between A and D) for alpha_1 in ["
            << icr_on_ad[0] * kDeg << ", " << icr_on_ad[1] * kDeg
            << "] deg; the tibia's axis folds onto the femur's (knee -180 deg) at alpha_1 = "
            << folded_alpha * kDeg << " deg\n";
  for (const Event& e : events)
    std::cout << "event: alpha_1 = " << e.alpha * kDeg << " deg, knee " << e.knee * kDeg
              << " deg: " << e.what << "\n";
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
      {"alpha_range_deg", {crossed_end[0].alpha * kDeg, crossed_end[1].alpha * kDeg}},
      {"knee_range_deg", {crossed_end[0].knee * kDeg, crossed_end[1].knee * kDeg}},
      {"knee_range_reason", "the bars BC and AD cross between these ends; at each end their "
                            "crossing point reaches a femur pivot (C or D). The loop closes "
                            "beyond: not a dead point"},
      {"ends", ends},
      {"grashof", {{"class", grashof},
                   {"shortest", shortest->first},
                   {"longest", longest->first},
                   {"s_plus_l_m", s_plus_l},
                   {"p_plus_q_m", p_plus_q}}},
      {"full_turn", {{"tried", tried},
                     {"assembled", assembled},
                     {"min_loop_jacobian_singular_value_m", min_sigma}}},
      {"icr_on_ad_alpha_deg", {icr_on_ad[0] * kDeg, icr_on_ad[1] * kDeg}},
      {"knee_folded_alpha_deg", std::isnan(folded_alpha) ? nlohmann::json(nullptr)
                                                          : nlohmann::json(folded_alpha * kDeg)},
      {"events", [&] {
         nlohmann::json a = nlohmann::json::array();
         for (const Event& e : events)
           a.push_back({{"alpha_deg", e.alpha * kDeg}, {"knee_deg", e.knee * kDeg}, {"what", e.what}});
         return a;
       }()},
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
