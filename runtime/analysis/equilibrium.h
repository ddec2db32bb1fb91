// Static equilibrium of a StaticModel. Unknowns x = (q, F of the inextensible cables);
// equations
//   static_residual(q; p with F) = 0           (nq: dU/dq + sum_i F_i dl_i/dq)
//   l_i(q) - L_i = 0                           (one per inextensible cable)
// with the exact Jacobian [[static_residual_jacobian, J_inext^T], [J_inext, 0]] from the
// kernels. Tension-only elastic cables that come out pushing are removed (active_<cable> = 0)
// and the system is solved again, until the set of slack cables settles.
#pragma once

#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

#include "runtime/analysis/static_model.h"
#include "runtime/solvers/nonlinear.h"

namespace sinew {

// The equilibrium equations at fixed p and target lengths, as a square system in x.
// p and the target lengths stay public so continuation can move one of them (not their
// sizes). The object owns the workspace residual and jacobian fill, sized once here, so a
// solver iteration allocates nothing (given F and J of their final size); one object per
// thread.
class EquilibriumEquations {
 public:
  // constrained = false: the critical-point variant, x = q, F = potential_gradient,
  // J = potential_hessian (inextensible cables play no part).
  EquilibriumEquations(const StaticModel& model, Eigen::VectorXd p,
                       Eigen::VectorXd target_lengths, bool constrained = true);

  int size() const;  // nq + (number of inextensible cables when constrained)
  bool constrained() const { return constrained_; }
  void residual(const Eigen::VectorXd& x, Eigen::VectorXd& F) const;
  void jacobian(const Eigen::VectorXd& x, Eigen::MatrixXd& J) const;
  // A view of this object: it must outlive the returned system.
  NonlinearSystem system() const;
  // p with the F_<cable> slots of the inextensible cables taken from x.
  Eigen::VectorXd p_at(const Eigen::VectorXd& x) const;

  const StaticModel& model;
  Eigen::VectorXd p;               // np
  Eigen::VectorXd target_lengths;  // one per inextensible cable, m

 private:
  // p with the F_ slots taken from x, into pf_ (no allocation).
  void fill_p(const Eigen::VectorXd& x) const;

  bool constrained_;
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  mutable Eigen::VectorXd pf_, lengths_;  // np, nc
  mutable RowMatrix Jq_, Jl_;             // nq x nq, nc x nq: the kernels write row-major
};

struct EquilibriumInput {
  Eigen::VectorXd p;               // np base values; F_<cable> slots are unknowns (ignored),
                                   // active_<cable> = 0 keeps an elastic cable removed
  Eigen::VectorXd target_lengths;  // one per inextensible cable (spec order), m
  Eigen::VectorXd q0;              // initial guess, nq
  Eigen::VectorXd F0;              // initial tensions of the inextensible cables, N; empty = 0
};

struct EquilibriumOptions {
  NonlinearOptions solver;
  bool release_slack = true;  // remove tension-only elastic cables that push, then re-solve
  double slack_tol = 0;       // N: a tension below -slack_tol counts as pushing
};

struct CableTension {
  std::string name;
  double tension = 0;  // N; elastic: active*K*(l - l_v), inextensible: the multiplier F
  bool slack = false;  // removed by the solver because it would push
};

// A coordinate held on a bound of its joint range (solve_bounded_equilibrium).
struct ActiveBound {
  std::string coordinate;
  std::string side;     // "lower" or "upper"
  double value = 0;     // the bound, rad or m
  double reaction = 0;  // what the stop exerts on the coordinate, N*m (or N)
};

struct EquilibriumResult {
  Eigen::VectorXd q;                      // nq
  std::vector<CableTension> tensions;     // every cable, spec order
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  // total centre of mass (x, y), m
  std::optional<bool> com_over_support;   // empty when the model gives no support interval
  double residual = 0;                    // ||equations||_2 at q (and F)
  int iterations = 0;                     // solver iterations, all slack rounds together
  bool converged = false;
  bool valid = false;  // converged, no inextensible cable in compression, slack set settled
  std::string message;
  std::vector<std::string> warnings;
  std::vector<std::string> slack_cables;  // tension-only cables the solver removed
  Eigen::VectorXd p;                      // p at the solution: F_ filled, active_ as used
  // Filled where the caller knows the joint ranges (joint_ranges.h, the command line):
  std::vector<std::string> outside_range;  // "q1 = 2.1 rad is outside its range [..]"
  std::vector<ActiveBound> active_bounds;  // bounded solve: coordinates held at a bound
  Eigen::VectorXd q_solver;  // q as the solver left it, when q above is wrapped (else empty)
};

// Solves for q and the inextensible cables' tensions. Never throws on non-convergence (see
// converged, valid, message); throws std::invalid_argument on inputs of the wrong size.
EquilibriumResult solve_equilibrium(const StaticModel& model, const EquilibriumInput& input,
                                    const EquilibriumOptions& options = {});

// Critical point of U (a minimum when potential_hessian is positive definite): solves
// potential_gradient(q; p) = 0 from q0. Inextensible cables are not part of U; when the model
// has any, their F_ slots are set to 0 and a warning says they were ignored.
EquilibriumResult solve_critical_point(const StaticModel& model, const Eigen::VectorXd& p,
                                       const Eigen::VectorXd& q0,
                                       const EquilibriumOptions& options = {});

// The result at solve.x for the given equations: tensions, com, support, residual, and
// validity (an inextensible tension-only cable with F < 0 makes it invalid, with a message
// after the solver's). Slack bookkeeping is the caller's. Used by solve_equilibrium and the
// continuation sweeps.
EquilibriumResult describe_equilibrium(const EquilibriumEquations& equations,
                                       const NonlinearResult& solve);

}  // namespace sinew
