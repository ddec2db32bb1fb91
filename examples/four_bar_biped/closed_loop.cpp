#include "examples/four_bar_biped/closed_loop.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "examples/four_bar_biped/parametrisation.h"
#include "runtime/dynamics/forward_dynamics.h"
#include "runtime/gait/gait_impact.h"
#include "runtime/gait/walking.h"

namespace sinew::biped {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// the reference is tabulated on this many intervals per phase, over tau in [0, kTauMax]
// (a late impact runs past the planned end: the cubics are extrapolated), and interpolated
// by cubic Lagrange polynomials: error ~ (T/kIntervals)^4 u'''' ~ 1e-10 N m here
constexpr int kIntervals = 400;
constexpr double kTauMax = 1.25;
// output times every kDipGrid over [T - kDipBefore, T + kDipAfter] around a phase's planned
// end T (Walker::run_phase), s
constexpr double kDipGrid = 1e-4, kDipBefore = 2e-3, kDipAfter = 1e-2;

// the gains in actuator order (hip_1, knee_1, ankle_1, hip_2, knee_2, ankle_2)
void gains(const ClosedLoopOptions& o, Vec& kp, Vec& kd) {
  kp.resize(6);
  kd.resize(6);
  kp << Vec::Constant(3, o.kp_stance), Vec::Constant(3, o.kp_swing);
  kd << Vec::Constant(3, o.kd_stance), Vec::Constant(3, o.kd_swing);
}

State blank(int n) {
  State s;
  s.q = s.qd = s.qdd = Vec::Zero(n);
  s.Jq = s.Jqd = s.Jqdd = Mat::Zero(n, 0);
  return s;
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(4);
  s << v;
  return s.str();
}

// The phases of the plan, as in gait_problem.cpp (the same held rows, independents and
// dependents), with the reference of the actuated joints and the feed-forward torques.
class Plan {
 public:
  Plan(const BipedKernels& b, const GaitProblem& prob, const Vec& P) : b_(b) {
    ev_ = prob.evaluate(P, false, true);
    const Leg &l1 = b.leg(0), &l2 = b.leg(1);
    pc_[0].held = {{l1.heel, 0}, {l1.heel, 1}, {l2.toe, 0}, {l2.toe, 1}};
    pc_[0].independent = {l1.hip, l1.knee, l1.ankle, l2.hip, l2.knee};
    pc_[0].dependent = {0, 1, 2};
    pc_[1].held = {{l1.heel, 0}, {l1.heel, 1}, {l1.toe, 1}};
    pc_[1].independent = b.actuated();
    pc_[1].dependent = {0, 1, 2};
    for (const Leg* l : {&l1, &l2})
      for (int c : l->passive) {
        pc_[0].dependent.push_back(c);
        pc_[1].dependent.push_back(c);
      }
    pc_[0].dependent.push_back(l2.ankle);
    // the step start's rear foot flat: toe 2's x free, heel 2's y held instead
    flat_ = pc_[0];
    flat_.held = {{l1.heel, 0}, {l1.heel, 1}, {l2.toe, 1}, {l2.heel, 1}};
    for (int ph = 0; ph < 2; ++ph) {
      const GaitSample *first = nullptr, *last = nullptr;
      for (const GaitSample& s : ev_.samples)
        if (s.phase == ph) {
          if (!first) first = &s;
          last = &s;
        }
      if (!first) throw std::runtime_error("closed loop: the plan has no samples of phase " + std::to_string(ph));
      a_[ph] = *first;
      z_[ph] = *last;
      h_[ph] = ph == 0 ? ev_.T_ds : ev_.T - ev_.T_ds;
      const Mat cp = b.contact_positions(first->q);
      target_[ph] = Vec(static_cast<Eigen::Index>(pc_[ph].held.size()));
      for (size_t r = 0; r < pc_[ph].held.size(); ++r)
        target_[ph][static_cast<Eigen::Index>(r)] =
            pc_[ph].held[r].second == 1 ? 0.0 : cp(pc_[ph].held[r].first, 0);
      tabulate(ph);
    }
  }

  const GaitEvaluation& ev() const { return ev_; }
  const PhaseConstraints& constraints(int ph) const { return pc_[ph]; }
  double duration(int ph) const { return h_[ph]; }
  const GaitSample& start(int ph) const { return a_[ph]; }
  const GaitSample& end(int ph) const { return z_[ph]; }

  // the full planned state of phase ph at local time t (Newton on the loops and held rows)
  // and its torques
  void exact(int ph, double t, Vec& q, Vec& qd, Vec& u) const {
    const PhaseConstraints& pc = pc_[ph];
    State X = blank(b_.n());
    const double tau = t / h_[ph];
    for (int c : pc.independent) {
      const Hermite hm = hermite(tau, a_[ph].q[c], a_[ph].qd[c], z_[ph].q[c], z_[ph].qd[c], h_[ph]);
      X.q[c] = hm.q;
      X.qd[c] = hm.qd;
      X.qdd[c] = hm.qdd;
    }
    // Newton from the nearest sample of the plan
    const GaitSample* near = &a_[ph];
    for (const GaitSample& s : ev_.samples)
      if (s.phase == ph && std::abs(s.t - (ph == 0 ? 0 : ev_.T_ds) - t) <
                               std::abs(near->t - (ph == 0 ? 0 : ev_.T_ds) - t))
        near = &s;
    Vec guess(static_cast<Eigen::Index>(pc.dependent.size()));
    for (size_t i = 0; i < pc.dependent.size(); ++i) guess[static_cast<Eigen::Index>(i)] = near->q[pc.dependent[i]];
    complete_state(b_, pc, target_[ph], Mat::Zero(target_[ph].size(), 0), guess, X, true);
    q = X.q;
    qd = X.qd;
    u = inverse_dynamics(b_, pc.held, X).u;
  }

  // the reference of the six actuated joints (actuator order) at local time t, interpolated
  void reference(int ph, double t, JointReference& r) const {
    const Table& T = table_[ph];
    const double s = std::clamp(t / h_[ph], 0.0, kTauMax) / T.dtau;
    const int last = static_cast<int>(T.u.size()) - 1;
    const int i0 = std::clamp(static_cast<int>(std::floor(s)) - 1, 0, last - 3);
    double w[4];
    for (int j = 0; j < 4; ++j) {
      w[j] = 1;
      for (int k = 0; k < 4; ++k)
        if (k != j) w[j] *= (s - (i0 + k)) / static_cast<double>(j - k);
    }
    r.q = r.qd = r.u = Vec::Zero(6);
    for (int j = 0; j < 4; ++j) {
      r.q += w[j] * T.q[static_cast<size_t>(i0 + j)];
      r.qd += w[j] * T.qd[static_cast<size_t>(i0 + j)];
      r.u += w[j] * T.u[static_cast<size_t>(i0 + j)];
    }
  }

  // x = (q, qd) of the double-support independents
  Vec reduce(const Vec& q, const Vec& qd) const {
    const std::vector<int>& ind = pc_[0].independent;
    const int m = static_cast<int>(ind.size());
    Vec x(2 * m);
    for (int i = 0; i < m; ++i) {
      x[i] = q[ind[static_cast<size_t>(i)]];
      x[m + i] = qd[ind[static_cast<size_t>(i)]];
    }
    return x;
  }
  // the step start with reduced state x: heel 1 at (0, 0), foot 2 flat, J qd = 0 for the
  // loops and the two pinned points. false when the configuration cannot be closed.
  bool expand(const Vec& x, Vec& q, Vec& qd) const {
    const std::vector<int>& ind = pc_[0].independent;
    const int m = static_cast<int>(ind.size());
    State s = blank(b_.n());
    for (int i = 0; i < m; ++i) {
      s.q[ind[static_cast<size_t>(i)]] = x[i];
      s.qd[ind[static_cast<size_t>(i)]] = x[m + i];
    }
    Vec guess(static_cast<Eigen::Index>(flat_.dependent.size()));
    for (size_t i = 0; i < flat_.dependent.size(); ++i) guess[static_cast<Eigen::Index>(i)] = a_[0].q[flat_.dependent[i]];
    try {
      complete_state(b_, flat_, Vec::Zero(4), Mat::Zero(4, 0), guess, s, false);
      Vec target = Vec::Zero(4);
      target[2] = b_.contact_positions(s.q)(b_.leg(1).toe, 0);
      for (size_t i = 0; i < pc_[0].dependent.size(); ++i) guess[static_cast<Eigen::Index>(i)] = s.q[pc_[0].dependent[i]];
      complete_state(b_, pc_[0], target, Mat::Zero(4, 0), guess, s, true);
    } catch (const std::runtime_error&) {
      return false;
    }
    q = s.q;
    qd = s.qd;
    return true;
  }

 private:
  struct Table {
    double dtau = 0;
    std::vector<Vec> q, qd, u;  // actuated joints, actuator order
  };
  void tabulate(int ph) {
    Table& T = table_[ph];
    const int nodes = static_cast<int>(std::ceil(kIntervals * kTauMax)) + 1;
    T.dtau = kTauMax / (nodes - 1);
    Vec q, qd, u;
    for (int i = 0; i < nodes; ++i) {
      exact(ph, i * T.dtau * h_[ph], q, qd, u);
      Vec qa(6), qda(6);
      for (int j = 0; j < 6; ++j) {
        qa[j] = q[b_.actuated()[static_cast<size_t>(j)]];
        qda[j] = qd[b_.actuated()[static_cast<size_t>(j)]];
      }
      T.q.push_back(qa);
      T.qd.push_back(qda);
      T.u.push_back(u);
      // the free foot points between the optimisation's nodes (it checks them at its
      // Gauss nodes only)
      const double tau = i * T.dtau;
      if (tau > 1 + 1e-12) continue;
      const Mat cp = b_.contact_positions(q);
      const Leg &l1 = b_.leg(0), &l2 = b_.leg(1);
      const int pts[2][2] = {{l1.toe, l2.heel}, {l2.heel, l2.toe}};
      for (int k = 0; k < 2; ++k) {
        Clearance& c = clearance_[ph][k];
        c.contact = pts[ph][k];
        const double y = cp(c.contact, 1);
        // the ends touch by design (toe-off, touchdown): look inside
        if (tau > 0.02 && tau < 0.98 && y < c.height) {
          c.height = y;
          c.t = tau * h_[ph];
        }
      }
    }
  }

 public:
  struct Clearance {
    int contact = -1;
    double height = std::numeric_limits<double>::infinity(), t = 0;  // lowest, and when
  };
  const Clearance& clearance(int ph, int k) const { return clearance_[ph][k]; }

 private:
  Clearance clearance_[2][2];

  const BipedKernels& b_;
  GaitEvaluation ev_;
  PhaseConstraints pc_[2], flat_;
  GaitSample a_[2], z_[2];
  double h_[2] = {0, 0};
  Vec target_[2];
  Table table_[2];
};

// Everything one step needs: the model seen by the simulator, the plan, the controllers.
struct Walker {
  const BipedKernels& b;
  const Plan& plan;
  ClosedLoopOptions opt;
  DynamicModel model;
  Vec p;
  double mu = 0, mg = 0;
  Controller control[2];
  Vec kp, kd;  // actuator order
  Mat swap;

  Walker(const BipedKernels& bk, const Plan& pl, const ClosedLoopOptions& o, double friction)
      : b(bk), plan(pl), opt(o), model(bk.kernels(), dynamic_model_info(bk.kernels())),
        p(model.default_params()), mu(friction), mg(bk.total_mass() * 9.81) {
    gains(opt, kp, kd);
    for (int ph = 0; ph < 2; ++ph)
      control[ph] = tracking_controller(
          model, p, b.actuated(),
          [this, ph](double t, JointReference& r) { plan.reference(ph, t, r); }, kp, kd);
    const int n = b.n();
    swap = Mat::Zero(n, n);
    for (int c : {0, 1, 2}) swap(c, c) = 1;
    auto pair = [&](int a, int c) { swap(a, c) = swap(c, a) = 1; };
    const Leg &l1 = b.leg(0), &l2 = b.leg(1);
    pair(l1.hip, l2.hip);
    pair(l1.knee, l2.knee);
    pair(l1.ankle, l2.ankle);
    for (size_t i = 0; i < l1.passive.size(); ++i) pair(l1.passive[i], l2.passive[i]);
  }

  struct Phase {
    bool ok = false;
    std::string message;
    Vec q, qd;  // just before the end impact
    double t = kNaN;
    Trajectory tr;
    int unplanned = 0;
    double imposed_gap = kNaN;  // touchdown imposed at the planned end this far above, m
  };

  // phase ph from (q, qd) with `contacts` held until `end` touches the ground
  Phase run_phase(int ph, const Vec& q, const Vec& qd, const std::vector<int>& contacts, int end,
                  double output_step) const {
    SimulationOptions so = opt.simulation;
    so.stop_after_impact_of.clear();
    EventHook hook;
    hook.name = "touchdown of " + model.contact_name(end);
    hook.guard = [this, end](double, const Vec& qq, const Vec&) {
      return model.contact_positions(qq, p)(end, model.contact_dim() - 1);
    };
    hook.direction = -1;
    hook.action = [](double, Vec&, Vec&) { return false; };
    so.hooks = {hook};
    // the grazing-touchdown variant: the phase also ends at its planned duration, and the end
    // point counts as touching down there when it is within touchdown_gap of the ground
    if (opt.touchdown_gap > 0 && ph == 1) {
      EventHook at_end;
      at_end.name = "planned end of the phase";
      const double h = plan.duration(ph);
      at_end.guard = [h](double t, const Vec&, const Vec&) { return h - t; };
      at_end.direction = -1;
      at_end.action = [](double, Vec&, Vec&) { return false; };
      so.hooks.push_back(at_end);
    }
    const double tmax = 2 * plan.duration(ph) + 0.2;
    std::vector<double> times;
    for (int i = 0; i * output_step < tmax; ++i) times.push_back(i * output_step);
    // CVODE looks for a sign change of the touchdown root only between its step ends and the
    // output times, and the planned swing heel dips only ~4 um below the ground for ~3 ms
    // after the planned end before its (extrapolated) path rises again: a BDF step across the
    // whole dip misses the touchdown (seen in step 7 of the four-bar with samples every 5 ms).
    // Output times every kDipGrid around the planned end resolve the dip.
    const double h = plan.duration(ph);
    for (double t = h - kDipBefore; t < h + kDipAfter; t += kDipGrid) times.push_back(t);
    times.push_back(tmax);
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end()), times.end());
    Phase r;
    r.tr = simulate(model, q, qd, p, ContactSet{contacts}, times, so, control[ph]);
    const Trajectory& tr = r.tr;
    const bool hooked = !tr.events.empty() && tr.events.back().kind == SimulationEvent::Kind::Hook;
    if (hooked && tr.events.back().hook == 1) {
      const double gap = model.contact_positions(tr.samples.back().q, p)(end, model.contact_dim() - 1);
      if (gap > opt.touchdown_gap) {
        r.message = "'" + model.contact_name(end) + "' is " + fmt(gap * 1e3) +
                    " mm above the ground at the planned end of the phase";
        return r;
      }
      r.imposed_gap = gap;
    }
    for (size_t i = 0; i + (hooked ? 1 : 0) < tr.events.size(); ++i) {
      ++r.unplanned;
      r.message += (r.message.empty() ? "" : "; ") + tr.events[i].message;
    }
    if (!hooked) {
      r.message = "no touchdown of '" + model.contact_name(end) + "': " + tr.message +
                  (r.message.empty() ? "" : " (" + r.message + ")");
      return r;
    }
    std::vector<int> now = tr.samples.back().contacts, want = contacts;
    std::sort(now.begin(), now.end());
    std::sort(want.begin(), want.end());
    if (now != want) {
      r.message = "a contact broke before the touchdown of '" + model.contact_name(end) +
                  "': " + r.message;
      return r;
    }
    r.ok = true;
    r.t = tr.events.back().t;
    r.q = tr.samples.back().q;
    r.qd = tr.samples.back().qd;
    return r;
  }

  // the plan's impact: touching `touch`, the old stance `stance`, `stay` staying
  sinew::GaitImpact impact(const Vec& q, const Vec& qd, int touch, const std::vector<int>& stance,
                    int stay) const {
    GaitImpactOptions io;
    io.friction = mu;
    return gait_impact(model, q, qd, p, ContactSet{{touch}}, ContactSet{stance},
                       ContactSet{{stay}}, io);
  }

  // The planned outcome, applied when it is physical or misses by at most the stated
  // tolerances (a soft touchdown the optimiser made impulse-free sits on the sign boundary,
  // where the signs are noise); marginal: accepted only thanks to the tolerances.
  bool accept(const sinew::GaitImpact& g, bool& marginal) const {
    const ImpactResult& r = g.result();
    bool strict = g.expected_consistent && g.expected_in_cone, loose = true;
    for (const ContactForce& f : r.contact_impulses)
      if (f.normal < -opt.impulse_tolerance ||
          f.tangential.norm() - mu * f.normal > opt.impulse_tolerance)
        loose = false;
    for (double v : r.takeoff_velocity)
      if (v < -opt.takeoff_tolerance) loose = false;
    marginal = !strict && loose;
    return strict || loose;
  }

  struct StepRun {
    bool ok = false;
    std::string message;
    ClosedLoopStep report;
    Vec q, qd;  // the next step's start (relabelled), when ok
    Phase ds, ss;
  };

  // One step from the start (q, qd); checks: with `check` the reactions at the samples.
  StepRun step(const Vec& q0, const Vec& qd0, bool check) const {
    const Leg &l1 = b.leg(0), &l2 = b.leg(1);
    StepRun s;
    ClosedLoopStep& rep = s.report;
    const double dt = check ? opt.output_step : 10.0;
    s.ds = run_phase(0, q0, qd0, {l1.heel, l2.toe}, l1.toe, dt);
    rep.unplanned_events = s.ds.unplanned;
    if (!s.ds.ok) {
      s.message = rep.message = "double support: " + s.ds.message;
      return s;
    }
    const double Tds = plan.duration(0), T = Tds + plan.duration(1);
    rep.toe_impact_time_error = s.ds.t - Tds;
    rep.toe_position_error = b.contact_positions(s.ds.q)(l1.toe, 0) -
                             b.contact_positions(plan.end(0).q)(l1.toe, 0);
    const sinew::GaitImpact g1 = impact(s.ds.q, s.ds.qd, l1.toe, {l1.heel, l2.toe}, l1.heel);
    rep.toe_outcome = g1.message;
    rep.impulse_margin_toe = g1.margin;
    rep.toe_outcome_planned = g1.expected_consistent && g1.expected_in_cone;
    rep.toe_consistent_outcomes = static_cast<int>(g1.consistent.size());
    if (!accept(g1, rep.toe_outcome_marginal)) {
      s.message = rep.message = "toe impact: the planned outcome is not physical: " + g1.message;
      if (check) reactions(s);
      return s;
    }
    s.ss = run_phase(1, s.ds.q, g1.result().qd_plus, g1.result().held.active, l2.heel, dt);
    rep.unplanned_events += s.ss.unplanned;
    if (!s.ss.ok) {
      s.message = rep.message = "flat foot: " + s.ss.message;
      if (check) reactions(s);
      return s;
    }
    rep.heel_impact_time_error = s.ds.t + s.ss.t - T;
    rep.heel_touchdown_gap = s.ss.imposed_gap;
    const Mat cp = b.contact_positions(s.ss.q);
    rep.step_length_error = cp(l2.heel, 0) - b.contact_positions(s.ds.q)(l1.heel, 0) - plan.ev().d;
    const sinew::GaitImpact g2 = impact(s.ss.q, s.ss.qd, l2.heel, g1.result().held.active, l1.toe);
    rep.heel_outcome = g2.message;
    rep.impulse_margin_heel = g2.margin;
    rep.heel_outcome_planned = g2.expected_consistent && g2.expected_in_cone;
    rep.heel_consistent_outcomes = static_cast<int>(g2.consistent.size());
    if (!accept(g2, rep.heel_outcome_marginal)) {
      s.message = rep.message = "heel impact at " + fmt(s.ds.t + s.ss.t) + " s (planned " + fmt(T) +
                                " s), step length error " + fmt(rep.step_length_error) +
                                " m: the planned outcome is not physical: " + g2.message;
      if (check) reactions(s);
      return s;
    }
    s.q = swap * s.ss.q;
    s.q[0] -= cp(l2.heel, 0);
    s.qd = swap * g2.result().qd_plus;
    if (check) reactions(s);
    s.ok = true;
    s.message = rep.message = "toe impact at " + fmt(s.ds.t) + " s, heel impact at " +
                              fmt(s.ds.t + s.ss.t) + " s" +
                              (rep.unplanned_events ? "; unplanned events" : "");
    rep.ok = true;
    return s;
  }

  // the reactions and the CoP at the samples of both phases, against the plan's constraints
  void reactions(StepRun& s) const {
    ClosedLoopStep& rep = s.report;
    const Leg& l1 = b.leg(0);
    for (int ph = 0; ph < 2; ++ph) {
      const Trajectory& tr = ph == 0 ? s.ds.tr : s.ss.tr;
      for (const TrajectorySample& x : tr.samples) {
        if (&x == &tr.samples.back()) continue;  // the touchdown instant: the impact's
        const Vec tau = control[ph](x.t, x.q, x.qd);
        JointReference r;
        plan.reference(ph, x.t, r);
        for (int j = 0; j < 6; ++j) {
          const int c = b.actuated()[static_cast<size_t>(j)];
          rep.max_feedback_torque =
              std::max(rep.max_feedback_torque,
                       std::abs(kp[j] * (r.q[j] - x.q[c]) + kd[j] * (r.qd[j] - x.qd[c])));
        }
        const ForwardDynamics fd = forward_dynamics(model, x.q, x.qd, tau, p, ContactSet{x.contacts});
        const Mat cp = model.contact_positions(x.q, p);
        double fx[2] = {0, 0}, fy[2] = {0, 0}, mom = 0;
        for (const ContactForce& f : fd.contact_forces) {
          const int foot = (f.contact == l1.heel || f.contact == l1.toe) ? 0 : 1;
          fx[foot] += f.tangential[0];
          fy[foot] += f.normal;
          rep.normal_violation = std::max(rep.normal_violation, -f.normal / mg);
          if (foot == 0) mom += cp(f.contact, 0) * f.normal;
        }
        for (int foot = 0; foot < 2; ++foot)
          if (fy[foot] != 0 || fx[foot] != 0)
            rep.friction_violation =
                std::max(rep.friction_violation, (std::abs(fx[foot]) - mu * fy[foot]) / mg);
        if (ph == 1) {
          const double cop = mom / fy[0];
          const double out = std::max(cp(l1.heel, 0) - cop, cop - cp(l1.toe, 0));
          rep.zmp_violation = std::max(rep.zmp_violation, std::isfinite(cop) ? out : 1.0);
        }
      }
    }
    rep.zmp_violation = std::max(rep.zmp_violation, 0.0);
    rep.friction_violation = std::max(rep.friction_violation, 0.0);
  }
};

std::function<bool(const Vec&, Vec&)> make_map(const Plan& plan, const Walker& w) {
  return [&plan, &w](const Vec& x, Vec& next) {
    Vec q0, qd0;
    if (!plan.expand(x, q0, qd0)) return false;
    const Walker::StepRun s = w.step(q0, qd0, false);
    if (!s.ok) return false;
    next = plan.reduce(s.q, s.qd);
    return true;
  };
}

std::vector<std::string> reduced_names(const BipedKernels& b, const Plan& plan) {
  std::vector<std::string> v;
  for (int c : plan.constraints(0).independent) v.push_back(b.q_names()[c]);
  for (int c : plan.constraints(0).independent) v.push_back(b.q_names()[c] + "_dot");
  return v;
}

}  // namespace

StepToStepMap step_to_step_map(const BipedKernels& b, const GaitProblem& prob,
                               const Eigen::VectorXd& P, const ClosedLoopOptions& options) {
  auto plan = std::make_shared<const Plan>(b, prob, P);
  auto walker = std::make_shared<const Walker>(b, *plan, options, prob.config().friction);
  StepToStepMap m;
  const auto inner = make_map(*plan, *walker);
  m.map = [plan, walker, inner](const Vec& x, Vec& next) { return inner(x, next); };
  m.x_ref = plan->reduce(plan->start(0).q, plan->start(0).qd);
  m.coordinates = reduced_names(b, *plan);
  return m;
}

ClosedLoopResult simulate_closed_loop(const BipedKernels& b, const GaitProblem& prob,
                                      const Eigen::VectorXd& P, const ClosedLoopOptions& opt,
                                      const std::string& knee) {
  ClosedLoopResult res;
  res.knee = knee;
  res.options = opt;
  const Plan plan(b, prob, P);
  const Walker w(b, plan, opt, prob.config().friction);
  // the interpolated reference against the plan's own samples
  for (const GaitSample& s : plan.ev().samples) {
    JointReference r;
    plan.reference(s.phase, s.t - (s.phase == 0 ? 0 : plan.ev().T_ds), r);
    res.reference_check = std::max(res.reference_check, (r.u - s.u).lpNorm<Eigen::Infinity>());
  }
  res.reduced_coordinates = reduced_names(b, plan);
  for (int ph = 0; ph < 2; ++ph)
    for (int k = 0; k < 2; ++k) {
      const Plan::Clearance& c = plan.clearance(ph, k);
      res.plan_clearance.push_back({w.model.contact_name(c.contact),
                                    ph == 0 ? "double support" : "flat foot", c.height, c.t});
    }
  const Vec xref = plan.reduce(plan.start(0).q, plan.start(0).qd);
  const int m = static_cast<int>(xref.size()) / 2;
  Vec q = plan.start(0).q, qd = plan.start(0).qd;
  double t0 = 0;
  res.cyclic = true;
  Vec x_last;
  for (int k = 0; k < opt.steps; ++k) {
    const Vec x = plan.reduce(q, qd);
    x_last = x;
    Walker::StepRun s = w.step(q, qd, true);
    ClosedLoopStep& rep = s.report;
    rep.start_error_q = (x.head(m) - xref.head(m)).lpNorm<Eigen::Infinity>();
    rep.start_error_qd = (x.tail(m) - xref.tail(m)).lpNorm<Eigen::Infinity>();
    if (rep.start_error_q > opt.tolerance_q || rep.start_error_qd > opt.tolerance_qd)
      res.cyclic = false;
    if (opt.trajectories) {
      const Leg& l1 = b.leg(0);
      for (int ph = 0; ph < 2; ++ph) {
        const Trajectory& tr = ph == 0 ? s.ds.tr : s.ss.tr;
        const double off = t0 + (ph == 0 ? 0 : s.ds.t);
        for (const TrajectorySample& x1 : tr.samples) {
          JointReference r;
          plan.reference(ph, x1.t, r);
          res.t.push_back(off + x1.t);
          res.q_sim.emplace_back(x1.q[l1.hip], x1.q[l1.knee], x1.q[l1.ankle]);
          res.q_ref.emplace_back(r.q[0], r.q[1], r.q[2]);
        }
        if (!std::isfinite(s.ds.t)) break;
      }
    }
    res.steps.push_back(rep);
    if (!s.ok) {
      res.cyclic = false;
      res.message = "step " + std::to_string(k + 1) + ": " + s.message;
      break;
    }
    ++res.steps_completed;
    if (rep.unplanned_events) res.cyclic = false;
    t0 += s.ds.t + s.ss.t;
    q = s.q;
    qd = s.qd;
  }
  if (res.message.empty())
    res.message = std::to_string(res.steps_completed) + " steps" +
                  (res.cyclic ? ", cyclic within the tolerances" : ", NOT cyclic within the tolerances");
  if (!opt.poincare || res.steps_completed < opt.steps) return res;
  // The step-to-step map on x; its fixed point: the start of the last step simulated (the
  // closed loop has converged there when it is stable), refined by a Newton step.
  const StepMap map = make_map(plan, w);
  Vec xs = plan.reduce(q, qd);  // the start of the step after the last
  double h = opt.fd_step;
  MapLinearisation L = linearise_map(map, xs, h);
  for (int retry = 0; retry < 2 && !L.ok; ++retry) {
    h /= 10;
    L = linearise_map(map, xs, h);
  }
  if (L.ok && opt.newton_step && (L.image - xs).lpNorm<Eigen::Infinity>() > 1e-9) {
    const Mat I = Mat::Identity(2 * m, 2 * m);
    const Vec x1 = xs + (I - L.jacobian).fullPivLu().solve(L.image - xs);
    MapLinearisation L1 = linearise_map(map, x1, h);
    if (L1.ok && (L1.image - x1).lpNorm<Eigen::Infinity>() < (L.image - xs).lpNorm<Eigen::Infinity>()) {
      xs = x1;
      L = L1;
    }
  }
  res.poincare_ok = L.ok;
  res.poincare_message = L.message;
  res.fd_step_used = L.ok ? h : 0;
  if (!L.ok) return res;
  res.fixed_point = xs;
  res.fixed_point_residual = (L.image - xs).lpNorm<Eigen::Infinity>();
  res.eigenvalues = L.eigenvalues;
  res.spectral_radius = L.spectral_radius;
  return res;
}

nlohmann::json closed_loop_json(const ClosedLoopResult& r) {
  nlohmann::json j;
  auto col = [&](auto get) {
    nlohmann::json a = nlohmann::json::array();
    for (const ClosedLoopStep& s : r.steps) {
      const nlohmann::json v = get(s);
      // not reached (the step failed before): null
      a.push_back(v.is_number_float() && !std::isfinite(v.template get<double>()) ? nlohmann::json(nullptr) : v);
    }
    return a;
  };
  j["steps"] = r.options.steps;
  j["steps_completed"] = r.steps_completed;
  j["cyclic"] = r.cyclic;
  j["message"] = r.message;
  j["gains"] = {{"stance", {{"kp", r.options.kp_stance}, {"kd", r.options.kd_stance}}},
                {"swing", {{"kp", r.options.kp_swing}, {"kd", r.options.kd_swing}}},
                {"kp_unit", "N m/rad"}, {"kd_unit", "N m s/rad"},
                {"joints", "stance: hip_1, knee motor 1, ankle_1 (the front leg of the double "
                           "support, the stance leg of the flat foot); swing: those of leg 2"}};
  j["touchdown_gap"] = r.options.touchdown_gap;
  j["impact_tolerance"] = {{"impulse", r.options.impulse_tolerance}, {"takeoff_velocity", r.options.takeoff_tolerance},
                           {"what", "the planned impact outcome is applied when its normal impulses >= -impulse (N s), "
                                    "|i_t| - mu i_n <= impulse and take-off velocities >= -takeoff_velocity (m/s)"}};
  j["tolerance"] = {{"q", r.options.tolerance_q}, {"qd", r.options.tolerance_qd},
                    {"what", "inf-norm of the reduced start state minus the optimised one (rad, rad/s)"}};
  j["reference_check"] = r.reference_check;
  nlohmann::json cl = nlohmann::json::array();
  for (const ClosedLoopResult::Clearance& c : r.plan_clearance)
    cl.push_back({{"point", c.point}, {"phase", c.phase}, {"min_height", c.height}, {"t", c.t}});
  j["plan_clearance"] = cl;
  j["start_error_q"] = col([](const ClosedLoopStep& s) { return s.start_error_q; });
  j["start_error_qd"] = col([](const ClosedLoopStep& s) { return s.start_error_qd; });
  j["toe_impact_time_error"] = col([](const ClosedLoopStep& s) { return s.toe_impact_time_error; });
  j["heel_impact_time_error"] = col([](const ClosedLoopStep& s) { return s.heel_impact_time_error; });
  j["toe_position_error"] = col([](const ClosedLoopStep& s) { return s.toe_position_error; });
  j["step_length_error"] = col([](const ClosedLoopStep& s) { return s.step_length_error; });
  j["zmp_violation"] = col([](const ClosedLoopStep& s) { return s.zmp_violation; });
  j["friction_violation"] = col([](const ClosedLoopStep& s) { return s.friction_violation; });
  j["normal_force_violation"] = col([](const ClosedLoopStep& s) { return s.normal_violation; });
  j["impulse_margin_toe"] = col([](const ClosedLoopStep& s) { return s.impulse_margin_toe; });
  j["impulse_margin_heel"] = col([](const ClosedLoopStep& s) { return s.impulse_margin_heel; });
  j["toe_outcome_planned"] = col([](const ClosedLoopStep& s) { return s.toe_outcome_planned; });
  j["heel_outcome_planned"] = col([](const ClosedLoopStep& s) { return s.heel_outcome_planned; });
  j["toe_consistent_outcomes"] = col([](const ClosedLoopStep& s) { return s.toe_consistent_outcomes; });
  j["heel_consistent_outcomes"] = col([](const ClosedLoopStep& s) { return s.heel_consistent_outcomes; });
  j["toe_outcome_marginal"] = col([](const ClosedLoopStep& s) { return s.toe_outcome_marginal; });
  j["heel_outcome_marginal"] = col([](const ClosedLoopStep& s) { return s.heel_outcome_marginal; });
  j["heel_touchdown_gap"] = col([](const ClosedLoopStep& s) { return s.heel_touchdown_gap; });
  j["toe_outcome"] = col([](const ClosedLoopStep& s) { return s.toe_outcome; });
  j["heel_outcome"] = col([](const ClosedLoopStep& s) { return s.heel_outcome; });
  j["max_feedback_torque"] = col([](const ClosedLoopStep& s) { return s.max_feedback_torque; });
  j["unplanned_events"] = col([](const ClosedLoopStep& s) { return s.unplanned_events; });
  j["step_messages"] = col([](const ClosedLoopStep& s) { return s.message; });
  nlohmann::json re = nlohmann::json::array(), im = nlohmann::json::array();
  for (Eigen::Index i = 0; i < r.eigenvalues.size(); ++i) {
    re.push_back(r.eigenvalues[i].real());
    im.push_back(r.eigenvalues[i].imag());
  }
  j["poincare_eigenvalues"] = {{"real", re}, {"imag", im}};
  j["spectral_radius"] = r.poincare_ok ? nlohmann::json(r.spectral_radius) : nlohmann::json(nullptr);
  j["poincare"] = {{"ok", r.poincare_ok},
                   {"message", r.poincare_message},
                   {"coordinates", r.reduced_coordinates},
                   {"fixed_point", std::vector<double>(r.fixed_point.data(), r.fixed_point.data() + r.fixed_point.size())},
                   {"fixed_point_residual", r.fixed_point_residual},
                   {"fd_step", r.options.fd_step},
                   {"fd_step_used", r.fd_step_used}};
  return j;
}

nlohmann::json closed_loop_figures(const std::vector<ClosedLoopResult>& results) {
  nlohmann::json figs = nlohmann::json::array();
  auto series = [](const std::vector<double>& x, const std::vector<double>& y,
                   const std::string& label, const std::string& style, const std::string& color) {
    return nlohmann::json{{"x", x}, {"y", y}, {"label", label}, {"style", style}, {"color", color}};
  };
  nlohmann::json eig = nlohmann::json::array();
  {
    std::vector<double> cx, cy;
    for (int i = 0; i <= 200; ++i) {
      cx.push_back(std::cos(2 * M_PI * i / 200));
      cy.push_back(std::sin(2 * M_PI * i / 200));
    }
    eig.push_back(series(cx, cy, "unit circle", "line", "0.5"));
  }
  const char* colors[] = {"C0", "C3"};
  int ci = 0;
  for (const ClosedLoopResult& r : results) {
    const std::string color = colors[ci++ % 2];
    if (!r.t.empty()) {
      nlohmann::json panels = nlohmann::json::array();
      const char* names[] = {"hip 1 (rad)", "knee motor 1 (rad)", "ankle 1 (rad)"};
      std::vector<double> err(r.t.size());
      for (int j = 0; j < 3; ++j) {
        std::vector<double> a, c;
        for (size_t i = 0; i < r.t.size(); ++i) {
          a.push_back(r.q_sim[i][j]);
          c.push_back(r.q_ref[i][j]);
          err[i] = std::max(j ? err[i] : 0.0, std::abs(a.back() - c.back()));
        }
        // one legend, beside the top panel
        nlohmann::json panel = {{"ylabel", names[j]},
                                {"series", {series(r.t, a, j ? "" : "simulated", "line", "C0"),
                                            series(r.t, c, j ? "" : "optimised reference", "dashed", "C1")}}};
        if (j == 0) panel["legend"] = "outside";
        panels.push_back(panel);
      }
      for (double& e : err) e = std::max(e, 1e-12);
      panels.push_back({{"ylabel", "max |q - q_ref| (rad)"},
                        {"series", {series(r.t, err, "", "line", "C0")}},
                        {"logy", true}});
      figs.push_back({{"id", "closed_loop_" + r.knee},
                      {"kind", "curves"},
                      {"title", "Closed loop, " + r.knee + " knee" +
                                    (r.options.touchdown_gap > 0 ? ", touchdown imposed" : "") + ": " +
                                    (r.steps_completed == r.options.steps
                                         ? std::to_string(r.steps_completed) + " steps (front leg)"
                                         : "step " + std::to_string(r.steps_completed + 1) +
                                               " fails at t = " + fmt(r.t.back()) + " s")},
                      {"xlabel", "t (s)"},
                      {"panels", panels}});
    }
    std::vector<double> er, ei;
    for (Eigen::Index i = 0; i < r.eigenvalues.size(); ++i) {
      er.push_back(r.eigenvalues[i].real());
      ei.push_back(r.eigenvalues[i].imag());
    }
    eig.push_back(series(er, ei,
                         r.knee + " knee: " +
                             (!er.empty() ? "spectral radius " + fmt(r.spectral_radius)
                              : r.steps_completed < r.options.steps
                                  ? std::string("no periodic orbit (fails in step ") +
                                        std::to_string(r.steps_completed + 1) + ")"
                                  : std::string("not linearised (a perturbed step fails)")),
                         "points", color));
  }
  bool any = false;
  for (const ClosedLoopResult& r : results) any = any || r.eigenvalues.size() > 0;
  if (any)
    figs.push_back({{"id", "closed_loop_poincare"},
                    {"kind", "curves"},
                    {"title", "Eigenvalues of the closed-loop Poincaré map"},
                    {"xlabel", "real part"},
                    {"panels", {{{"ylabel", "imaginary part"}, {"series", eig}, {"aspect", "equal"},
                                 {"legend", "outside"}}}}});
  return figs;
}

}  // namespace sinew::biped
