// Attachment-point design of the linear motors of a leg (Chevallereau, Wenger, Aoustin et
// al. 2021, sections 3-6): for an architecture of three motors out of {Ma, Mak, Mk, Mkh, Mh},
// find the attachment parameters that minimise mu C1 + C2 over the desired motions D,
//   C1 = max over D and motors of |F_i|,   C2 = integral over D of sum_i F_i^2,
// with the forces from Gamma = B(q, x) F, B_ji = dL_i/dq_j (the lever arms, kernel
// motor_length_jacobian of specs/human_leg_motors.yaml) and exact gradients from
// motor_length_jacobian_dp. The minimax is solved in epigraph form by SLSQP (NLopt).
#pragma once

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "examples/linear_motor/motions.h"
#include "runtime/kernel_model.h"

namespace sinew::linear_motor {

// The five motor types of the paper's Fig. 1, in the order of specs/human_leg_motors.yaml.
enum Motor { kMa, kMak, kMk, kMkh, kMh, kMotorTypes };
const char* motor_name(int motor);
bool is_mono(int motor);
// joints (0 ankle, 1 knee, 2 hip) a motor spans
std::vector<int> spanned_joints(int motor);

// One sample of D: the leg's configuration, velocity and joint torques, with its weight in
// the integral of C2 (s).
struct DesignSample {
  Eigen::Vector3d q, qd, tau;
  double weight = 0;
};

// D as design samples: every sample of every motion, weighted by its motion's dt.
std::vector<DesignSample> design_samples(const std::vector<Motion>& motions);
// Every k-th sample, k = max(1, size / target), the weights scaled by k so C2 keeps its
// meaning: the optimiser's D.
std::vector<DesignSample> thin_samples(const std::vector<DesignSample>& all, size_t target);

struct Architecture {
  int number = 0;                  // the paper's numbering (Fig. 1, appendix 8.3)
  std::array<int, 3> motors{};     // Motor types
  std::string label() const;       // "Ma, Mak, Mkh"
};
// The eight non-redundant architectures of the paper, numbered as in its appendix 8.3.
std::vector<Architecture> architectures();

// One motor's design parameters, by kernel parameter name (dA_a, qAB_a, dB_a, ...).
struct MotorDesign {
  int motor = 0;
  std::vector<std::string> names;
  std::vector<double> values;
  double c1 = 0;        // max |F| over D, N
  double c2 = 0;        // integral of F^2 over D, N^2 s
  double max_speed = 0; // max |dL/dt| over D, m/s (checked a posteriori, as the paper does)
};

struct DesignResult {
  Architecture arch;
  std::vector<MotorDesign> motors;  // in arch.motors order
  double c1 = 0, c2 = 0;            // totals: max and sum over the motors
  double lower_bound = 0;           // of C1, the paper's way (section 6)
  double heuristic_c1 = 0, heuristic_c2 = 0;  // at the heuristic initial guess
  bool converged = false;
  int starts = 0, evaluations = 0;
  std::string message;              // why not converged, or the solver's summary
  double above_bound() const { return 100 * (c1 / lower_bound - 1); }  // %
};

struct DesignOptions {
  double mu = 30000;               // weight of C1 (the paper's value)
  double r_distal = 0.1;           // disc of the distal attachment (and bi-articular proximal)
  double max_proximal = 0.4;       // mono-articular proximal point on the axis, 0..0.4 m
  double margin = 10.0 * M_PI / 180;  // from the transmission singularities (mono-articular)
  int constraint_stride = 1;       // every k-th sample enters the minimax constraints
  int max_evaluations = 400;       // per start
  int starts = 3;                  // per branch choice, for architectures with bi-articular motors
  // global screen, for architectures whose local starts end more than screen_gap above their
  // lower bound: screen_points points drawn uniformly (fixed seed) from the whole box of the
  // attachment regions, the screen_starts best by C1 each a further start (the problem has
  // many local optima that the grid over the bi-articular angles alone does not reach)
  double screen_gap = 0.05;
  int screen_points = 20000;
  int screen_starts = 10;
};

class LegDesigner {
 public:
  // kernels: the linked human_leg_motors model. samples: D (all motions concatenated).
  LegDesigner(const KernelModel& kernels, std::vector<DesignSample> samples,
              DesignOptions options = {});

  // extra: further starts (kernel parameter vectors), each tried in every branch whose box
  // holds it
  DesignResult optimise(const Architecture& arch,
                        const std::vector<Eigen::VectorXd>& extra = {}) const;
  // SLSQP from the given starts only (no grid, no screen): each start in every branch whose
  // box holds it; the best result by mu C1 + C2 (the polish step of the global searches,
  // examples/linear_motor/certificate.h)
  DesignResult refine(const Architecture& arch, const std::vector<Eigen::VectorXd>& starts) const;
  // mu C1 + C2 at kernel parameters p on this designer's samples; stops early (returning a
  // value > limit) once mu C1 alone exceeds limit; infinite where a force is not finite
  double cost(const Architecture& arch, const Eigen::VectorXd& p,
              double limit = std::numeric_limits<double>::infinity()) const;
  // Forces of every motor of arch at every sample, for the kernel parameters p (N x 3).
  Eigen::MatrixXd forces(const Architecture& arch, const Eigen::VectorXd& p) const;
  // An architecture's criteria at kernel parameters p, on this designer's samples.
  DesignResult evaluate(const Architecture& arch, const Eigen::VectorXd& p) const;
  // The paper's lower bound of C1 for an architecture (section 6).
  double lower_bound(const Architecture& arch) const;
  const Eigen::VectorXd& defaults() const { return p0_; }
  // kernel parameter vector of a result (defaults for the motors it does not use)
  Eigen::VectorXd params(const DesignResult& r) const;
  const std::vector<DesignSample>& samples() const { return samples_; }
  // Largest relative difference between the exact gradients the optimiser uses (of C2 and of
  // every force) and central differences, at kernel parameters p: a self-check for tests.
  double gradient_error(const Architecture& arch, const Eigen::VectorXd& p) const;

  // Shared with the four-motor designs (redundancy.h): a kernel parameter's index, a motor's
  // design parameters (names), and the box of its attachment region (section 6; branch +-1
  // picks the singularity-free side of a mono-articular motor, ignored for bi-articular
  // ones), appended to lo/hi; lo > hi where the joint's range leaves no such side.
  int param(const std::string& name) const;
  std::vector<std::string> motor_params(int motor) const;
  void region(int motor, int branch, std::vector<double>& lo, std::vector<double>& hi) const;
  const KernelModel& kernels() const { return k_; }
  const DesignOptions& options() const { return opt_; }

 private:
  struct Problem;
  struct Branch;
  // the NLP of one branch choice (signs of the mono-articular motors); null where a joint's
  // range leaves that branch no singularity-free interval
  std::unique_ptr<Branch> branch(const Architecture& arch, const std::vector<int>& signs,
                                 const std::vector<size_t>& rows) const;
  // the three motors' forces at one sample: B(q, p) F = tau
  Eigen::Vector3d sample_forces(const Architecture& arch, const Eigen::VectorXd& p,
                                const DesignSample& s) const;
  // C1 of arch at kernel parameters p, on this designer's samples; stops early (returning a
  // value > limit) once it exceeds limit
  double max_force(const Architecture& arch, const Eigen::VectorXd& p,
                   double limit = std::numeric_limits<double>::infinity()) const;
  Eigen::VectorXd heuristic(const Architecture& arch, const std::vector<int>& branch) const;
  DesignResult run(const Architecture& arch, const std::vector<Eigen::VectorXd>& extra,
                   bool extra_only) const;
  void evaluate_motors(const Architecture& arch, const Eigen::VectorXd& p, MotorDesign* out) const;

  const KernelModel& k_;
  std::vector<DesignSample> samples_;
  DesignOptions opt_;
  Eigen::VectorXd p0_;
  int k_jac_, k_jac_dp_;
  Eigen::Vector3d q_min_, q_max_, tau_peak_q_, tau_max_;
};

// All eight architectures, optimised by `optimiser` (on its samples) and judged by `judge`
// (on its own, usually all of D), on parallel threads; on_start(arch) is called as each one
// starts (from its thread). Results in the order of architectures().
std::vector<DesignResult> optimise_all(const LegDesigner& optimiser, const LegDesigner& judge,
                                       const std::function<void(const Architecture&)>& on_start = {});

}  // namespace sinew::linear_motor
