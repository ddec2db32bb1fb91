// sinew reproduce vukobratovic, Appendix II: the 6-DOF body on two massless legs under the
// control laws 1-6 (body6.h), an undisturbed walk, a longitudinal impulse (Figs. AII.7-8),
// a step up and a hole (Fig. AII.9), the three notions of stability and the disturbance
// capability by bisection.
#include <chrono>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "examples/vukobratovic/body6.h"

namespace sinew::vukobratovic {

namespace {

using nlohmann::json;
constexpr double kDeg = 180.0 / M_PI;
constexpr int kSteps = 30;    // support phases per walk (the paper: "at least 20")
constexpr int kDisturb = 10;  // the disturbed step, after the start transient has decayed

struct Case {
  std::string name, description;
  Disturbance d;
  Walk w;
  Recovery r;
  double capability = NAN;  // largest magnitude sustained (m/s or m)
  std::string capability_limit;
  bool capability_bounded = true;  // false: sustained up to the search's upper end
};

json factors_json(const std::vector<GaitFactors>& F, const Walk& w) {
  json a = json::array();
  for (size_t i = 0; i < F.size(); ++i) {
    const GaitFactors& g = F[i];
    a.push_back({{"step", i}, {"leg", w.steps[i].leg + 1}, {"t_start", w.steps[i].t_start},
                 {"step_time", g.step_time}, {"step_length", g.step_length},
                 {"mean_velocity", {g.vx, g.vy}}, {"cycle_time", g.cycle_time},
                 {"stride", g.stride}, {"duty_factor", g.duty_factor}, {"phasing", g.phasing},
                 {"cycle_mean_velocity", {g.cycle_vx, g.cycle_vy}},
                 {"max_abs_pitch", g.max_abs_pitch}, {"max_abs_roll", g.max_abs_roll},
                 {"max_abs_yaw", g.max_abs_yaw}, {"altitude_range", {g.z_lo, g.z_hi}}});
  }
  return a;
}

json series(const std::vector<double>& x, const std::vector<double>& y, const std::string& label,
            const std::string& style = "line", const std::string& color = "") {
  json s = {{"x", x}, {"y", y}, {"label", label}, {"style", style}};
  if (!color.empty()) s["color"] = color;
  return s;
}

// coordinate k (or its rate) of the samples from time t0 on, scaled, against the forward
// position of the centre of mass in *x: a disturbed walk falls behind in time but steps
// on the same ground, so curves of the same step line up
std::vector<double> column(const Walk& w, int k, double t0, double scale, bool rate,
                           std::vector<double>* x) {
  std::vector<double> y;
  x->clear();
  for (size_t i = 0; i < w.t.size(); ++i) {
    if (w.t[i] < t0) continue;
    y.push_back(scale * (rate ? w.qd[i][k] : w.q[i][k]));
    x->push_back(w.q[i][0]);
  }
  return y;
}

bool recovered(const Walk& w, const Recovery& r) {
  return w.completed && r.body >= 0 && r.path >= 0 && r.gait >= 0;
}

// Largest x in [lo, hi] for which ok(x), lo known to be sustained (0 otherwise), assuming
// one threshold between them; *limit: why the smallest failing x failed.
double bisect(double lo, double hi, int iterations,
              const std::function<bool(double, std::string*)>& ok, std::string* limit,
              bool* bounded) {
  std::string why;
  if (ok(hi, &why)) {
    *bounded = false;
    return hi;
  }
  *limit = why;
  for (int i = 0; i < iterations; ++i) {
    const double mid = 0.5 * (lo + hi);
    why.clear();
    if (ok(mid, &why)) lo = mid;
    else {
      hi = mid;
      *limit = why;
    }
  }
  return lo;
}

}  // namespace

json reproduce_appendix2(bool quick, json& figures, json& table) {
  const auto t0 = std::chrono::steady_clock::now();
  const Body6 b(body6_spec_path());
  const Body6Params& P = b.params();
  json out;
  out["spec"] = "specs/vukobratovic_6dof_biped.yaml";
  out["steps"] = kSteps;
  out["disturbed_step"] = kDisturb;
  out["v_d"] = P.v_d;
  out["limits"] = {{"mu", P.mu}, {"tilt_max", P.tilt_max}, {"leg_length", {P.l_min, P.l_max}},
                   {"altitude_min", P.z_min}};

  const Walk ref = b.walk(kSteps);
  const std::vector<GaitFactors> RF = gait_factors(ref);
  std::cout << "6-DOF body, undisturbed: " << ref.message << ", " << ref.steps.size()
            << " steps, " << ref.cvode_steps << " CVODE steps\n";
  out["undisturbed"] = {{"completed", ref.completed}, {"message", ref.message},
                        {"per_step", factors_json(RF, ref)}, {"max_friction", ref.max_friction},
                        {"min_normal_force", ref.min_normal},
                        {"leg_length_range", {ref.min_leg, ref.max_leg}},
                        {"max_tilt", ref.max_tilt}};

  std::vector<Case> cases(3);
  cases[0].name = "impulse";
  cases[0].description = "longitudinal impulse: forward speed -20 % at mid-step";
  cases[0].d = {Disturbance::Kind::Impulse, kDisturb, -0.2 * P.v_d, 0};
  cases[1].name = "step_up";
  cases[1].description = "a step up of 20 % of the leg length under one step";
  cases[1].d = {Disturbance::Kind::Ground, kDisturb, 0, 0.2 * P.l0};
  cases[2].name = "hole";
  cases[2].description = "a hole of 20 % of the leg length under one step";
  cases[2].d = {Disturbance::Kind::Ground, kDisturb, 0, -0.2 * P.l0};
  const int iters = quick ? 0 : 12;  // quick: the case itself and the upper end only
  json jc = json::array();
  for (Case& c : cases) {
    c.w = b.walk(kSteps, c.d);
    c.r = recovery(c.w, ref, kDisturb);
    // capability: the largest speed loss (fraction of v_d) or ground height sustained with
    // every limit kept and all three notions recovering by the end of the walk
    auto ok = [&](double x, std::string* why) {
      Disturbance d = c.d;
      if (d.kind == Disturbance::Kind::Impulse) d.dv = -x * P.v_d;
      else d.height = (c.d.height > 0 ? 1 : -1) * x;
      const Walk w = b.walk(kSteps, d);
      const Recovery r = recovery(w, ref, kDisturb);
      if (!w.completed) *why = w.limit.empty() ? w.message : w.limit;
      else if (!recovered(w, r)) *why = "no recovery within the walk";
      return recovered(w, r);
    };
    const double size = std::abs(c.d.kind == Disturbance::Kind::Impulse ? c.d.dv / P.v_d
                                                                         : c.d.height);
    c.capability = bisect(recovered(c.w, c.r) ? size : 0.0,
                          c.d.kind == Disturbance::Kind::Impulse ? 2.0 : P.l0, iters, ok,
                          &c.capability_limit, &c.capability_bounded);
    const std::vector<GaitFactors> F = gait_factors(c.w);
    std::cout << std::setprecision(4) << "  " << c.name << ": " << c.w.message
              << "; steps to recover: body " << c.r.body << ", path " << c.r.path << ", gait "
              << c.r.gait << "; capability " << c.capability
              << (c.d.kind == Disturbance::Kind::Impulse ? " x v_d" : " m") << " ("
              << c.capability_limit << ")\n";
    jc.push_back(
        {{"name", c.name}, {"description", c.description},
         {"magnitude", c.d.kind == Disturbance::Kind::Impulse ? c.d.dv : c.d.height},
         {"unit", c.d.kind == Disturbance::Kind::Impulse ? "m/s" : "m"},
         {"impulse", c.d.kind == Disturbance::Kind::Impulse ? P.m * c.d.dv : 0.0},
         {"completed", c.w.completed}, {"message", c.w.message},
         {"per_step", factors_json(F, c.w)},
         {"steps_to_recover", {{"body", c.r.body}, {"path", c.r.path}, {"gait", c.r.gait}}},
         {"max_friction", c.w.max_friction}, {"min_normal_force", c.w.min_normal},
         {"leg_length_range", {c.w.min_leg, c.w.max_leg}}, {"max_tilt", c.w.max_tilt},
         {"capability",
          {{"value", c.capability},
           {"unit", c.d.kind == Disturbance::Kind::Impulse ? "fraction of v_d lost" : "m"},
           {"bounded", c.capability_bounded},
           {"limit", c.capability_limit},
           {"bisection_iterations", iters}}}});
  }
  out["cases"] = jc;
  out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // ---- table --------------------------------------------------------------------------
  auto row = [&](const std::string& paper, const std::string& ours, bool agrees) {
    table.push_back({{"paper", paper}, {"sinew", ours}, {"agrees", agrees}});
    std::cout << (agrees ? "  agrees   " : "  DIFFERS  ") << paper << "\n            " << ours
              << "\n";
  };
  {
    std::ostringstream s;
    s << ref.steps.size() << " alternating support phases walked; forward speed at the "
      << "switch " << ref.steps.back().v_end.x() << " m/s (desired " << P.v_d
      << "), mean over a step " << RF.back().vx << " m/s; largest tilt " << ref.max_tilt * kDeg
      << " deg";
    row("the 6-DOF body on two legs walks under control laws 1-6", s.str(), ref.completed);
  }
  {  // the paper's laws 5-6 as written: constant d_x, d_y (no velocity feedback)
    Body6 b0(body6_spec_path());
    Body6Params P0 = P;
    P0.k_x = P0.k_y = 0;
    b0.set_params(P0);
    const Walk w0 = b0.walk(kSteps);
    const std::vector<GaitFactors> F0 = gait_factors(w0);
    out["constant_placement"] = {{"k_x", 0}, {"k_y", 0}, {"completed", w0.completed},
                                 {"message", w0.message}, {"per_step", factors_json(F0, w0)}};
    std::ostringstream s;
    s << "with d_x, d_y constant (k_x = k_y = 0): " << w0.message << "; "
      << "the speed is neutral and the lateral sway grows (an inverted pendulum: "
      << "multiplier cosh(omega T) per step), so the placement feeds back the velocity";
    row("laws 5-6: foot placement x_F = x_E + d_x, y_F = y_E + d_y, d_x and d_y constant",
        s.str(), w0.completed);
  }
  bool all_body = true, all_path = true;
  std::ostringstream sb, sp, sg;
  for (const Case& c : cases) {
    all_body = all_body && c.w.completed && c.r.body >= 0;
    all_path = all_path && c.w.completed && c.r.path >= 0;
    sb << c.name << " " << c.r.body << ", ";
    sp << c.name << " " << c.r.path << ", ";
    sg << c.name << " " << c.r.gait << ", ";
  }
  row("body stability: earth angles and altitude return to the region R (Definition 1)",
      "steps to return: " + sb.str().substr(0, sb.str().size() - 2), all_body);
  row("body path stability: the average velocity vector returns (Definition 2)",
      "steps to return within 2 %: " + sp.str().substr(0, sp.str().size() - 2), all_path);
  {
    const Case& c = cases[1];
    std::ostringstream s;
    s << "step up of " << c.d.height << " m: gait factors back within 2 % after " << c.r.gait
      << " steps; hole: " << cases[2].r.gait << "; impulse: " << cases[0].r.gait;
    const bool about3 = c.r.gait >= 1 && c.r.gait <= 5 && cases[2].r.gait >= 1 &&
                        cases[2].r.gait <= 5;
    row("stationary gait stability: practically back to normal after 3 steps (Fig. AII.9)",
        s.str(), about3);
  }
  {  // Fig. AII.7: the velocity error shrinks step by step
    const Case& c = cases[0];
    const std::vector<GaitFactors> F = gait_factors(c.w);
    std::ostringstream s;
    s << "|mean vx - undisturbed| per step after the push:";
    bool shrinking = c.w.completed;
    double prev = 1e300;
    for (int i = kDisturb; i < std::min<int>(kDisturb + 5, F.size()); ++i) {
      const double e = std::abs(F[i].vx - RF[i].vx);
      s << " " << std::setprecision(2) << e;
      if (i > kDisturb && e > prev) shrinking = false;
      prev = e;
    }
    row("after a 20 % speed change the velocities converge step by step (Fig. AII.7)", s.str(),
        shrinking);
  }
  {
    std::ostringstream s;
    s << "largest sustained: speed loss " << cases[0].capability << " v_d ("
      << cases[0].capability_limit << "), step up " << cases[1].capability << " m ("
      << cases[1].capability_limit << "), hole " << cases[2].capability << " m ("
      << cases[2].capability_limit << ")";
    bool bounded = true;
    for (const Case& c : cases) bounded = bounded && c.capability_bounded && c.capability > 0;
    row("disturbance capability: how large a disturbance is sustained before a limit is hit",
        s.str(), bounded);
  }

  // ---- figures --------------------------------------------------------------------------
  const double tw = ref.steps.size() > kDisturb - 2 ? ref.steps[kDisturb - 2].t_start : 0;
  {  // the walk seen from above (Fig. AII.6): centre of mass and footprints
    std::vector<double> x, y, fx1, fy1, fx2, fy2;
    for (const auto& q : ref.q) {
      x.push_back(q[0]);
      y.push_back(q[1] * 100);
    }
    for (const StepRecord& s : ref.steps) {
      (s.leg == 0 ? fx1 : fx2).push_back(s.foot.x());
      (s.leg == 0 ? fy1 : fy2).push_back(s.foot.y() * 100);
    }
    figures.push_back(
        {{"id", "figAII6_walk_top_view"},
         {"kind", "curves"},
         {"title", "Undisturbed walk seen from above"},
         {"xlabel", "x (m)"},
         {"panels",
          {{{"ylabel", "y (cm)"}, {"legend", "outside"},
            {"series",
             {series(x, y, "centre of mass"), series(fx1, fy1, "foot 1 (left)", "points"),
              series(fx2, fy2, "foot 2 (right)", "points")}}}}}});
  }
  {  // Fig. AII.7: longitudinal and lateral velocity after the push
    const Walk& w = cases[0].w;
    auto ts = [&](const Walk& x, int k, const std::string& label, const std::string& color) {
      std::vector<double> t;
      const std::vector<double> y = column(x, k, tw, 1, true, &t);
      return series(t, y, label, "line", color);
    };
    figures.push_back(
        {{"id", "figAII7_velocities"},
         {"kind", "curves"},
         {"title", "Velocities after a longitudinal impulse (-20 % forward speed)"},
         {"xlabel", "x of the centre of mass (m)"},
         {"panels",
          {{{"ylabel", "forward (m/s)"}, {"legend", "outside"},
            {"series", {ts(ref, 0, "undisturbed", "k"), ts(w, 0, "disturbed", "C1")}}},
           {{"ylabel", "lateral (m/s)"}, {"legend", "outside"},
            {"series", {ts(ref, 1, "undisturbed", "k"), ts(w, 1, "disturbed", "C1")}}}}}});
  }
  {  // Fig. AII.8: stride after the push; and the gait factors of all cases
    auto per_step = [&](const Walk& w, double GaitFactors::*f, std::vector<double>* k) {
      const std::vector<GaitFactors> F = gait_factors(w);
      std::vector<double> y;
      k->clear();
      for (size_t i = 1; i < F.size(); ++i) {
        if (!std::isfinite(F[i].*f)) continue;
        k->push_back(static_cast<double>(i));
        y.push_back(F[i].*f);
      }
      return y;
    };
    std::vector<double> k0, k1;
    json s_len = {series({}, per_step(ref, &GaitFactors::step_length, &k0), "undisturbed",
                         "line", "k"),
                  series({}, per_step(cases[0].w, &GaitFactors::step_length, &k1), "impulse",
                         "line", "C1")};
    s_len[0]["x"] = k0;
    s_len[1]["x"] = k1;
    json s_str = {series({}, per_step(ref, &GaitFactors::stride, &k0), "undisturbed", "line",
                         "k"),
                  series({}, per_step(cases[0].w, &GaitFactors::stride, &k1), "impulse",
                         "line", "C1")};
    s_str[0]["x"] = k0;
    s_str[1]["x"] = k1;
    figures.push_back({{"id", "figAII8_stride"},
                       {"kind", "curves"},
                       {"title", "Step length and stride after the impulse (at step 10)"},
                       {"xlabel", "step"},
                       {"panels",
                        {{{"ylabel", "step length (m)"}, {"legend", "outside"}, {"series", s_len}},
                         {{"ylabel", "stride (m)"}, {"legend", "outside"}, {"series", s_str}}}}});
    json st = json::array(), du = json::array();
    const char* colors[] = {"k", "C1", "C2", "C3"};
    std::vector<const Walk*> walks = {&ref, &cases[0].w, &cases[1].w, &cases[2].w};
    const char* names[] = {"undisturbed", "impulse", "step up", "hole"};
    for (int i = 0; i < 4; ++i) {
      std::vector<double> k;
      json a = series({}, per_step(*walks[i], &GaitFactors::step_time, &k), names[i], "line",
                      colors[i]);
      a["x"] = k;
      st.push_back(a);
      json d = series({}, per_step(*walks[i], &GaitFactors::duty_factor, &k), names[i], "line",
                      colors[i]);
      d["x"] = k;
      du.push_back(d);
    }
    figures.push_back({{"id", "gait_factors"},
                       {"kind", "curves"},
                       {"title", "Gait factors per step (disturbance at step 10)"},
                       {"xlabel", "step"},
                       {"panels",
                        {{{"ylabel", "step time (s)"}, {"legend", "outside"}, {"series", st}},
                         {{"ylabel", "duty factor of leg 1"}, {"legend", "outside"},
                          {"series", du}}}}});
  }
  {  // Fig. AII.9: pitch and roll after the step and the hole
    json pp = json::array(), rp = json::array(), zp = json::array();
    std::vector<const Walk*> walks = {&ref, &cases[1].w, &cases[2].w};
    const char* names[] = {"undisturbed", "step up", "hole"};
    const char* colors[] = {"k", "C2", "C3"};
    for (int i = 0; i < 3; ++i) {
      std::vector<double> t;
      json a = series({}, column(*walks[i], 4, tw, kDeg, false, &t), names[i], "line", colors[i]);
      a["x"] = t;
      pp.push_back(a);
      json r = series({}, column(*walks[i], 5, tw, kDeg, false, &t), names[i], "line", colors[i]);
      r["x"] = t;
      rp.push_back(r);
      json z = series({}, column(*walks[i], 2, tw, 1, false, &t), names[i], "line", colors[i]);
      z["x"] = t;
      zp.push_back(z);
    }
    figures.push_back({{"id", "figAII9_pitch_roll"},
                       {"kind", "curves"},
                       {"title", "Pitch, roll and altitude after a step up and a hole (20 % of the leg)"},
                       {"xlabel", "x of the centre of mass (m)"},
                       {"panels",
                        {{{"ylabel", "pitch (deg)"}, {"legend", "outside"}, {"series", pp}},
                         {{"ylabel", "roll (deg)"}, {"legend", "outside"}, {"series", rp}},
                         {{"ylabel", "altitude (m)"}, {"legend", "outside"}, {"series", zp}}}}});
  }
  return out;
}

}  // namespace sinew::vukobratovic
