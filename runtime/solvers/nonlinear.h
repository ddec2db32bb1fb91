// Square nonlinear systems F(x) = 0 with an exact Jacobian: Powell's hybrid (dogleg) method
// from Eigen's unsupported NonLinearOptimization module, and a damped Newton method with a
// backtracking line search on ||F||^2. Used by every static analysis in runtime/analysis/.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <string>

namespace sinew {

// A system of n equations in n unknowns. Both callbacks receive x of size n and must fill
// an output already sized by the caller (F: n, J: n x n with J(i, j) = dF_i/dx_j).
struct NonlinearSystem {
  int n = 0;
  std::function<void(const Eigen::VectorXd& x, Eigen::VectorXd& F)> residual;
  std::function<void(const Eigen::VectorXd& x, Eigen::MatrixXd& J)> jacobian;
};

enum class NonlinearMethod {
  PowellHybrid,  // trust-region dogleg (MINPACK hybrj): robust far from the root
  DampedNewton,  // Newton step, halved until ||F||^2 decreases enough (Armijo)
  Auto,          // Powell hybrid; on failure, damped Newton from the better of x0 and Powell's x
};

struct NonlinearOptions {
  double tol = 1e-10;        // converged when ||F||_2 <= tol (absolute, in the units of F)
  int max_iterations = 200;  // Newton steps, or Powell function evaluations
  NonlinearMethod method = NonlinearMethod::Auto;
};

struct NonlinearResult {
  Eigen::VectorXd x;         // the last iterate; a root only when converged
  bool converged = false;
  double residual_norm = 0;  // ||F(x)||_2
  int iterations = 0;        // summed over the methods that ran
  std::string method;        // the method that produced x, e.g. "damped Newton"
  // "converged in 6 iterations, |F| = 2.1e-15 (damped Newton)" or, on failure,
  // "did not converge after 200 iterations, |F| = 3.2e-4 (Powell hybrid: not making progress)"
  std::string message;
};

// Solves F(x) = 0 from x0 (size n). Never throws on non-convergence: read converged and
// message. A non-finite F or J stops the method and is reported in message.
NonlinearResult solve_nonlinear(const NonlinearSystem& system, const Eigen::VectorXd& x0,
                                const NonlinearOptions& options = {});

// "1.2e-05" style formatting shared by the analyses' messages.
std::string format_number(double value);

}  // namespace sinew
