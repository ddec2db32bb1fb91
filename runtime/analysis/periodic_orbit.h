// Flows of time-varying vector fields with their sensitivities, and (symmetric) periodic
// orbits found by Newton on the initial state (docs/periodic_orbits.md).
//
//   x' = f(t, x),  S' = df/dx(t, x) S,  S(t0) = I        (variational equations)
//
// integrated together by CVODE, so S = d x(t1) / d x(t0) comes from the Jacobian of the
// field, not from differences of the flow. An orbit is an initial state with
// x(t0 + T) = D x(t0): D = I for a plain periodic orbit of period T, a reflection for an
// orbit that repeats mirrored after T (a gait's half-step: the left-right mirror of the
// state). Newton's matrix is S - D; the map x0 -> D x(T) has the Jacobian D S (the half-step
// monodromy), whose eigenvalues say whether a perturbed start returns (all |.| < 1) or
// drifts away.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

namespace sinew {

struct VectorField {
  int n = 0;
  // f (n) and, when dfdx is not null, df/dx (n x n) at (t, x); returns false when the field
  // cannot be evaluated there (e.g. a singular mass matrix), which stops the integration
  std::function<bool(double t, const Eigen::VectorXd& x, Eigen::VectorXd& f,
                     Eigen::MatrixXd* dfdx)>
      eval;
  // times where f jumps (a change of support): the integrator stops and restarts there
  std::vector<double> breaks;
};

struct FlowOptions {
  double rtol = 1e-11;
  double atol = 1e-12;
  long max_steps = 20000;  // CVODE steps of one flow, all segments together
};

struct FlowSample {
  double t = 0;
  Eigen::VectorXd x;
};

struct Flow {
  bool ok = false;
  std::string message;      // why not ok
  Eigen::VectorXd x;        // x(t1)
  Eigen::MatrixXd S;        // d x(t1) / d x(t0), with sensitivity
  long steps = 0;           // CVODE steps, all segments
  std::vector<FlowSample> samples;  // at the requested times
};

// x(t1) from x(t0) = x0; with `sensitivity` also S. `sample_times` (increasing, in
// [t0, t1]) are recorded in Flow::samples.
Flow integrate_flow(const VectorField& field, double t0, double t1, const Eigen::VectorXd& x0,
                    bool sensitivity, const FlowOptions& opt = {},
                    const std::vector<double>& sample_times = {});

struct OrbitOptions {
  int max_iterations = 30;
  double tol = 1e-8;         // on |x(T) - D x0|_inf
  double max_step = 0.5;     // largest Newton step, |dx|_inf (steps are scaled down to it)
  int max_halvings = 8;      // of a step that does not decrease the residual
  FlowOptions flow;
  // recorded in Orbit::samples from the flow of the solution (increasing, in [t0, t0 + T]):
  // what the caller wants to know along the orbit, without integrating it once more
  std::vector<double> sample_times;
};

struct Orbit {
  bool converged = false;
  std::string message;
  Eigen::VectorXd x0;              // initial state
  Eigen::VectorXd xT;              // x(t0 + T)
  double residual = 0;             // |x(T) - D x0|_inf
  int iterations = 0;              // Newton iterations (flows with sensitivities)
  Eigen::MatrixXd S;               // d x(T) / d x0 at the solution
  Eigen::MatrixXd monodromy;       // D S: the return map x0 -> D x(T) linearised
  Eigen::VectorXcd eigenvalues;    // of monodromy, largest modulus first
  std::vector<double> history;     // residual after each iteration
  std::vector<FlowSample> samples;  // at OrbitOptions::sample_times, from x0 (the last flow)
};

// Newton on x0 for x(t0 + T) = D x0 from `guess`, with step limiting and halving.
Orbit find_orbit(const VectorField& field, double t0, double T, const Eigen::MatrixXd& D,
                 const Eigen::VectorXd& guess, const OrbitOptions& opt = {});

// Eigenvalues of a real square matrix, largest modulus first.
Eigen::VectorXcd sorted_eigenvalues(const Eigen::MatrixXd& a);

}  // namespace sinew
