// The compensating-mass biped of Vukobratovic & Frank, Appendix I
// (examples/vukobratovic/compensating_mass_biped.yaml): its half-step as a vector field of
// the lever angles, the repeatability (half-step symmetry) conditions, and what a found
// gait requires (friction, angle ranges, speed).
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <vector>

#include "examples/common/loaded_model.h"
#include "runtime/analysis/periodic_orbit.h"
#include "runtime/dynamics/reduced_model.h"

namespace sinew::vukobratovic {

// specs/compensating_mass_biped.yaml in the source tree
std::string biped_spec_path();

class Biped {
 public:
  // the generated kernels linked into the program (generated/compensating_mass_biped)
  explicit Biped(const std::string& spec_path);

  // x = (psi, theta, psi', theta') over one half-step [0, T] of the program with largest
  // leg angle alpha_m: part 1 (support on the rear foot) before T/2, part 2 after
  VectorField half_step(double T, double alpha_m) const;
  // the kernel parameters at time t of the half-step
  Eigen::VectorXd params(double T, double alpha_m, double t) const;
  void params(double T, double alpha_m, double t, Eigen::VectorXd& p) const;  // into p
  // the mirror of the state, y -> -y: (psi, -theta, psi', -theta')
  static Eigen::MatrixXd mirror();

  const ReducedModel& reduced() const { return *reduced_; }
  const LoadedModel& model() const { return model_; }
  double total_mass() const { return mass_; }
  double leg_length() const { return leg_; }
  double gravity() const { return g_; }

 private:
  LoadedModel model_;
  std::unique_ptr<ReducedModel> reduced_;
  Eigen::VectorXd defaults_;  // the kernel parameters' defaults
  int iT_ = -1, ialpha_ = -1, isag_ = -1, ilat_ = -1;
  double mass_ = 0, leg_ = 0, g_ = 0;
};

// A starting guess for the repeatable half-step from the forcing alone: with the lever's
// acceleration a_k of part 1 at rest (x = 0) and -a_k in part 2, the symmetry conditions of
// a double integrator give psi'_0 = -a_psi T/4 and theta_0 = -a_theta T^2/8.
Eigen::VectorXd forcing_guess(const Biped& b, double T, double alpha_m);

// What a half-step requires, from samples of the flow
struct GaitMeasures {
  double psi_range = 0;      // max |psi| over the half-step, rad
  double theta_range = 0;    // max |theta|, rad
  double friction = 0;       // max |R_xy| / R_z of the ground reaction where R_z > 0, -
  double min_normal = 0;     // min R_z, N (<= 0: the foot would lift off, infeasible)
  double speed = 0;          // mean forward speed 2 l sin(alpha_m/2) / T, m/s
  // max |M_z| over the half-step, N m: the yaw moment the support foot must apply (the
  // machine does not turn about the vertical; a point foot applies none, so it is carried
  // by the friction of a foot of some size)
  double yaw_torque = 0;
  double yaw_arm = 0;        // max |M_z| / R_z where R_z > 0, m: a disc foot with uniform
                             // pressure carries |M_z| <= (2/3) mu R_z r, so r >= 1.5 yaw_arm / mu
  std::vector<double> t, psi, theta, psi_dot, theta_dot, mu, rx, ry, rz, mz;  // the samples
};

// Samples the half-step from x0 (n samples) and evaluates the reactions: the resultant
// of the ground forces m (a_com - g) is carried by the support foot (the sliding foot is
// unloaded), so the friction it needs is |R_xy| / R_z.
GaitMeasures measure(const Biped& b, double T, double alpha_m, const Eigen::VectorXd& x0,
                     int n = 201, const FlowOptions& opt = {});
// The same from samples of the flow taken elsewhere (find_orbit's Orbit::samples at
// sample_times(T, n)): no flow of its own
GaitMeasures measure(const Biped& b, double T, double alpha_m,
                     const std::vector<FlowSample>& samples);
// n equally spaced times over [0, T], the first 0 and the last T
std::vector<double> sample_times(double T, int n);

}  // namespace sinew::vukobratovic

namespace sinew::vukobratovic {

// One repeatable half-step of the operating diagram, or a point where Newton failed
struct DiagramPoint {
  bool converged = false;
  std::string message;        // why not
  Eigen::VectorXd x0;         // initial state (psi, theta, psi', theta')
  double residual = 0;        // |x(T) - D x0|_inf
  int iterations = 0;
  double max_eigenvalue = 0;  // largest |eigenvalue| of the half-step monodromy
  GaitMeasures measures;      // sampled at 61 points (series dropped)
  int tried_neighbours = 0;   // converged neighbours at the last retry (operating_diagram)
};

struct Diagram {
  std::vector<double> T, alpha_m;
  std::vector<std::vector<DiagramPoint>> at;  // at[i][j]: T[i], alpha_m[j]
  double seconds = 0;
  int converged = 0;
};

// The Newton and flow options of the operating diagram (`sinew reproduce vukobratovic`,
// bench/bench_vukobratovic.cpp)
OrbitOptions diagram_options();

// Solve every grid point: each row (one T) marches up in alpha_m from its converged
// neighbour (continuation), falling back to forcing_guess; rows run in parallel on
// `threads` threads (0: all). Then every failed point retries from its converged
// neighbours in both directions. A point that still does not converge stays marked.
Diagram operating_diagram(const Biped& b, const std::vector<double>& T,
                          const std::vector<double>& alpha_m, unsigned threads = 0,
                          const OrbitOptions& opt = {});

}  // namespace sinew::vukobratovic
