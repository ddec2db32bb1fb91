#include "runtime/gait/walking.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/analysis/periodic_orbit.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

Controller tracking_controller(const DynamicModel& model, const Eigen::VectorXd& p,
                               std::vector<int> measured, ReferenceFunction reference,
                               Eigen::VectorXd kp, Eigen::VectorXd kd) {
  if (!model.has_actuation_matrix())
    throw std::invalid_argument("tracking_controller: the model has no actuation_matrix");
  const int na = model.nactuators();
  if (static_cast<int>(measured.size()) != na || kp.size() != na || kd.size() != na)
    throw std::invalid_argument("tracking_controller: " + std::to_string(measured.size()) +
                                " measured coordinates, " + std::to_string(kp.size()) + " kp, " +
                                std::to_string(kd.size()) + " kd for " + std::to_string(na) +
                                " actuators");
  for (int c : measured)
    if (c < 0 || c >= model.nq())
      throw std::invalid_argument("tracking_controller: measured coordinate " +
                                  std::to_string(c) + " out of range (nq = " +
                                  std::to_string(model.nq()) + ")");
  return [&model, p, measured = std::move(measured), reference = std::move(reference),
          kp = std::move(kp), kd = std::move(kd), na](double t, const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& qd) {
    JointReference r;
    reference(t, r);
    if (r.q.size() != na || r.qd.size() != na || r.u.size() != na)
      throw std::invalid_argument("tracking_controller: the reference gives " +
                                  std::to_string(r.q.size()) + " / " +
                                  std::to_string(r.qd.size()) + " / " +
                                  std::to_string(r.u.size()) + " entries for " +
                                  std::to_string(na) + " actuators");
    Eigen::VectorXd u = r.u;
    for (int i = 0; i < na; ++i)
      u[i] += kp[i] * (r.q[i] - q[measured[i]]) + kd[i] * (r.qd[i] - qd[measured[i]]);
    return Eigen::VectorXd(model.actuation_matrix(q, p) * u);
  };
}

StepResult simulate_step(const DynamicModel& model, const Eigen::VectorXd& q0,
                         const Eigen::VectorXd& qd0, const Eigen::VectorXd& p,
                         const ContactSet& initial_contacts, const StepOptions& options,
                         const Controller& controller) {
  if (options.end_contacts.empty())
    throw std::invalid_argument("simulate_step: no end contact");
  model.check(ContactSet{options.end_contacts});
  if (!(options.max_duration > 0) || !(options.output_step > 0))
    throw std::invalid_argument("simulate_step: max_duration and output_step must be > 0");
  SimulationOptions sim = options.simulation;
  sim.stop_after_impact_of = options.end_contacts;
  std::vector<double> times;
  const int k = static_cast<int>(std::ceil(options.max_duration / options.output_step));
  for (int i = 0; i <= k; ++i) times.push_back(std::min(i * options.output_step, options.max_duration));
  times.erase(std::unique(times.begin(), times.end()), times.end());
  StepResult r;
  r.trajectory = simulate(model, q0, qd0, p, initial_contacts, times, sim, controller);
  const Trajectory& tr = r.trajectory;
  if (tr.stopped_at_event < 0) {
    r.message = "step failed: " + (tr.completed ? "no impact of an end contact within " +
                                                      format_number(options.max_duration) + " s"
                                                : tr.message);
    return r;
  }
  const SimulationEvent& e = tr.events[tr.stopped_at_event];
  const TrajectorySample& s = tr.samples.back();
  r.ok = true;
  r.duration = e.t;
  r.q = s.q;
  r.qd = s.qd;
  r.contacts = ContactSet{s.contacts};
  r.message = "step of " + format_number(e.t) + " s ended by the impact of '" +
              model.contact_name(e.contact) + "'";
  return r;
}

MapLinearisation linearise_map(const StepMap& map, const Eigen::VectorXd& x, double step) {
  MapLinearisation L;
  const int n = static_cast<int>(x.size());
  if (!map(x, L.image)) {
    L.message = "the map fails at x";
    return L;
  }
  L.jacobian.resize(L.image.size(), n);
  for (int j = 0; j < n; ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    Eigen::VectorXd xp = x, xm = x, fp, fm;
    xp[j] += h;
    xm[j] -= h;
    if (!map(xp, fp) || !map(xm, fm) || fp.size() != L.image.size() ||
        fm.size() != L.image.size()) {
      L.message = "the map fails with coordinate " + std::to_string(j) + " perturbed by " +
                  format_number(h);
      return L;
    }
    L.jacobian.col(j) = (fp - fm) / (2 * h);
  }
  if (L.jacobian.rows() == L.jacobian.cols()) {
    L.eigenvalues = sorted_eigenvalues(L.jacobian);
    L.spectral_radius = L.eigenvalues.size() ? std::abs(L.eigenvalues[0]) : 0.0;
  }
  L.ok = true;
  L.message = "spectral radius " + format_number(L.spectral_radius);
  return L;
}

}  // namespace sinew
