#include "runtime/dynamics/simulate.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include "runtime/dynamics/impact.h"
#include "runtime/dynamics/kkt.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

namespace {

// The continuous phase seen by the CVODE callbacks: which contacts are pinned where.
struct Phase {
  const DynamicModel& model;
  const Eigen::VectorXd& p;
  const SimulationOptions& opt;
  const Controller& controller;
  ContactSet active;
  Eigen::MatrixXd anchors;  // nc x dim; rows of the active contacts are used
  std::exception_ptr error;  // a callback cannot throw through C: kept and rethrown
  std::vector<StopSide> sides;  // every stop (SimulationOptions::stops)
  std::vector<StopSide> held;   // those holding their coordinate now

  int side_index(const StopSide& s) const {
    return static_cast<int>(std::find(sides.begin(), sides.end(), s) - sides.begin());
  }

  int n() const { return model.nq(); }

  ConstraintStack stack(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    std::vector<int> coords;
    for (const StopSide& h : held) coords.push_back(h.coordinate);
    return model.stack(q, qd, p, active, coords);
  }

  // Loop residuals, then (position - anchor) of each active contact, then q_i - bound of
  // each held stop.
  Eigen::VectorXd values(const Eigen::VectorXd& q) const {
    const int m = model.nloop_rows(), dim = model.contact_dim();
    const int rows = m + dim * static_cast<int>(active.active.size());
    Eigen::VectorXd C(rows + static_cast<int>(held.size()));
    for (size_t k = 0; k < held.size(); ++k)
      C[rows + static_cast<int>(k)] = q[held[k].coordinate] - held[k].bound;
    C.head(m) = model.constraints(q, p);
    if (!active.active.empty()) {
      const Eigen::MatrixXd pos = model.contact_positions(q, p);
      for (size_t i = 0; i < active.active.size(); ++i) {
        const int c = active.active[i];
        C.segment(m + dim * static_cast<int>(i), dim) = (pos.row(c) - anchors.row(c)).transpose();
      }
    }
    return C;
  }

  Eigen::VectorXd tau(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    if (!controller) return Eigen::VectorXd::Zero(n());
    Eigen::VectorXd u = controller(t, q, qd);
    if (u.size() != n())
      throw std::invalid_argument("simulate: controller returned " + std::to_string(u.size()) +
                                  " generalized forces, nq = " + std::to_string(n()));
    return u;
  }

  // qdd and the multipliers; Baumgarte terms in the constraint rows when selected.
  std::pair<ConstraintStack, KktSolution> accelerations(double t, const Eigen::VectorXd& q,
                                                        const Eigen::VectorXd& qd) const {
    ConstraintStack s = stack(q, qd);
    Eigen::VectorXd c = -s.bias;
    if (opt.stabilisation == Stabilisation::Baumgarte && s.rows() > 0)
      c -= 2 * opt.baumgarte_alpha * (s.J * qd) +
           opt.baumgarte_beta * opt.baumgarte_beta * values(q);
    KktSolution k = solve_kkt(model.mass_matrix(q, p), s.J, tau(t, q, qd) - model.bias(q, qd, p),
                              c, opt.dynamics.rank_tol);
    return {std::move(s), std::move(k)};
  }

  // Normal force of each active contact (ContactSet order), then the reaction of each held
  // stop pushing into the range (held order): all >= 0 while they hold.
  std::vector<double> normals(double t, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    const auto [s, k] = accelerations(t, q, qd);
    const int dim = model.contact_dim();
    std::vector<double> N;
    for (size_t i = 0; i < s.contacts.size(); ++i)
      N.push_back(k.mu[s.loop_rows + dim * static_cast<int>(i) + dim - 1]);
    for (size_t h = 0; h < held.size(); ++h)
      N.push_back(held[h].sign * k.mu[s.coordinate_row(static_cast<int>(h))]);
    return N;
  }

  // Gauss-Newton onto the position manifold, then qd onto the null space of J.
  bool project(Eigen::VectorXd& q, Eigen::VectorXd& qd) const {
    if (values(q).size() == 0) return true;
    for (int it = 0;; ++it) {
      const Eigen::VectorXd C = values(q);
      if (C.cwiseAbs().maxCoeff() <= opt.projection_tol) break;
      if (it == 20) return false;
      q -= solve_least_squares(stack(q, Eigen::VectorXd()).J, C, 1e-12).x;
    }
    const Eigen::MatrixXd J = stack(q, Eigen::VectorXd()).J;
    qd -= solve_least_squares(J, J * qd, 1e-12).x;
    return true;
  }
};

Eigen::Map<Eigen::VectorXd> view(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength(v))};
}

int rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
  auto& ph = *static_cast<Phase*>(data);
  const int n = ph.n();
  try {
    const auto Y = view(y);
    auto D = view(ydot);
    const Eigen::VectorXd q = Y.head(n), qd = Y.tail(n);
    D.head(n) = qd;
    D.tail(n) = ph.accelerations(t, q, qd).second.x;
    return D.allFinite() ? 0 : 1;  // recoverable: CVODE retries with a smaller step
  } catch (...) {
    ph.error = std::current_exception();
    return -1;
  }
}

// One root function per contact: the height of a free contact, the normal force of a held
// one; then one per stop side: its distance into the range while free, its reaction while
// held; then one per hook.
int roots(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
  auto& ph = *static_cast<Phase*>(data);
  const int n = ph.n(), dim = ph.model.contact_dim(), nc = ph.model.ncontacts();
  const int ns = static_cast<int>(ph.sides.size());
  try {
    const auto Y = view(y);
    const Eigen::VectorXd q = Y.head(n), qd = Y.tail(n);
    const Eigen::MatrixXd pos = ph.model.contact_positions(q, ph.p);
    for (int c = 0; c < nc; ++c) g[c] = pos(c, dim - 1);
    for (int k = 0; k < ns; ++k) {
      const StopSide& sd = ph.sides[k];
      g[nc + k] = sd.sign * (q[sd.coordinate] - sd.bound);
    }
    const std::vector<double> N = ph.normals(t, q, qd);
    const size_t na = ph.active.active.size();
    for (size_t i = 0; i < na; ++i) g[ph.active.active[i]] = N[i];
    for (size_t h = 0; h < ph.held.size(); ++h) g[nc + ph.side_index(ph.held[h])] = N[na + h];
    for (size_t h = 0; h < ph.opt.hooks.size(); ++h)
      g[nc + ns + static_cast<int>(h)] = ph.opt.hooks[h].guard(t, q, qd);
    return 0;
  } catch (...) {
    ph.error = std::current_exception();
    return -1;
  }
}

int projection(sunrealtype, N_Vector ycur, N_Vector corr, sunrealtype, N_Vector err, void* data) {
  auto& ph = *static_cast<Phase*>(data);
  const int n = ph.n();
  try {
    const auto Y = view(ycur);
    Eigen::VectorXd q = Y.head(n), qd = Y.tail(n);
    if (!ph.project(q, qd)) return 1;  // recoverable: CVODE cuts the step
    auto C = view(corr);
    C.head(n) = q - Y.head(n);
    C.tail(n) = qd - Y.tail(n);
    if (err && ph.values(q).size() > 0) {
      // the error estimate loses its components normal to the manifold, as the state did
      auto E = view(err);
      const Eigen::MatrixXd J = ph.stack(q, Eigen::VectorXd()).J;
      for (int half = 0; half < 2; ++half) {
        const Eigen::VectorXd e = E.segment(half * n, n);
        E.segment(half * n, n) = e - solve_least_squares(J, J * e, 1e-12).x;
      }
    }
    return 0;
  } catch (...) {
    ph.error = std::current_exception();
    return -1;
  }
}

// CVODE objects, freed in reverse order whatever happens.
struct Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  SUNMatrix A = nullptr;
  SUNLinearSolver ls = nullptr;
  void* mem = nullptr;
  ~Cvode() {
    if (mem) CVodeFree(&mem);
    if (ls) SUNLinSolFree(ls);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }
  void check(int flag, const char* what) const {
    if (flag < 0) {
      char* name = CVodeGetReturnFlagName(flag);
      const std::string s = std::string("simulate: ") + what + " failed: " + name;
      std::free(name);
      throw std::runtime_error(s);
    }
  }
};

std::string flag_name(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string s = name;
  std::free(name);
  return s;
}

std::string names(const DynamicModel& model, const std::vector<int>& contacts) {
  std::string s;
  for (int c : contacts) s += (s.empty() ? "'" : ", '") + model.contact_name(c) + "'";
  return s.empty() ? "none" : s;
}

}  // namespace

Trajectory simulate(const DynamicModel& model, const Eigen::VectorXd& q0,
                    const Eigen::VectorXd& qd0, const Eigen::VectorXd& p,
                    const ContactSet& initial_contacts, const std::vector<double>& output_times,
                    const SimulationOptions& opt, const Controller& controller) {
  const int n = model.nq(), nc = model.ncontacts(), dim = model.contact_dim();
  const int nh = static_cast<int>(opt.hooks.size());
  check_joint_stops(opt.stops, n);
  const std::vector<StopSide> sides = stop_sides(opt.stops);
  const int ns = static_cast<int>(sides.size());
  for (const EventHook& h : opt.hooks)
    if (!h.guard || !h.action || h.direction < -1 || h.direction > 1)
      throw std::invalid_argument("simulate: event hook '" + h.name +
                                  "' needs a guard, an action and a direction in {-1, 0, 1}");
  if (q0.size() != n || qd0.size() != n || p.size() != model.np())
    throw std::invalid_argument("simulate: q0, qd0, p have sizes " + std::to_string(q0.size()) +
                                ", " + std::to_string(qd0.size()) + ", " +
                                std::to_string(p.size()) + "; the model has nq = " +
                                std::to_string(n) + ", np = " + std::to_string(model.np()));
  if (output_times.empty() || !std::is_sorted(output_times.begin(), output_times.end()))
    throw std::invalid_argument("simulate: output_times must be non-empty and ascending");
  if (opt.stabilisation == Stabilisation::Projection && opt.integrator != Integrator::Bdf)
    throw std::invalid_argument(
        "simulate: CVODE projects onto the constraint manifold only with BDF; use "
        "Integrator::Bdf or Stabilisation::Baumgarte");
  model.check(initial_contacts);

  Phase ph{model, p, opt, controller, initial_contacts, Eigen::MatrixXd::Zero(nc, dim), nullptr,
           sides, {}};
  Eigen::VectorXd q = q0, qd = qd0;
  auto anchor = [&](int c) {
    ph.anchors.row(c) = model.contact_positions(q, p).row(c);
    ph.anchors(c, dim - 1) = 0;
  };
  for (int c : ph.active.active) anchor(c);

  Trajectory tr;
  auto stop = [&](const std::string& why) {
    tr.message = why;
    return tr;
  };
  if (opt.stabilisation != Stabilisation::None && !ph.project(q, qd))
    return stop("the initial state cannot be projected onto the constraints (|Phi| = " +
                format_number(ph.values(q).cwiseAbs().maxCoeff()) + ")");

  Cvode cv;
  double t = output_times.front();
  cv.check(SUNContext_Create(nullptr, &cv.ctx), "SUNContext_Create");
  cv.y = N_VNew_Serial(2 * n, cv.ctx);
  auto Y = view(cv.y);
  Y << q, qd;
  cv.mem = CVodeCreate(opt.integrator == Integrator::Bdf ? CV_BDF : CV_ADAMS, cv.ctx);
  if (!cv.mem) throw std::runtime_error("simulate: CVodeCreate failed");
  cv.check(CVodeInit(cv.mem, rhs, t, cv.y), "CVodeInit");
  cv.check(CVodeSStolerances(cv.mem, opt.rtol, opt.atol), "CVodeSStolerances");
  cv.check(CVodeSetUserData(cv.mem, &ph), "CVodeSetUserData");
  cv.A = SUNDenseMatrix(2 * n, 2 * n, cv.ctx);
  cv.ls = SUNLinSol_Dense(cv.y, cv.A, cv.ctx);
  cv.check(CVodeSetLinearSolver(cv.mem, cv.ls, cv.A), "CVodeSetLinearSolver");
  cv.check(CVodeSetMaxNumSteps(cv.mem, opt.max_steps), "CVodeSetMaxNumSteps");
  if (nc + ns + nh > 0) {
    cv.check(CVodeRootInit(cv.mem, nc + ns + nh, roots), "CVodeRootInit");
    std::vector<int> direction(nc + ns, -1);
    for (const EventHook& h : opt.hooks) direction.push_back(h.direction);
    cv.check(CVodeSetRootDirection(cv.mem, direction.data()), "CVodeSetRootDirection");
    // a coordinate released from its stop at rest starts on its guard's zero, and stays
    // there to round-off for the first step: expected, not worth CVODE's warning
    cv.check(CVodeSetNoInactiveRootWarn(cv.mem), "CVodeSetNoInactiveRootWarn");
  }
  if (opt.stabilisation == Stabilisation::Projection)
    cv.check(CVodeSetProjFn(cv.mem, projection), "CVodeSetProjFn");

  auto count = [&] {
    long steps = 0, evals = 0;
    CVodeGetNumSteps(cv.mem, &steps);
    CVodeGetNumRhsEvals(cv.mem, &evals);
    tr.steps += steps;
    tr.rhs_evals += evals;
  };
  auto sample = [&] {
    TrajectorySample s;
    s.t = t;
    s.q = q;
    s.qd = qd;
    s.kinetic = model.kinetic_energy(q, qd, p);
    s.energy = s.kinetic + model.potential(q, p);
    const Eigen::VectorXd C = ph.values(q);
    s.constraint_residual = C.size() ? C.cwiseAbs().maxCoeff() : 0.0;
    const Eigen::MatrixXd J = ph.stack(q, Eigen::VectorXd()).J;
    s.velocity_residual = J.rows() ? (J * qd).cwiseAbs().maxCoeff() : 0.0;
    s.contacts = ph.active.active;
    if (!ph.held.empty()) {
      const std::vector<double> N = ph.normals(t, q, qd);
      for (size_t h = 0; h < ph.held.size(); ++h) {
        s.held.push_back(ph.held[h].coordinate);
        s.stop_reactions.push_back(N[ph.active.active.size() + h]);
      }
    }
    tr.samples.push_back(std::move(s));
    return !opt.progress || opt.progress(t, q, qd);
  };
  auto release = [&](int c, SimulationEvent& e) {
    auto& a = ph.active.active;
    a.erase(std::find(a.begin(), a.end(), c));
    e.kind = SimulationEvent::Kind::LiftOff;
    e.contact = c;
    e.after = a;
  };
  const std::vector<std::string>& qn = opt.stops.names;
  auto stop_name = [&](const StopSide& sd) {
    return "'" + qn[sd.coordinate] + "' " + (sd.sign > 0 ? "lower" : "upper") + " stop " +
           format_number(sd.bound);
  };
  auto stop_event_base = [&](const StopSide& sd, SimulationEvent::Kind kind) {
    SimulationEvent e;
    e.kind = kind;
    e.t = t;
    e.coordinate = sd.coordinate;
    e.side = sd.sign > 0 ? -1 : 1;
    e.bound = sd.bound;
    e.before = e.after = ph.active.active;
    e.velocity_before = e.velocity_after = qd[sd.coordinate];
    e.kinetic_before = e.kinetic_after = model.kinetic_energy(q, qd, p);
    return e;
  };
  auto release_stop = [&](const StopSide sd, const std::string& why) {  // sd: a copy, erased
    ph.held.erase(std::find(ph.held.begin(), ph.held.end(), sd));
    SimulationEvent e = stop_event_base(sd, SimulationEvent::Kind::StopRelease);
    e.message = "release of " + stop_name(sd) + " at t = " + format_number(t) + ": " + why;
    tr.events.push_back(e);
  };
  // Contacts and held stops that would pull right after an event leave, most negative first.
  auto release_pulling = [&] {
    for (;;) {
      const std::vector<double> N = ph.normals(t, q, qd);
      const auto it = std::min_element(N.begin(), N.end());
      if (it == N.end() || *it >= -opt.dynamics.sign_tol) return;
      const size_t k = static_cast<size_t>(it - N.begin()), na = ph.active.active.size();
      if (k >= na) {
        release_stop(ph.held[k - na],
                     "its reaction would pull (" + format_number(*it) + ")");
        continue;
      }
      SimulationEvent e;
      e.t = t;
      e.before = ph.active.active;
      e.kinetic_before = e.kinetic_after = model.kinetic_energy(q, qd, p);
      const int c = ph.active.active[k];
      release(c, e);
      e.message = "release of '" + model.contact_name(c) + "' at t = " + format_number(t) +
                  ": it would pull (N = " + format_number(*it) + " N)";
      tr.events.push_back(e);
    }
  };
  // A coordinate reaching stop k (its guard's root): the end of the run (StopAction::End:
  // returns false), a release when it is held, else the impact, held after it when plastic
  // or slower than rest_speed.
  auto stop_event = [&](int k) {
    const StopSide& sd = sides[k];
    const int i = sd.coordinate;
    if (std::find(ph.held.begin(), ph.held.end(), sd) != ph.held.end()) {
      release_stop(sd, "its reaction would pull");
      return true;
    }
    const StopAction action = opt.stops.action_of(i);
    if (action == StopAction::End) {
      SimulationEvent e = stop_event_base(sd, SimulationEvent::Kind::StopEnd);
      e.message = stop_name(sd) + " reached at t = " + format_number(t) + " (qd = " +
                  format_number(qd[i]) + "): the run ends at a stop without an impact law";
      tr.events.push_back(e);
      return false;
    }
    q[i] = sd.bound;
    SimulationEvent e = stop_event_base(sd, SimulationEvent::Kind::StopImpact);
    const double restitution = opt.stops.restitution_of(i);
    StopImpactResult r =
        stop_impact(model, q, qd, p, ph.active, ph.held, sd, restitution, opt.dynamics);
    const bool hold = restitution == 0 || std::fabs(r.qd_plus[i]) < opt.stops.rest_speed;
    if (hold && restitution > 0)
      r = stop_impact(model, q, qd, p, ph.active, ph.held, sd, 0, opt.dynamics);
    qd = r.qd_plus;
    ph.active = r.contacts;
    ph.held = r.held;
    if (hold) {
      ph.held.push_back(sd);
      qd[i] = 0;
    } else {
      // restart just inside the range: CVODE ignores a guard that is exactly 0 at a restart
      // until it moves away from 0, so a short rebound that falls back through the stop
      // within one step would go unseen; from > 0 any return is a sign change
      q[i] = sd.bound + sd.sign * 1e-10 * (1 + std::fabs(sd.bound));
    }
    e.after = ph.active.active;
    e.velocity_after = qd[i];
    e.impulse = r.impulse;
    e.held = hold;
    e.kinetic_after = model.kinetic_energy(q, qd, p);
    e.message = "impact on " + stop_name(sd) + " at t = " + format_number(t) + ": qd " +
                format_number(e.velocity_before) + " -> " + format_number(e.velocity_after) +
                (hold ? ", held on the stop" : "");
    for (const std::string& w : r.released) e.message += "; released " + w;
    tr.events.push_back(e);
    return true;
  };
  // A start on a stop, at rest or moving into it, is an impact there; outside a range, none.
  for (int k = 0; k < ns; ++k) {
    const StopSide& sd = sides[k];
    const double inside = sd.sign * (q[sd.coordinate] - sd.bound),
                 tol = 1e-9 * (1 + std::fabs(sd.bound));
    if (inside < -tol) {
      count();
      return stop("the initial state is outside the range: " + stop_name(sd) + ", " +
                  qn[sd.coordinate] + " = " + format_number(q[sd.coordinate]));
    }
    if (inside <= tol && sd.sign * qd[sd.coordinate] <= 0 && !stop_event(k)) {
      count();
      sample();
      return stop("stopped: " + tr.events.back().message);
    }
  }
  release_pulling();
  if (!ph.held.empty() || ns > 0) {
    Y << q, qd;
    cv.check(CVodeReInit(cv.mem, t, cv.y), "CVodeReInit");
  }

  for (double tout : output_times) {
    while (t < tout) {
      sunrealtype tret = t;
      const int flag = CVode(cv.mem, tout, cv.y, &tret, CV_NORMAL);
      if (ph.error) std::rethrow_exception(ph.error);
      t = tret;
      q = Y.head(n);
      qd = Y.tail(n);
      if (flag < 0) {
        count();
        return stop("CVODE failed at t = " + format_number(t) + ": " + flag_name(flag));
      }
      if (flag != CV_ROOT_RETURN) continue;
      std::vector<int> found(nc + ns + nh, 0);
      CVodeGetRootInfo(cv.mem, found.data());
      for (int h = 0; h < nh; ++h) {  // the caller's events first: a switch moves the feet
        if (found[nc + ns + h] == 0) continue;
        if (static_cast<int>(tr.events.size()) >= opt.max_events) {
          count();
          return stop("stopped at t = " + format_number(t) + ": more than " +
                      std::to_string(opt.max_events) + " events");
        }
        SimulationEvent e;
        e.kind = SimulationEvent::Kind::Hook;
        e.t = t;
        e.hook = h;
        e.before = e.after = ph.active.active;
        e.kinetic_before = model.kinetic_energy(q, qd, p);
        const bool go_on = opt.hooks[h].action(t, q, qd);
        if (q.size() != n || qd.size() != n)
          throw std::invalid_argument("simulate: event hook '" + opt.hooks[h].name +
                                      "' changed the size of q or qd");
        e.kinetic_after = model.kinetic_energy(q, qd, p);
        e.message = "event '" + opt.hooks[h].name + "' at t = " + format_number(t);
        tr.events.push_back(e);
        if (!go_on) {
          count();
          sample();
          return stop("stopped by event '" + opt.hooks[h].name + "' at t = " + format_number(t));
        }
      }
      for (int k = 0; k < ns; ++k) {
        if (found[nc + k] == 0) continue;
        if (static_cast<int>(tr.events.size()) >= opt.max_events) {
          count();
          return stop("stopped at t = " + format_number(t) + ": more than " +
                      std::to_string(opt.max_events) + " events");
        }
        if (!stop_event(k)) {
          count();
          sample();
          return stop("stopped: " + tr.events.back().message);
        }
        if (opt.stabilisation != Stabilisation::None && !ph.project(q, qd)) {
          count();
          return stop("after the stop event at t = " + format_number(t) +
                      " the state cannot be projected onto the constraints");
        }
      }
      for (int c = 0; c < nc; ++c) {
        if (found[c] == 0) continue;
        if (static_cast<int>(tr.events.size()) >= opt.max_events) {
          count();
          return stop("stopped at t = " + format_number(t) + ": more than " +
                      std::to_string(opt.max_events) + " events");
        }
        SimulationEvent e;
        e.t = t;
        e.before = ph.active.active;
        e.kinetic_before = model.kinetic_energy(q, qd, p);
        if (ph.active.contains(c)) {
          release(c, e);
          e.message = "lift-off of '" + model.contact_name(c) + "' at t = " + format_number(t);
        } else {
          const ImpactOutcomes o =
              plastic_impact(model, q, qd, p, ContactSet{{c}}, ph.active, opt.dynamics,
                             ph.stack(q, Eigen::VectorXd()).coordinates);
          const int count_outcomes = static_cast<int>(o.outcomes.size());
          int pick = -1;
          for (int i = 0; i < count_outcomes && pick < 0; ++i) {
            const int j = opt.impact_preference == ImpactPreference::LiftOff ? i : count_outcomes - 1 - i;
            if (o.outcomes[j].consistent) pick = j;
          }
          if (pick < 0) {
            count();
            return stop("impact of '" + model.contact_name(c) + "' at t = " + format_number(t) +
                        " has no consistent outcome: " + o.message);
          }
          qd = o.outcomes[pick].qd_plus;
          ph.active = o.outcomes[pick].held;
          anchor(c);
          e.kind = SimulationEvent::Kind::Impact;
          e.contact = c;
          e.after = ph.active.active;
          e.message = "impact of '" + model.contact_name(c) + "' at t = " + format_number(t) +
                      ": contacts now " + names(model, ph.active.active) + " (outcome " +
                      std::to_string(pick + 1) + " of " + std::to_string(count_outcomes) + ")";
        }
        if (opt.stabilisation != Stabilisation::None && !ph.project(q, qd)) {
          count();
          return stop("after the event at t = " + format_number(t) +
                      " the state cannot be projected onto the constraints");
        }
        e.kinetic_after = model.kinetic_energy(q, qd, p);
        tr.events.push_back(e);
        const auto& stops = opt.stop_after_impact_of;
        if (e.kind == SimulationEvent::Kind::Impact &&
            std::find(stops.begin(), stops.end(), c) != stops.end()) {
          tr.stopped_at_event = static_cast<int>(tr.events.size()) - 1;
          release_pulling();
          count();
          sample();
          tr.message = "stopped after the " + e.message + "; " +
                       std::to_string(tr.samples.size()) + " samples, " +
                       std::to_string(tr.events.size()) + " events, " +
                       std::to_string(tr.steps) + " steps";
          return tr;
        }
      }
      release_pulling();
      count();
      Y << q, qd;
      cv.check(CVodeReInit(cv.mem, t, cv.y), "CVodeReInit");
    }
    if (!sample()) {
      count();
      return stop("cancelled by the progress callback at t = " + format_number(t));
    }
  }
  count();
  tr.completed = true;
  tr.message = "completed: " + std::to_string(tr.samples.size()) + " samples, " +
               std::to_string(tr.events.size()) + " events, " + std::to_string(tr.steps) +
               " steps";
  return tr;
}

}  // namespace sinew
