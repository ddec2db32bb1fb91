// Continuation of solutions of G(x, lambda) = 0 in a scalar lambda, generic and on the
// static equilibrium of a StaticModel:
//  - sweep_natural: lambda on a grid a..b, each solve warm-started by a secant predictor
//    through the previous two solutions, failed steps halved a bounded number of times.
//    Cannot pass a limit point; it stops there and says so.
//  - trace_arclength: pseudo-arclength continuation in the scaled variables
//    u = (x / x_scale, (lambda - a) / (b - a)); follows the curve around limit points and
//    reports limit points (sign change of d lambda / ds) and branch points (sign change of
//    det [[G_u], [t^T]]), each located by bisection along the step.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

// G: n equations in x (n) at lambda; jacobian: G_x (n x n); dlambda: dG/dlambda (n).
struct ParametricSystem {
  int n = 0;
  std::function<void(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& G)> residual;
  std::function<void(const Eigen::VectorXd& x, double lambda, Eigen::MatrixXd& Gx)> jacobian;
  std::function<void(const Eigen::VectorXd& x, double lambda, Eigen::VectorXd& Gl)> dlambda;
};

struct ContinuationOptions {
  NonlinearOptions solver;    // every corrector solve
  int max_halvings = 6;       // natural sweep: halvings of one grid step before giving up
  double ds = 0.02;           // arclength: first step, in scaled units (lambda range = 1)
  double ds_min = 1e-6;       // arclength: give up when a step this small fails
  double ds_max = 0.1;        // arclength: largest step
  int max_points = 2000;      // arclength: stop after this many points
  Eigen::VectorXd x_scale;    // arclength: scale of each unknown; empty = ones
};

struct CurvePoint {
  Eigen::VectorXd x;
  double lambda = 0;
  NonlinearResult solve;      // the corrector solve that produced the point
  double dlambda_ds = 0;      // arclength: lambda component of the unit tangent (scaled)
};

struct ContinuationEvent {
  double lambda = 0;          // where it was located
  Eigen::VectorXd x;
  int after_point = 0;        // it lies between points[after_point] and points[after_point+1]
};

struct Curve {
  std::vector<CurvePoint> points;
  std::vector<ContinuationEvent> limit_points, branch_points;
  bool completed = false;     // reached lambda = b
  std::string message;        // why it stopped
};

// Called after each accepted point (index into Curve::points, its lambda); return false to
// stop the sweep (message "cancelled").
using ProgressFn = std::function<bool(int point, double lambda)>;
// A solve of G(x, lambda) = 0 from a guess.
using Corrector = std::function<NonlinearResult(const Eigen::VectorXd& guess, double lambda)>;

// steps + 1 points at lambda = a + i (b - a) / steps. The first solve starts from x0.
Curve sweep_natural(const Corrector& correct, const Eigen::VectorXd& x0, double a, double b,
                    int steps, const ContinuationOptions& options = {},
                    const ProgressFn& progress = {});
Curve sweep_natural(const ParametricSystem& system, const Eigen::VectorXd& x0, double a, double b,
                    int steps, const ContinuationOptions& options = {},
                    const ProgressFn& progress = {});

// From the solution near x0 at lambda = a towards lambda = b (a != b). Stops when lambda
// reaches b (the last point is then solved at b exactly), when the curve turns back past a,
// after max_points, or when the step falls below ds_min.
Curve trace_arclength(const ParametricSystem& system, const Eigen::VectorXd& x0, double a,
                      double b, const ContinuationOptions& options = {},
                      const ProgressFn& progress = {});

// ---- on the static equilibrium ---------------------------------------------------------

// The swept quantity: a kernel parameter p[index], or the target length of the inextensible
// cable with spec index `index`.
struct SweepQuantity {
  enum class Kind { Parameter, CableLength };
  Kind kind = Kind::Parameter;
  int index = 0;
  std::string name;  // parameter name, or "length of cable 'long'"
  // Throw std::invalid_argument naming what is known (a cable-force F_ slot or an elastic
  // cable cannot be swept this way).
  static SweepQuantity parameter(const StaticModel& model, const std::string& name);
  static SweepQuantity cable_length(const StaticModel& model, const std::string& cable);
};

struct JointRanges;  // runtime/analysis/joint_ranges.h

struct SweepOptions {
  ContinuationOptions continuation;
  EquilibriumOptions equilibrium;  // natural sweep: slack release per point
  // natural sweep: when set, every point is solve_bounded_equilibrium with these ranges as
  // bounds (warm-started from the last point), and the stability is on the coordinates the
  // stops do not hold (analyse_stability_on_stops). The arclength trace refuses it.
  const JointRanges* ranges = nullptr;
  bool stability = false;          // analyse equilibrium_stiffness at each point
  StabilityOptions stability_options;
};

struct SweepPoint {
  double value = 0;                       // the swept quantity
  EquilibriumResult equilibrium;
  std::optional<StabilityResult> stability;
};

struct SweepResult {
  std::string quantity;
  std::vector<SweepPoint> points;
  std::vector<ContinuationEvent> limit_points, branch_points;  // x = (q, F inextensible)
  bool completed = false;
  std::string message;
};

// Natural sweep of the equilibrium (slack cables released at every point, as in
// solve_equilibrium). base: p, target lengths and the initial guess at the first value.
SweepResult sweep_equilibrium(const StaticModel& model, const EquilibriumInput& base,
                              const SweepQuantity& quantity, double a, double b, int steps,
                              const SweepOptions& options = {}, const ProgressFn& progress = {});

// Arclength continuation of the equilibrium with the cable set of base.p held fixed (a
// tension-only cable that goes slack on the branch makes those points invalid, with a
// warning). A parameter sweep needs the static_residual_dp kernel.
SweepResult trace_equilibrium(const StaticModel& model, const EquilibriumInput& base,
                              const SweepQuantity& quantity, double a, double b,
                              const SweepOptions& options = {}, const ProgressFn& progress = {});

}  // namespace sinew
