#include "examples/vukobratovic/gait.h"

#include <cmath>
#include <stdexcept>

#include "compiler/program_files.h"

namespace sinew::vukobratovic {

std::string biped_spec_path() { return data_file("specs/compensating_mass_biped.yaml"); }

Biped::Biped(const std::string& spec_path) : model_(load_model(spec_path)) {
  const Mechanism& mech = *model_.mech;
  std::vector<int> free, prescribed;
  for (size_t i = 0; i < mech.coords.size(); ++i)
    (mech.coords[i].prescribed ? prescribed : free).push_back(static_cast<int>(i));
  reduced_ = std::make_unique<ReducedModel>(*model_.kernels, free, prescribed);
  defaults_ = model_.defaults();
  iT_ = model_.param("T");
  ialpha_ = model_.param("alpha_m");
  isag_ = model_.param("sag");
  ilat_ = model_.param("lat");
  for (const Body& body : mech.bodies) mass_ += mech.value_of(body.mass);
  leg_ = mech.value_of(mech.params[mech.find_param("l")].definition);
  g_ = -mech.value_of(mech.gravity[2]);
}

Eigen::VectorXd Biped::params(double T, double alpha_m, double t) const {
  Eigen::VectorXd p;
  params(T, alpha_m, t, p);
  return p;
}

void Biped::params(double T, double alpha_m, double t, Eigen::VectorXd& p) const {
  p = defaults_;  // no allocation when p has the size already (the flows' right-hand side)
  p[iT_] = T;
  p[ialpha_] = alpha_m;
  const double side = t < T / 2 ? 1.0 : -1.0;
  p[isag_] = side;
  p[ilat_] = side;
  p[reduced_->time_param()] = t;
}

VectorField Biped::half_step(double T, double alpha_m) const {
  return reduced_->field(
      [this, T, alpha_m](double t, Eigen::VectorXd& p) { params(T, alpha_m, t, p); }, {T / 2});
}

Eigen::MatrixXd Biped::mirror() {
  return Eigen::Vector4d(1, -1, 1, -1).asDiagonal();
}

Eigen::VectorXd forcing_guess(const Biped& b, double T, double alpha_m) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  const int n = 8;
  for (int i = 0; i < n; ++i) {
    const double t = T / 2 * (i + 0.5) / n;
    Eigen::VectorXd qdd;
    if (b.reduced().acceleration(t, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(),
                                 b.params(T, alpha_m, t), qdd))
      mean += qdd / n;
  }
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(4);
  x0[1] = -mean[1] * T * T / 8;
  x0[2] = -mean[0] * T / 4;
  return x0;
}

std::vector<double> sample_times(double T, int n) {
  std::vector<double> times;
  for (int i = 0; i < n; ++i) times.push_back(T * i / (n - 1));
  return times;
}

GaitMeasures measure(const Biped& b, double T, double alpha_m, const Eigen::VectorXd& x0, int n,
                     const FlowOptions& opt) {
  const Flow flow =
      integrate_flow(b.half_step(T, alpha_m), 0, T, x0, false, opt, sample_times(T, n));
  if (!flow.ok) throw std::runtime_error("measure: " + flow.message);
  return measure(b, T, alpha_m, flow.samples);
}

GaitMeasures measure(const Biped& b, double T, double alpha_m,
                     const std::vector<FlowSample>& samples) {
  GaitMeasures g;
  g.min_normal = INFINITY;
  for (const FlowSample& s : samples) {
    const Eigen::VectorXd q = s.x.head(2), qd = s.x.tail(2);
    Eigen::VectorXd qdd;
    const Eigen::VectorXd p = b.params(T, alpha_m, s.t);
    if (!b.reduced().acceleration(s.t, q, qd, p, qdd))
      throw std::runtime_error("measure: singular reduced mass matrix");
    const Eigen::VectorXd a = b.reduced().com_acceleration(s.t, q, qd, qdd, p);
    const Eigen::Vector3d r = b.total_mass() * (a - Eigen::Vector3d(0, 0, -b.gravity()));
    // the support foot is the origin of the tree: gravity has no moment about the vertical
    // through it, so the ground's yaw moment is the rate of L_z about the origin
    const double mz = b.reduced().angular_momentum_rate(s.t, q, qd, qdd, p)[2];
    g.t.push_back(s.t);
    g.psi.push_back(q[0]);
    g.theta.push_back(q[1]);
    g.psi_dot.push_back(qd[0]);
    g.theta_dot.push_back(qd[1]);
    g.rx.push_back(r[0]);
    g.ry.push_back(r[1]);
    g.rz.push_back(r[2]);
    g.mz.push_back(mz);
    g.yaw_torque = std::max(g.yaw_torque, std::abs(mz));
    if (r[2] > 0) g.yaw_arm = std::max(g.yaw_arm, std::abs(mz) / r[2]);
    const double mu = std::hypot(r[0], r[1]) / r[2];
    g.mu.push_back(mu);
    g.psi_range = std::max(g.psi_range, std::abs(q[0]));
    g.theta_range = std::max(g.theta_range, std::abs(q[1]));
    if (r[2] > 0) g.friction = std::max(g.friction, mu);  // lift-off: see min_normal
    g.min_normal = std::min(g.min_normal, r[2]);
  }
  g.speed = 2 * b.leg_length() * std::sin(alpha_m / 2) / T;
  return g;
}

}  // namespace sinew::vukobratovic

#include <chrono>

#include "runtime/parallel_for.h"

namespace sinew::vukobratovic {

OrbitOptions diagram_options() {
  OrbitOptions opt;
  // looser than the listed orbits (1e-8): the flow error times |lambda| (up to ~15 at
  // T = 1.2 s) sets the floor of the residual. A looser flow (rtol 1e-9) was measured to be
  // no faster and to converge at 39 fewer points.
  opt.tol = 5e-8;
  opt.max_iterations = 15;
  // a flow of a converged half-step takes at most 655 CVODE steps over the 50 x 50 grid; a
  // Newton trial that runs into a near-singular mass matrix crawls on to the limit (80 such
  // flows took 37 % of all the steps at the default 20000). No flow between 2000 and 20000
  // steps ends well, so the diagram is the same at 2000.
  opt.flow.max_steps = 2000;
  return opt;
}

Diagram operating_diagram(const Biped& b, const std::vector<double>& T,
                          const std::vector<double>& alpha_m, unsigned threads,
                          const OrbitOptions& opt) {
  const auto start = std::chrono::steady_clock::now();
  Diagram d;
  d.T = T;
  d.alpha_m = alpha_m;
  d.at.assign(T.size(), std::vector<DiagramPoint>(alpha_m.size()));
  // Newton from each guess in turn; the point keeps the first orbit found
  auto solve = [&](size_t i, size_t j, const std::vector<Eigen::VectorXd>& guesses) {
    DiagramPoint& pt = d.at[i][j];
    const VectorField field = b.half_step(T[i], alpha_m[j]);
    OrbitOptions point_opt = opt;  // the measures come from the flow of the found orbit
    point_opt.sample_times = sample_times(T[i], 61);
    for (const Eigen::VectorXd& guess : guesses) {
      const Orbit o = find_orbit(field, 0, T[i], Biped::mirror(), guess, point_opt);
      pt.iterations += o.iterations;
      if (!o.converged) {
        pt.message = o.message;
        continue;
      }
      try {
        pt.measures = measure(b, T[i], alpha_m[j], o.samples);
      } catch (const std::exception& e) {
        pt.message = e.what();
        continue;
      }
      pt.converged = true;
      pt.message.clear();
      pt.x0 = o.x0;
      pt.residual = o.residual;
      pt.max_eigenvalue = std::abs(o.eigenvalues[0]);
      for (auto* v : {&pt.measures.t, &pt.measures.psi, &pt.measures.theta,
                      &pt.measures.psi_dot, &pt.measures.theta_dot, &pt.measures.mu,
                      &pt.measures.rx, &pt.measures.ry, &pt.measures.rz, &pt.measures.mz})
        v->clear();
      return;
    }
  };
  // pass 1, rows in parallel: march up in alpha_m from the last converged points
  parallel_for(T.size(), threads, [&](size_t i) {
    Eigen::VectorXd neighbour, before;  // the last two converged x0 of this row
    size_t at = 0, at_before = 0;       // and their columns
    for (size_t j = 0; j < alpha_m.size(); ++j) {
      std::vector<Eigen::VectorXd> guesses;
      if (before.size()) {  // secant predictor along the row (x0 is smooth in alpha_m)
        const double s = (alpha_m[j] - alpha_m[at]) / (alpha_m[at] - alpha_m[at_before]);
        guesses.push_back(neighbour + s * (neighbour - before));
      }
      if (neighbour.size()) guesses.push_back(neighbour);
      guesses.push_back(forcing_guess(b, T[i], alpha_m[j]));
      solve(i, j, guesses);
      if (d.at[i][j].converged) {
        before = neighbour;
        at_before = at;
        neighbour = d.at[i][j].x0;
        at = j;
      }
    }
  });
  // pass 2: a point that failed tries its converged neighbours in T and alpha_m (rows above
  // and below were not available in pass 1); repeated while it finds new orbits
  for (bool found = true; found;) {
    found = false;
    for (size_t i = 0; i < T.size(); ++i)
      for (size_t j = 0; j < alpha_m.size(); ++j) {
        if (d.at[i][j].converged) continue;
        std::vector<Eigen::VectorXd> guesses;
        const int di[] = {-1, 1, 0, 0}, dj[] = {0, 0, -1, 1};
        for (int k = 0; k < 4; ++k) {
          const long ii = static_cast<long>(i) + di[k], jj = static_cast<long>(j) + dj[k];
          if (ii < 0 || jj < 0 || ii >= static_cast<long>(T.size()) ||
              jj >= static_cast<long>(alpha_m.size()))
            continue;
          const DiagramPoint& n = d.at[static_cast<size_t>(ii)][static_cast<size_t>(jj)];
          if (n.converged) guesses.push_back(n.x0);
        }
        // only when a neighbour has converged since this point's last try
        if (static_cast<int>(guesses.size()) <= d.at[i][j].tried_neighbours) continue;
        d.at[i][j].tried_neighbours = static_cast<int>(guesses.size());
        solve(i, j, guesses);
        found = found || d.at[i][j].converged;
      }
  }
  for (const auto& row : d.at)
    for (const DiagramPoint& p : row) d.converged += p.converged;
  d.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return d;
}

}  // namespace sinew::vukobratovic
