// The gait problem through IPOPT (coinor-libipopt-dev), interior point with exact first
// derivatives and a limited-memory (L-BFGS) Hessian. Takes the same NlpProblem as the
// runtime's SLSQP (runtime/solvers/nlp.h); SLSQP stalls on this problem from an infeasible
// start (hundreds of inequality rows, most inactive), IPOPT does not.
#pragma once

#include <Eigen/Dense>

#include <string>

#include "runtime/solvers/nlp.h"

namespace sinew::biped {

struct IpoptOptions {
  double tol = 1e-6;              // IPOPT's tol (scaled KKT error)
  double constraint_tol = 1e-6;   // constr_viol_tol, in the units of the constraint rows
  int max_iterations = 1000;
};

struct IpoptResult {
  Eigen::VectorXd x;
  double objective = 0;
  bool success = false;           // IPOPT: Solve_Succeeded or Solved_To_Acceptable_Level
  std::string status;             // "IPOPT: Solve_Succeeded, 42 iterations, |c| = 3e-9"
  int iterations = 0;
  int evaluations = 0;            // objective evaluations
  double constraint_violation = 0;
};

IpoptResult solve_ipopt(const NlpProblem& problem, const Eigen::VectorXd& x0,
                        const IpoptOptions& options = {});

}  // namespace sinew::biped
