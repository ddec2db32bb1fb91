// sinew simulate SPEC --t T [--dt DT] [--q q0] [--qd qd0] [--contacts a,b] [--set n=v]...
// [--json]: the passive motion of a spec from (q0, qd0) over [0, T] (runtime/dynamics/
// simulate.h: CVODE BDF with projection onto the loop closures and the held contacts),
// with the joints' ranges as stops by their 'stops' law (docs/spec.md): an impact, the
// coordinate held on its stop after a plastic one and released when the stop would pull;
// a range without 'stops' ends the run where it is reached. Exit status 0 when the run
// reaches T, 3 when it ends early (a stop without an impact law, an integrator failure).
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "compiler/cli/analyses.h"
#include "compiler/cli/cli_util.h"
#include "compiler/cli/commands.h"
#include "compiler/cli/session.h"
#include "compiler/diagnostics.h"
#include "runtime/dynamics/simulate.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew::cli {

namespace {

struct Opts {
  std::string spec, q, qd, contacts;
  std::vector<std::string> set;
  double t_end = 0, dt = 0.01, rtol = 1e-10, atol = 1e-10;
  bool json = false;
};

// The spec's ranges as the simulator's stops, with each joint's 'stops' law.
JointStops spec_stops(const Mechanism& mech) {
  JointStops s;
  const auto n = static_cast<Eigen::Index>(mech.coords.size());
  bool any = false;
  for (const Coordinate& c : mech.coords) any = any || c.has_range;
  if (!any) return s;
  s.lower = Eigen::VectorXd::Constant(n, -HUGE_VAL);
  s.upper = Eigen::VectorXd::Constant(n, HUGE_VAL);
  for (Eigen::Index i = 0; i < n; ++i) {
    const Coordinate& c = mech.coords[i];
    s.names.push_back(c.name);
    s.action.push_back(c.stop == Coordinate::Stop::Plastic       ? StopAction::Plastic
                       : c.stop == Coordinate::Stop::Restitution ? StopAction::Restitution
                                                                 : StopAction::End);
    s.restitution.push_back(c.restitution);
    if (c.has_range) s.lower[i] = c.range_lo, s.upper[i] = c.range_hi;
  }
  return s;
}

Eigen::VectorXd state(const std::string& text, const std::string& flag, int n,
                      const std::vector<std::string>& names) {
  const std::vector<double> v = parse_vector(text, flag);
  if (static_cast<int>(v.size()) != n) {
    std::string list;
    for (const std::string& s : names) list += (list.empty() ? "" : ", ") + s;
    throw UserError({}, flag, "expected " + std::to_string(n) + " numbers, got " +
                                  std::to_string(v.size()),
                    "give one value per coordinate: " + list);
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), n);
}

const char* kind_name(SimulationEvent::Kind k) {
  switch (k) {
    case SimulationEvent::Kind::Impact: return "impact";
    case SimulationEvent::Kind::LiftOff: return "lift-off";
    case SimulationEvent::Kind::Hook: return "event";
    case SimulationEvent::Kind::StopImpact: return "stop impact";
    case SimulationEvent::Kind::StopRelease: return "stop release";
    case SimulationEvent::Kind::StopEnd: return "stop reached";
  }
  return "?";
}

std::string joint_of(const Mechanism& mech, int coordinate) {
  return mech.bodies[mech.coords[coordinate].body].joint.name;
}

int run(const Opts& o) {
  Session s = open_session(o.spec, parse_assignments(o.set, "--set"), Backend::Jit, false,
                           DynamicsMode::On);
  const Mechanism& mech = *s.mech;
  const DynamicModel model(*s.model, dynamic_model_info(*s.model));
  const int n = model.nq();
  const std::vector<std::string>& names = s.model->q_names();
  if (!(o.t_end > 0) || !(o.dt > 0))
    throw UserError({}, "--t, --dt", "the end time and the output step must be > 0",
                    "e.g. --t 2 --dt 0.01 (s)");
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n && i < static_cast<int>(mech.reference_q.size()); ++i)
    q0[i] = mech.reference_q[i];
  if (!o.q.empty()) q0 = state(o.q, "--q", n, names);
  const Eigen::VectorXd qd0 =
      o.qd.empty() ? Eigen::VectorXd::Zero(n) : state(o.qd, "--qd", n, names);
  std::vector<std::string> contact_names;
  if (!o.contacts.empty()) {
    size_t start = 0;
    for (;;) {
      const size_t comma = o.contacts.find(',', start);
      contact_names.push_back(o.contacts.substr(start, comma - start));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  const ContactSet contacts = contacts_by_name(model, contact_names);
  std::vector<double> times;
  const long steps = std::lround(std::ceil(o.t_end / o.dt - 1e-9));
  for (long k = 0; k <= steps; ++k) times.push_back(std::min(o.t_end, k * o.dt));

  const SimulationOptions opt = simulate_options(mech, o.rtol, o.atol);
  const Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(s.p.data(), model.np());
  const Trajectory tr = simulate(model, q0, qd0, p, contacts, times, opt);

  if (o.json) {
    std::cout << simulation_json(mech, model, tr).dump() << '\n';
  } else {
    std::cout << std::setprecision(10);
    for (const SimulationEvent& e : tr.events) std::cout << kind_name(e.kind) << ": " << e.message << '\n';
    if (!tr.samples.empty()) {
      const TrajectorySample& last = tr.samples.back();
      std::cout << "at t = " << last.t << " s:\n";
      for (int i = 0; i < n; ++i)
        std::cout << "  " << names[i] << " = " << last.q[i] << ", rate " << last.qd[i] << '\n';
      for (size_t k = 0; k < last.held.size(); ++k)
        std::cout << "  " << names[last.held[k]] << " held on its stop (reaction "
                  << format_number(last.stop_reactions[k]) << ")\n";
    }
    std::cout << tr.message << '\n';
  }
  if (!tr.completed) std::cerr << "sinew: the run ended early: " << tr.message << '\n';
  if (!tr.events.empty() && tr.events.back().kind == SimulationEvent::Kind::StopEnd)
    std::cerr << "  hint: give joint '" << joint_of(mech, tr.events.back().coordinate)
              << "' stops: plastic or stops: {restitution: e} to simulate the impact\n";
  return tr.completed ? 0 : kNoResult;
}

}  // namespace

SimulationOptions simulate_options(const Mechanism& mech, double rtol, double atol) {
  SimulationOptions opt;
  opt.rtol = rtol;
  opt.atol = atol;
  opt.stops = spec_stops(mech);
  return opt;
}

ContactSet contacts_by_name(const DynamicModel& model, const std::vector<std::string>& names) {
  ContactSet contacts;
  for (const std::string& name : names) {
    try {
      contacts.active.push_back(model.contact(name));
    } catch (const std::invalid_argument& e) {
      throw UserError({}, "--contacts", e.what(), "name contacts of the spec's 'contacts'");
    }
  }
  return contacts;
}

nlohmann::json simulation_json(const Mechanism& mech, const DynamicModel& model,
                               const Trajectory& tr) {
  const int n = model.nq();
  const std::vector<std::string>& names = model.kernels().q_names();
  auto coordinate_json = [&](int i) { return nlohmann::json(names.at(i)); };
  nlohmann::json j;
  j["model"] = model.kernels().name();
  j["coordinates"] = names;
  j["completed"] = tr.completed;
  j["message"] = tr.message;
  j["steps"] = tr.steps;
  nlohmann::json t = nlohmann::json::array(), q = t, qd = t, kinetic = t, energy = t, held = t,
                 residual = t;
  for (const TrajectorySample& x : tr.samples) {
    t.push_back(x.t);
    q.push_back(std::vector<double>(x.q.data(), x.q.data() + n));
    qd.push_back(std::vector<double>(x.qd.data(), x.qd.data() + n));
    kinetic.push_back(x.kinetic);
    energy.push_back(std::isfinite(x.energy) ? nlohmann::json(x.energy) : nlohmann::json());
    residual.push_back(x.constraint_residual);
    nlohmann::json h = nlohmann::json::array();
    for (size_t k = 0; k < x.held.size(); ++k)
      h.push_back({{"coordinate", coordinate_json(x.held[k])}, {"reaction", x.stop_reactions[k]}});
    held.push_back(h);
  }
  j["t"] = t;
  j["q"] = q;
  j["qd"] = qd;
  j["kinetic"] = kinetic;
  j["energy"] = energy;
  j["constraint_residual"] = residual;
  j["held"] = held;
  nlohmann::json events = nlohmann::json::array(), impacts = nlohmann::json::array();
  for (const SimulationEvent& e : tr.events) {
    nlohmann::json ej = {{"kind", kind_name(e.kind)}, {"t", e.t}, {"message", e.message}};
    if (e.coordinate >= 0) {
      ej["joint"] = joint_of(mech, e.coordinate);
      ej["coordinate"] = coordinate_json(e.coordinate);
      ej["side"] = e.side < 0 ? "lower" : "upper";
      ej["bound"] = e.bound;
      ej["velocity_before"] = e.velocity_before;
      ej["velocity_after"] = e.velocity_after;
    }
    if (e.kind == SimulationEvent::Kind::StopImpact) {
      ej["impulse"] = e.impulse;
      ej["held"] = e.held;
      ej["kinetic_before"] = e.kinetic_before;
      ej["kinetic_after"] = e.kinetic_after;
      impacts.push_back(ej);
    }
    if (e.contact >= 0) ej["contact"] = model.contact_name(e.contact);
    events.push_back(ej);
  }
  j["events"] = events;
  j["stop_impacts"] = impacts;
  return j;
}

Command add_simulate(CLI::App& app) {
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "integrate the passive motion of a spec, with its joint ranges as stops");
  sub->add_option("spec", o->spec, "spec file (YAML)")->required();
  sub->add_option("--t", o->t_end, "end time, s")->required();
  sub->add_option("--dt", o->dt, "output step, s (default 0.01)");
  sub->add_option("--q", o->q, "initial coordinates, comma-separated (default: reference_q)");
  sub->add_option("--qd", o->qd, "initial velocities, comma-separated (default: 0)");
  sub->add_option("--contacts", o->contacts,
                  "contacts held on the ground at the start, comma-separated (default: none)");
  sub->add_option("--set", o->set, "name=value for a parameter (repeatable)");
  sub->add_option("--rtol", o->rtol, "relative tolerance of the integrator (default 1e-10)");
  sub->add_option("--atol", o->atol, "absolute tolerance of the integrator (default 1e-10)");
  sub->add_flag("--json", o->json, "print one JSON document (docs/cli.md)");
  return {sub, [o] { return run(*o); }};
}

}  // namespace sinew::cli
