// The gait problem through IPOPT (coinor-libipopt-dev), interior point with exact first
// derivatives and a Hessian of the Lagrangian from central differences of those exact
// derivatives (or IPOPT's limited-memory L-BFGS estimate). Takes the same NlpProblem as the
// runtime's SLSQP (runtime/solvers/nlp.h); SLSQP stalls on this problem from an infeasible
// start (hundreds of inequality rows, most inactive), IPOPT does not.
#pragma once

#include <Eigen/Dense>

#include <string>

#include "runtime/solvers/nlp.h"

namespace sinew::biped {

// The Hessian of the Lagrangian IPOPT's Newton steps use.
enum class IpoptHessian {
  // central differences of the exact gradient and Jacobians (2 n evaluations of the problem
  // per iteration): the problem is stiff (curvatures over 1e5 times its gradient in some
  // directions), where a quasi-Newton estimate does not converge
  Differences,
  LimitedMemory,  // IPOPT's L-BFGS (limited_memory_max_history 6)
};

struct IpoptOptions {
  double tol = 1e-6;              // IPOPT's tol (scaled KKT error)
  double constraint_tol = 1e-6;   // constr_viol_tol, in the units of the constraint rows
  int max_iterations = 1000;
  IpoptHessian hessian = IpoptHessian::Differences;
  double hessian_step = 1e-6;     // relative step of the differences: h_i = step max(1, |x_i|)
  int print_level = 0;            // IPOPT's print_level (5: the iteration log, on stdout)
  // From a converged step: IPOPT's barrier parameter starts small and falls monotonically
  // (mu_init 1e-6), and the start is pushed off its active bounds and rows by 1e-8 only
  // (bound_push, bound_frac and their slack_ variants; IPOPT's defaults 1e-2), so the first
  // iterations stay near the step instead of moving into the interior and back.
  bool warm_start = false;
};

struct IpoptResult {
  Eigen::VectorXd x;
  double objective = 0;
  bool success = false;           // IPOPT: Solve_Succeeded or Solved_To_Acceptable_Level
  std::string status;             // "IPOPT: Solve_Succeeded, 42 iterations, |c| = 3e-9"
  int iterations = 0;
  int evaluations = 0;            // objective evaluations (the Hessian's not counted)
  double constraint_violation = 0;
};

IpoptResult solve_ipopt(const NlpProblem& problem, const Eigen::VectorXd& x0,
                        const IpoptOptions& options = {});

}  // namespace sinew::biped
