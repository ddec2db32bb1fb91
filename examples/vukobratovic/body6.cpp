#include "examples/vukobratovic/body6.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "compiler/program_files.h"
#include "runtime/dynamics/simulate.h"

namespace sinew::vukobratovic {

namespace {

// Coordinates of the free joint (docs/spec.md): x, y, z, yaw, pitch, roll.
constexpr int kX = 0, kY = 1, kZ = 2, kYaw = 3, kPitch = 4, kRoll = 5;

Eigen::Matrix3d rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }
Eigen::Matrix3d ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix(); }

// The leg's two angles in the body frame (alpha: longitudinal, about the body y axis,
// positive with the hip ahead of the foot; beta: lateral, positive with the hip left of
// the foot) for the body at orientation R.
Eigen::Vector2d leg_angles(const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                           const Eigen::Vector3d& hip_body, const Eigen::Vector3d& foot) {
  const Eigen::Vector3d s = R.transpose() * (p + R * hip_body - foot);  // foot -> hip, body
  return {std::atan2(s.x(), s.z()), std::atan2(s.y(), s.z())};
}

// The angles measured (body at its orientation) and commanded (the same foot and centre of
// mass, the body at its desired orientation: level, at its present heading) at q.
Eigen::Vector4d angle_set(const Eigen::VectorXd& q, const Eigen::Vector3d& hip_body,
                          const Eigen::Vector3d& foot) {
  const Eigen::Vector3d p = q.head<3>();
  const Eigen::Vector2d a = leg_angles(p, Body6::rotation(q), hip_body, foot);
  const Eigen::Vector2d c = leg_angles(p, rz(q[kYaw]), hip_body, foot);
  return {a[0], c[0], a[1], c[1]};
}

double param(const Mechanism& mech, const std::string& name) {
  return mech.params[mech.find_param(name)].value;
}

}  // namespace

std::string body6_spec_path() { return data_file("specs/vukobratovic_6dof_biped.yaml"); }

Eigen::Matrix3d Body6::rotation(const Eigen::VectorXd& q) {
  return rz(q[kYaw]) * ry(q[kPitch]) * rx(q[kRoll]);
}

Body6::Body6(const std::string& spec_path) : model_(load_model(spec_path)) {
  const Mechanism& mech = *model_.mech;
  if (mech.coords.size() != 6)
    throw std::runtime_error(spec_path + ": expected one body on a free joint (6 coordinates)");
  dyn_ = std::make_unique<DynamicModel>(*model_.kernels, dynamic_model_info(*model_.kernels));
  p_ = model_.defaults();
  auto v = [&](const char* n) { return param(mech, n); };
  P_.m = v("m");
  P_.g = v("g");
  P_.h_hip = v("h_hip");
  P_.w_hip = v("w_hip");
  P_.l0 = v("l0");
  P_.z_d = v("z_d");
  P_.l_min = v("l_min");
  P_.l_max = v("l_max");
  P_.v_d = v("v_d");
  P_.c_alpha = v("c_alpha");
  P_.c_alpha_dot = v("c_alpha_dot");
  P_.c_beta = v("c_beta");
  P_.c_beta_dot = v("c_beta_dot");
  P_.c_gamma = v("c_gamma");
  P_.c_gamma_dot = v("c_gamma_dot");
  P_.c_l = v("c_l");
  P_.c_l_dot = v("c_l_dot");
  P_.d_x = v("d_x");
  P_.d_y = v("d_y");
  P_.k_x = v("k_x");
  P_.k_y = v("k_y");
  P_.d_switch = v("d_switch");
}

Eigen::Vector3d Body6::hip_body(int leg) const {
  return {0, (leg == 0 ? 0.5 : -0.5) * P_.w_hip, -P_.h_hip};
}

Eigen::VectorXd Body6::generalized_force(const Eigen::VectorXd& q, const Eigen::Vector3d& r_body,
                                         const Eigen::Vector3d& f, const Eigen::Vector3d& tau) {
  // virtual power: Q . qd = f . v_point + tau . omega, with v_point = v + omega x (R r) and
  // omega = yaw' z + pitch' Rz y + roll' Rz Ry x for R = Rz(yaw) Ry(pitch) Rx(roll)
  Eigen::Matrix3d E;
  E.col(0) = Eigen::Vector3d::UnitZ();
  E.col(1) = rz(q[kYaw]) * Eigen::Vector3d::UnitY();
  E.col(2) = rz(q[kYaw]) * ry(q[kPitch]) * Eigen::Vector3d::UnitX();
  Eigen::VectorXd Q(6);
  Q.head<3>() = f;
  Q.tail<3>() = E.transpose() * (tau + (rotation(q) * r_body).cross(f));
  return Q;
}

LegWrench Body6::control(const Support& s, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& qd) const {
  LegWrench w;
  const Eigen::Matrix3d R = rotation(q);
  const Eigen::Vector3d hb = hip_body(s.leg);
  w.hip = q.head<3>() + R * hb;
  const Eigen::Vector3d leg = w.hip - s.foot;  // foot -> hip
  w.length = leg.norm();
  const Eigen::Vector3d u = leg / w.length;
  // the angles and their rates: the rates as the derivative along qd (q' = qd for these
  // coordinates), by a central difference of the closed-form angles
  const Eigen::Vector4d a = angle_set(q, hb, s.foot);
  const double h = 1e-6;
  const Eigen::Vector4d ad =
      (angle_set(q + h * qd, hb, s.foot) - angle_set(q - h * qd, hb, s.foot)) / (2 * h);
  w.alpha = a[0];
  w.alpha_c = a[1];
  w.beta = a[2];
  w.beta_0 = a[3];
  // 1. longitudinal: alpha - alpha_c is the body's pitch error seen in the leg angle
  //    (alpha_c: the same foot and hip, the body at its desired angle), with the rates
  w.T_alpha = P_.c_alpha * (a[0] - a[1]) + P_.c_alpha_dot * (ad[0] - ad[1]);
  // 2. lateral: beta - beta_0 grows with roll (the sign of the gains makes it restoring)
  w.T_beta = -P_.c_beta * (a[2] - a[3]) - P_.c_beta_dot * (ad[2] - ad[3]);
  // 3. yaw, about the leg: heading 0
  w.T_gamma = -P_.c_gamma * q[kYaw] - P_.c_gamma_dot * qd[kYaw];
  // 4. along the leg: altitude z_E to z_ED, the weight fed forward (ours)
  w.F_l = (P_.m * P_.g - P_.c_l * (q[kZ] - P_.z_d) - P_.c_l_dot * qd[kZ]) / u.z();
  // The torques act on the body about its y axis (alpha), its x axis (beta) and the leg
  // (gamma). The massless leg is in equilibrium: the ground's force at the foot F and
  // twist M (about the leg) balance the body's torque on it, -tau + (foot - hip) x F +
  // M u = 0, so F has the leg force along u and (tau_perp x d) / l^2 across it.
  w.torque = w.T_alpha * R.col(1) + w.T_beta * R.col(0) + w.T_gamma * u;
  const Eigen::Vector3d tau_perp = w.torque - w.torque.dot(u) * u;
  const Eigen::Vector3d d = -leg;
  w.force = w.F_l * u + tau_perp.cross(d) / (w.length * w.length);
  w.Q = generalized_force(q, hb, w.force, w.torque);
  return w;
}

Walk Body6::walk(int steps, const Disturbance& dist, double dt) const {
  // the start of a step: leg 1 placed d_x ahead of the centre of mass, speed v_d
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(6), qd0 = Eigen::VectorXd::Zero(6);
  q0[kZ] = P_.z_d;
  qd0[kX] = P_.v_d;
  Support s;
  s.leg = 0;
  s.foot = Eigen::Vector3d(P_.d_x, P_.d_y, 0);
  int step = 0;
  double t_impulse = std::numeric_limits<double>::infinity();
  Walk w;
  StepRecord cur{0, 0, 0, s.foot, q0.head<3>(), q0.head<3>(), qd0.head<3>()};

  const Controller ctl = [&](double, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    return control(s, q, qd).Q;
  };
  SimulationOptions opt;
  opt.integrator = Integrator::Adams;
  opt.stabilisation = Stabilisation::None;
  opt.rtol = 1e-9;
  opt.atol = 1e-10;
  opt.max_events = 4 * steps + 10;
  // the support switch: the centre of mass has passed d_switch beyond the support foot
  EventHook sw;
  sw.name = "support switch";
  sw.direction = -1;
  sw.guard = [&](double, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
    return P_.d_switch - (q[kX] - s.foot.x());
  };
  sw.action = [&](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd) {
    cur.t_end = t;
    cur.p_end = q.head<3>();
    cur.v_end = qd.head<3>();
    w.steps.push_back(cur);
    if (++step >= steps) return false;
    s.leg = 1 - s.leg;
    // 5., 6. foot placement: x_F = x_E + d_x, y_F = y_E +- d_y, with the velocity feedback
    s.foot.x() = q[kX] + P_.d_x + P_.k_x * (qd[kX] - P_.v_d);
    s.foot.y() = q[kY] + (s.leg == 0 ? P_.d_y : -P_.d_y) + P_.k_y * qd[kY];
    s.foot.z() = dist.kind == Disturbance::Kind::Ground && step == dist.step ? dist.height : 0;
    if (dist.kind == Disturbance::Kind::Impulse && step == dist.step)
      t_impulse = t + P_.d_switch / P_.v_d;  // about mid-step
    cur = StepRecord{s.leg, t, 0, s.foot, q.head<3>(), q.head<3>(), qd.head<3>()};
    return true;
  };
  opt.hooks.push_back(sw);
  if (dist.kind == Disturbance::Kind::Impulse) {
    EventHook imp;
    imp.name = "impulse";
    imp.direction = 1;
    imp.guard = [&](double t, const Eigen::VectorXd&, const Eigen::VectorXd&) {
      return std::isfinite(t_impulse) ? t - t_impulse : -1.0;
    };
    imp.action = [&](double, Eigen::VectorXd&, Eigen::VectorXd& qd) {
      qd[kX] += dist.dv;  // an impulse m dv along x through the centre of mass
      t_impulse = std::numeric_limits<double>::infinity();
      return true;
    };
    opt.hooks.push_back(imp);
  }
  // the limits, checked at every sample
  opt.progress = [&](double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    const LegWrench lw = control(s, q, qd);
    w.t.push_back(t);
    w.q.push_back(q);
    w.qd.push_back(qd);
    const double fz = lw.force.z();
    w.min_normal = std::min(w.min_normal, fz);
    if (fz > 0) w.max_friction = std::max(w.max_friction, lw.force.head<2>().norm() / fz);
    w.min_leg = std::min(w.min_leg, lw.length);
    w.max_leg = std::max(w.max_leg, lw.length);
    w.max_tilt = std::max({w.max_tilt, std::abs(q[kPitch]), std::abs(q[kRoll])});
    if (fz <= 0) w.limit = "normal_force";
    else if (lw.force.head<2>().norm() / fz > P_.mu) w.limit = "friction";
    else if (lw.length < P_.l_min || lw.length > P_.l_max) w.limit = "leg_length";
    else if (std::abs(q[kPitch]) > P_.tilt_max || std::abs(q[kRoll]) > P_.tilt_max)
      w.limit = "tilt";
    else if (q[kZ] < P_.z_min) w.limit = "altitude";
    return w.limit.empty();
  };
  const double t_end = 3.0 * steps * 2 * P_.d_switch / P_.v_d + 5;
  std::vector<double> times;
  for (int i = 0; i * dt <= t_end; ++i) times.push_back(i * dt);
  const Trajectory tr = simulate(*dyn_, q0, qd0, p_, ContactSet{}, times, opt, ctl);
  w.cvode_steps = tr.steps;
  w.completed = w.limit.empty() && static_cast<int>(w.steps.size()) == steps;
  w.message = w.limit.empty() ? tr.message : "limit '" + w.limit + "' exceeded at t = " +
                                                 std::to_string(w.t.back()) + " s (step " +
                                                 std::to_string(step) + ")";
  return w;
}

std::vector<GaitFactors> gait_factors(const Walk& w) {
  std::vector<GaitFactors> out;
  size_t k = 0;  // sample index
  for (size_t i = 0; i < w.steps.size(); ++i) {
    const StepRecord& s = w.steps[i];
    GaitFactors g;
    g.step_time = s.t_end - s.t_start;
    g.step_length = i > 0 ? s.foot.x() - w.steps[i - 1].foot.x() : NAN;
    g.vx = (s.p_end.x() - s.p_start.x()) / g.step_time;
    g.vy = (s.p_end.y() - s.p_start.y()) / g.step_time;
    if (s.leg == 1 && i > 0 && i + 1 < w.steps.size()) {
      const StepRecord& a = w.steps[i - 1];  // leg 1
      g.cycle_time = s.t_end - a.t_start;
      g.stride = w.steps[i + 1].foot.x() - a.foot.x();
      g.duty_factor = (a.t_end - a.t_start) / g.cycle_time;
      g.phasing = (s.t_start - a.t_start) / g.cycle_time;
      g.cycle_vx = (s.p_end.x() - a.p_start.x()) / g.cycle_time;
      g.cycle_vy = (s.p_end.y() - a.p_start.y()) / g.cycle_time;
    }
    g.z_lo = 1e300;
    g.z_hi = -1e300;
    for (; k < w.t.size() && w.t[k] <= s.t_end; ++k) {
      if (w.t[k] < s.t_start) continue;
      const Eigen::VectorXd& q = w.q[k];
      g.max_abs_pitch = std::max(g.max_abs_pitch, std::abs(q[kPitch]));
      g.max_abs_roll = std::max(g.max_abs_roll, std::abs(q[kRoll]));
      g.max_abs_yaw = std::max(g.max_abs_yaw, std::abs(q[kYaw]));
      g.z_lo = std::min(g.z_lo, q[kZ]);
      g.z_hi = std::max(g.z_hi, q[kZ]);
    }
    out.push_back(g);
  }
  return out;
}

namespace {

// the first step index >= from after which ok(i) holds to the end; -1 if none
template <class F>
int settles(int from, int end, F ok) {
  int last_bad = from - 1;
  for (int i = from; i < end; ++i)
    if (!ok(i)) last_bad = i;
  return last_bad + 1 < end ? last_bad + 1 : -1;
}

}  // namespace

Recovery recovery(const Walk& dw, const Walk& rw, int d_step) {
  Recovery r;
  const std::vector<GaitFactors> D = gait_factors(dw), U = gait_factors(rw);
  const int n = static_cast<int>(std::min(D.size(), U.size()));
  if (!dw.completed || n <= d_step + 1) return r;
  // region R: the undisturbed envelope of the earth angles and altitude from the step before
  // the disturbance on (the gait is stationary there), widened by a margin
  double pitch = 0, roll = 0, yaw = 0, zlo = 1e300, zhi = -1e300;
  for (int i = d_step - 2; i < n; ++i) {
    pitch = std::max(pitch, U[i].max_abs_pitch);
    roll = std::max(roll, U[i].max_abs_roll);
    yaw = std::max(yaw, U[i].max_abs_yaw);
    zlo = std::min(zlo, U[i].z_lo);
    zhi = std::max(zhi, U[i].z_hi);
  }
  const double ma = 0.25 * M_PI / 180, mz = 0.002;  // 0.25 deg, 2 mm
  r.region_margin = ma;
  const int b = settles(d_step + 1, n, [&](int i) {
    return D[i].max_abs_pitch <= pitch + ma && D[i].max_abs_roll <= roll + ma &&
           D[i].max_abs_yaw <= yaw + ma && D[i].z_lo >= zlo - mz && D[i].z_hi <= zhi + mz;
  });
  // path: the mean velocity vector of the step within 2 % of the desired speed of the
  // undisturbed one (same step, same leg: the lateral velocity alternates)
  const double vt = 0.02 * std::hypot(U[d_step].vx, U[d_step].vy);
  const int p = settles(d_step + 1, n, [&](int i) {
    return std::hypot(D[i].vx - U[i].vx, D[i].vy - U[i].vy) <= vt;
  });
  // stationary gait: step time and length within 2 %, and per cycle the stride, cycle
  // time, duty factor and phasing (the latter two within 0.01)
  const int g = settles(d_step + 1, n, [&](int i) {
    auto rel = [](double a, double b) { return std::abs(a - b) <= 0.02 * std::abs(b); };
    bool ok = rel(D[i].step_time, U[i].step_time) && rel(D[i].step_length, U[i].step_length);
    if (std::isfinite(U[i].cycle_time) && std::isfinite(D[i].cycle_time))
      ok = ok && rel(D[i].cycle_time, U[i].cycle_time) && rel(D[i].stride, U[i].stride) &&
           std::abs(D[i].duty_factor - U[i].duty_factor) <= 0.01 &&
           std::abs(D[i].phasing - U[i].phasing) <= 0.01;
    return ok;
  });
  r.body = b < 0 ? -1 : b - d_step;
  r.path = p < 0 ? -1 : p - d_step;
  r.gait = g < 0 ? -1 : g - d_step;
  return r;
}

}  // namespace sinew::vukobratovic
