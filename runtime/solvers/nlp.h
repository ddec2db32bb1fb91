// Smooth nonlinear programs with exact gradients, solved by NLopt's SLSQP:
//   minimise f(x)  subject to  c_eq(x) = 0,  c_in(x) <= 0,  lower <= x <= upper.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <string>

namespace sinew {

struct NlpProblem {
  int n = 0;
  // f(x); when grad is non-null, also fill *grad (n, already sized).
  std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd* grad)> objective;
  int n_eq = 0;
  // c (n_eq) and, when jac is non-null, *jac (n_eq x n, d c_i / d x_j), both already sized.
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& c, Eigen::MatrixXd* jac)> equality;
  int n_ineq = 0;  // c_in(x) <= 0, same convention as equality
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& c, Eigen::MatrixXd* jac)>
      inequality;
  Eigen::VectorXd lower, upper;  // n each; empty = unbounded; +-inf allowed
};

struct NlpOptions {
  double constraint_tol = 1e-9;  // accepted |c_eq| and max(c_in, 0), in the units of c
  double ftol_rel = 1e-14;
  double xtol_rel = 1e-12;
  int max_evaluations = 2000;
};

struct NlpResult {
  Eigen::VectorXd x;
  double objective = 0;
  bool success = false;          // NLopt reported convergence AND the constraints hold
  int nlopt_code = 0;            // nlopt::result as an int (1..4 converged, 5 maxeval, < 0 failure)
  std::string message;           // e.g. "SLSQP: converged (xtol_rel reached), |c| = 3e-13"
  int evaluations = 0;           // objective evaluations
  double constraint_violation = 0;  // max over |c_eq|, max(c_in, 0) and bound violations
};

// x0: n, clipped into the bounds. Never throws for a failed solve (read success/message);
// throws std::invalid_argument on inconsistent sizes.
NlpResult solve_nlp(const NlpProblem& problem, const Eigen::VectorXd& x0,
                    const NlpOptions& options = {});

}  // namespace sinew
