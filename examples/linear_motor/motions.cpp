#include "examples/linear_motor/motions.h"

#include "compiler/program_files.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/dynamics/dynamic_model.h"

namespace sinew::linear_motor {
namespace {

constexpr double kPi = M_PI;
constexpr double kDeg = 180 / kPi;

// Segment lengths of specs/human_leg.yaml (Table 1); the two-link inverse kinematics below
// is checked against the model's own kinematics by tests/unit/test_linear_motor_motions.cpp.
constexpr double kCalf = 0.426, kThigh = 0.424;

// A planar vector function of time and its first two derivatives.
struct Traj2 {
  Eigen::Vector2d p, v, a;
};

// e(theta) = (-sin theta, cos theta): the direction of a segment at absolute angle theta
// (counter-clockwise from the upward vertical).
Eigen::Vector2d dir(double th) { return {-std::sin(th), std::cos(th)}; }
Eigen::Vector2d dir_d(double th) { return {-std::cos(th), -std::sin(th)}; }

// Leg angles (q_a, q_k), knee flexed (q_k > 0), with r = ankle -> hip in the frame of the
// foot: r = L_calf e(q_a) + L_thigh e(q_a + q_k); rates from r's derivatives.
struct LegAngles {
  Eigen::Vector2d q, qd, qdd;
};
LegAngles leg_ik(const Traj2& r) {
  const double c = (r.p.squaredNorm() - kCalf * kCalf - kThigh * kThigh) / (2 * kCalf * kThigh);
  if (!(c < 1 && c > -1))
    throw std::runtime_error(
        "linear_motor::leg_ik: hip out of reach (|r| = " + std::to_string(r.p.norm()) + " m)");
  LegAngles out;
  const double qk = std::acos(c);
  const Eigen::Vector2d u(-kThigh * std::sin(qk), kCalf + kThigh * std::cos(qk));
  const double qa = std::atan2(r.p.y(), r.p.x()) - std::atan2(u.y(), u.x());
  out.q = {qa, qk};
  Eigen::Matrix2d J;
  J.col(0) = kCalf * dir_d(qa) + kThigh * dir_d(qa + qk);
  J.col(1) = kThigh * dir_d(qa + qk);
  const Eigen::PartialPivLU<Eigen::Matrix2d> lu(J);
  out.qd = lu.solve(r.v);
  const double wa = out.qd.x(), wt = out.qd.x() + out.qd.y();
  // d/dt (J) qd = -L_calf e(q_a) wa^2 - L_thigh e(q_a + q_k) wt^2
  const Eigen::Vector2d jdot_qd = -kCalf * dir(qa) * wa * wa - kThigh * dir(qa + qk) * wt * wt;
  out.qdd = lu.solve(r.a - jdot_qd);
  return out;
}

// Hip relative to the stance ankle (x_h, y_h) and the swing ankle relative to the stance
// ankle (s_x, s_y), t in [0, T] (the formulas of motions.h).
void walking_task(const WalkingParams& w, double t, Traj2& hip, Traj2& swing, double th[3]) {
  const double T = w.step_time, L = w.step_length, v = L / T, Om = 2 * kPi / T;
  const double u = t - T / 2, B0 = T * T / 4, B = u * u - B0;
  const double c1 = w.hip_x[0] / (T * T), c2 = w.hip_x[1] / (T * T * T * T),
               c3 = w.hip_x[2] / (T * T * T);
  hip.p.x() = w.hip_x0 + v * u + c1 * u * B + c2 * u * u * u * B + c3 * B * B;
  hip.v.x() =
      v + c1 * (3 * u * u - B0) + c2 * (5 * u * u * u * u - 3 * B0 * u * u) + c3 * 4 * u * B;
  hip.a.x() = c1 * 6 * u + c2 * (20 * u * u * u - 6 * B0 * u) + c3 * (12 * u * u - 4 * B0);
  const double cs = std::cos(Om * t), sn = std::sin(Om * t);
  hip.p.y() = w.hip_height - w.hip_drop * (1 + cs) / 2;
  hip.v.y() = w.hip_drop * Om * sn / 2;
  hip.a.y() = w.hip_drop * Om * Om * cs / 2;
  const double tau = t / T;
  swing.p.x() = -L + 2 * L * tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
  swing.v.x() = 2 * L * 30 * tau * tau * (1 - tau) * (1 - tau) / T;
  swing.a.x() = 2 * L * 60 * tau * (1 - tau) * (1 - 2 * tau) / (T * T);
  const double c =
      16 * w.foot_lift;  // c_max (4 tau (1 - tau))^2 = 16 c_max (tau^2 - 2 tau^3 + tau^4)
  swing.p.y() = c * tau * tau * (1 - tau) * (1 - tau);
  swing.v.y() = c * (2 * tau - 6 * tau * tau + 4 * tau * tau * tau) / T;
  swing.a.y() = c * (2 - 12 * tau + 12 * tau * tau) / (T * T);
  th[0] = w.trunk_lean + w.trunk_sin * sn + w.trunk_cos * (cs - 1);
  th[1] = Om * (w.trunk_sin * cs - w.trunk_cos * sn);
  th[2] = -Om * Om * (w.trunk_sin * sn + w.trunk_cos * cs);
}

// The one-leg angles [q_a, q_k, q_h] of a leg whose foot is flat, from (q_a, q_k) and the
// trunk's absolute angle (q_h = theta_trunk - q_a - q_k), with rates.
void one_leg(const LegAngles& leg, const double th[3], Eigen::Vector3d& q, Eigen::Vector3d& qd,
             Eigen::Vector3d& qdd) {
  q << leg.q, th[0] - leg.q.sum();
  qd << leg.qd, th[1] - leg.qd.sum();
  qdd << leg.qdd, th[2] - leg.qdd.sum();
}

std::string spec_path(const std::string& model) {
  return data_file("specs/" + model + ".yaml");
}

double model_mass(const Mechanism& mech) {
  double m = 0;
  for (const Body& b : mech.bodies) m += mech.value_of(b.mass);
  return m;
}

double param_value(const Mechanism& mech, const std::string& name) {
  const int i = mech.find_param(name);
  if (i < 0) throw std::runtime_error("linear_motor: " + mech.name + " has no parameter " + name);
  return mech.params[i].value;
}

Eigen::MatrixXd eval_kernel(const KernelModel& k, const std::string& name, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& qd) {
  const int id = k.require(name);
  const KernelShape sh = k.shape(id);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(sh.rows, sh.cols);
  const std::vector<double>& p = k.p_defaults();
  k.eval(id, q.data(), qd.size() ? qd.data() : nullptr, p.data(), out.data());
  return out;
}

nlohmann::json series(const Motion& m, int joint, const std::string& label) {
  std::vector<double> x, y;
  for (const MotionSample& s : m.samples) {
    x.push_back(std::round(s.q[joint] * kDeg * 1e4) / 1e4);
    y.push_back(std::round(s.tau[joint] * 1e4) / 1e4);
  }
  return {{"x", x}, {"y", y}, {"label", label}};
}

}  // namespace

BodyState walking_state(const WalkingParams& w, double t) {
  Traj2 hip, swing;
  double th[3];
  walking_task(w, t, hip, swing, th);
  // the swing leg: ankle -> hip = hip - swing ankle, in its (level) foot's frame
  const Traj2 r2{hip.p - swing.p, hip.v - swing.v, hip.a - swing.a};
  Eigen::Vector3d q1, qd1, qdd1, q2, qd2, qdd2;
  one_leg(leg_ik(hip), th, q1, qd1, qdd1);
  one_leg(leg_ik(r2), th, q2, qd2, qdd2);
  BodyState s;
  s.q.resize(6);
  s.qd.resize(6);
  s.qdd.resize(6);
  // leg 2 from the trunk down: hip_2 = -q_h, knee_2 = -q_k, ankle_2 = -q_a of its one-leg angles
  s.q << q1, -q2[2], -q2[1], -q2[0];
  s.qd << qd1, -qd2[2], -qd2[1], -qd2[0];
  s.qdd << qdd1, -qdd2[2], -qdd2[1], -qdd2[0];
  return s;
}

LegState squat_state(const SquatParams& sp, double t) {
  const double D = sp.duration, tau = t / D;
  // s = 64 tau^3 (1 - tau)^3, s' = 192 tau^2 (1 - tau)^2 (1 - 2 tau),
  // s'' = 384 tau (1 - tau) (1 - 5 tau + 5 tau^2)
  const double a = tau * (1 - tau);
  const double s = 64 * a * a * a;
  const double sd = 192 * a * a * (1 - 2 * tau) / D;
  const double sdd = 384 * a * (1 - 5 * tau + 5 * tau * tau) / (D * D);
  const Eigen::Vector3d dq = sp.q_deep - sp.q_stand;
  return {sp.q_stand + dq * s, dq * sd, dq * sdd};
}

Eigen::Vector3d swing_leg(const Eigen::VectorXd& v6) { return {-v6[5], -v6[4], -v6[3]}; }

double flat_foot_zmp(const LoadedModel& model, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                     const Eigen::VectorXd& qdd, double ankle_torque) {
  const Mechanism& mech = *model.mech;
  const double g = -mech.value_of(mech.gravity[1]);
  const double m = model_mass(mech), m_f = param_value(mech, "m_foot"),
               c_f = param_value(mech, "c_foot"), h = param_value(mech, "h_foot");
  const Eigen::Vector2d acc = eval_kernel(*model.kernels, "com_jacobian", q, qd) * qdd +
                              eval_kernel(*model.kernels, "com_bias", q, qd);
  const Eigen::Vector2d F = m * (acc + Eigen::Vector2d(0, g));
  return (ankle_torque - h * F.x() + m_f * g * c_f) / (F.y() + m_f * g);
}

std::vector<Motion> desired_motions(const WalkingParams& w, const SquatParams& sq, double dt) {
  if (!(dt > 0)) throw std::invalid_argument("linear_motor::desired_motions: dt must be > 0");
  std::vector<Motion> out;
  {
    const LoadedModel body = load_model(spec_path("human_leg"));
    const DynamicModel dyn(*body.kernels, dynamic_model_info(*body.kernels));
    const Eigen::VectorXd p = dyn.default_params();
    Motion stance{"walk_stance", {}, dt}, swing{"walk_swing", {}, dt};
    const int n = static_cast<int>(std::lround(w.step_time / dt));
    for (int i = 0; i <= n; ++i) {
      const double t = std::min(i * dt, w.step_time);
      const BodyState s = walking_state(w, t);
      const Eigen::VectorXd tau = dyn.mass_matrix(s.q, p) * s.qdd + dyn.bias(s.q, s.qd, p);
      stance.samples.push_back({t, s.q.head<3>(), s.qd.head<3>(), s.qdd.head<3>(), tau.head<3>()});
      swing.samples.push_back(
          {t, swing_leg(s.q), swing_leg(s.qd), swing_leg(s.qdd), swing_leg(tau)});
    }
    out.push_back(std::move(stance));
    out.push_back(std::move(swing));
  }
  {
    const LoadedModel leg = load_model(spec_path("human_half_body"));
    const DynamicModel dyn(*leg.kernels, dynamic_model_info(*leg.kernels));
    const Eigen::VectorXd p = dyn.default_params();
    Motion squat{"squat", {}, dt};
    const int n = static_cast<int>(std::lround(sq.duration / dt));
    for (int i = 0; i <= n; ++i) {
      const double t = std::min(i * dt, sq.duration);
      const LegState s = squat_state(sq, t);
      const Eigen::VectorXd q = s.q, qd = s.qd, qdd = s.qdd;
      const Eigen::VectorXd tau = dyn.mass_matrix(q, p) * qdd + dyn.bias(q, qd, p);
      squat.samples.push_back({t, s.q, s.qd, s.qdd, tau});
    }
    out.push_back(std::move(squat));
  }
  return out;
}

std::vector<Motion> desired_motions() { return desired_motions(WalkingParams{}, SquatParams{}); }

nlohmann::json torque_figure(const std::vector<Motion>& motions) {
  const char* joints[3] = {"ankle", "knee", "hip"};
  const char* colours[3] = {"C0", "C1", "C2"};
  nlohmann::json panels = nlohmann::json::array();
  for (int j = 0; j < 3; ++j) {
    nlohmann::json list = nlohmann::json::array();
    for (size_t m = 0; m < motions.size(); ++m) {
      std::string label = motions[m].name;
      if (label == "walk_stance") label = "walking, stance";
      if (label == "walk_swing") label = "walking, swing";
      nlohmann::json s = series(motions[m], j, label);
      s["color"] = colours[m % 3];
      list.push_back(s);
    }
    panels.push_back({{"ylabel", std::string(joints[j]) + " torque (N m)"},
                      {"series", list},
                      {"hlines", {kPaperPeakTorque[j], -kPaperPeakTorque[j]}}});
  }
  return {{"id", "fig03_torque_vs_angle"},
          {"kind", "curves"},
          {"title", "Joint torque against joint angle (paper Fig. 3): a) ankle, b) knee, c) hip"},
          {"caption",
           "Desired motions D of the linear-motor leg design: one walking step at 2 km/h "
           "(stance and swing of one leg) and one squat, torques from the inverse dynamics of "
           "specs/human_leg.yaml and specs/human_half_body.yaml. Grey lines: +/- the paper's "
           "peak torques (92.3, 64.0, 46.7 N m)."},
          {"xlabel", "joint angle q_a, q_k, q_h (deg)"},
          {"panels", panels}};
}

}  // namespace sinew::linear_motor
