#include "runtime/solvers/nlp.h"

#include <nlopt.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "runtime/solvers/nonlinear.h"

namespace sinew {

namespace {

struct Callbacks {
  const NlpProblem& problem;
  int evaluations = 0;
};

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
  auto* cb = static_cast<Callbacks*>(data);
  ++cb->evaluations;
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::VectorXd g(n);
  const double f = cb->problem.objective(xv, grad ? &g : nullptr);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = g;
  return f;
}

// NLopt wants the constraint Jacobian row-major: grad[i * n + j] = d c_i / d x_j.
template <bool Equality>
void constraint_cb(unsigned m, double* result, unsigned n, const double* x, double* grad,
                   void* data) {
  auto* cb = static_cast<Callbacks*>(data);
  const auto& fn = Equality ? cb->problem.equality : cb->problem.inequality;
  const Eigen::Map<const Eigen::VectorXd> xv(x, n);
  Eigen::VectorXd c(m);
  Eigen::MatrixXd J(m, n);
  fn(xv, c, grad ? &J : nullptr);
  Eigen::Map<Eigen::VectorXd>(result, m) = c;
  if (grad)
    Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(grad, m, n) =
        J;
}

std::string describe(nlopt::result code) {
  switch (code) {
    case nlopt::SUCCESS: return "converged";
    case nlopt::STOPVAL_REACHED: return "converged (stopval reached)";
    case nlopt::FTOL_REACHED: return "converged (ftol_rel reached)";
    case nlopt::XTOL_REACHED: return "converged (xtol_rel reached)";
    case nlopt::MAXEVAL_REACHED: return "stopped: evaluation limit reached";
    case nlopt::MAXTIME_REACHED: return "stopped: time limit reached";
    case nlopt::FAILURE: return "failed (generic NLopt failure)";
    case nlopt::INVALID_ARGS: return "failed: invalid arguments";
    case nlopt::OUT_OF_MEMORY: return "failed: out of memory";
    case nlopt::ROUNDOFF_LIMITED: return "stopped: roundoff limited";
    case nlopt::FORCED_STOP: return "stopped: forced stop";
    default: break;
  }
  return "NLopt result " + std::to_string(static_cast<int>(code));
}

}  // namespace

NlpResult solve_nlp(const NlpProblem& pr, const Eigen::VectorXd& x0, const NlpOptions& opt) {
  const int n = pr.n;
  if (x0.size() != n || (pr.lower.size() != 0 && pr.lower.size() != n) ||
      (pr.upper.size() != 0 && pr.upper.size() != n))
    throw std::invalid_argument("nlp: x0 and the bounds must have n = " + std::to_string(n) +
                                " entries");
  Eigen::VectorXd lo = pr.lower.size() ? pr.lower : Eigen::VectorXd::Constant(n, -HUGE_VAL);
  Eigen::VectorXd hi = pr.upper.size() ? pr.upper : Eigen::VectorXd::Constant(n, HUGE_VAL);

  Callbacks cb{pr};
  nlopt::opt o(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  o.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + n));
  o.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + n));
  o.set_min_objective(objective_cb, &cb);
  if (pr.n_eq > 0)
    o.add_equality_mconstraint(constraint_cb<true>, &cb,
                               std::vector<double>(pr.n_eq, opt.constraint_tol));
  if (pr.n_ineq > 0)
    o.add_inequality_mconstraint(constraint_cb<false>, &cb,
                                 std::vector<double>(pr.n_ineq, opt.constraint_tol));
  o.set_ftol_rel(opt.ftol_rel);
  o.set_xtol_rel(opt.xtol_rel);
  o.set_maxeval(opt.max_evaluations);

  std::vector<double> x(n);
  for (int i = 0; i < n; ++i) x[i] = std::min(std::max(x0[i], lo[i]), hi[i]);
  NlpResult r;
  double f = 0;
  nlopt::result code = nlopt::FAILURE;
  std::string thrown;
  // the C++ API throws for negative result codes; x keeps the last iterate
  try {
    code = o.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    code = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    code = nlopt::FORCED_STOP;
  } catch (const std::invalid_argument& e) {
    code = nlopt::INVALID_ARGS;
    thrown = e.what();
  } catch (const std::bad_alloc&) {
    code = nlopt::OUT_OF_MEMORY;
  } catch (const std::runtime_error& e) {
    code = nlopt::FAILURE;
    thrown = e.what();
  }
  r.x = Eigen::Map<Eigen::VectorXd>(x.data(), n);
  r.objective = pr.objective(r.x, nullptr);
  r.nlopt_code = static_cast<int>(code);
  r.evaluations = cb.evaluations;

  // check the answer ourselves rather than trusting the result code
  double viol = 0;
  for (int i = 0; i < n; ++i) viol = std::max({viol, lo[i] - r.x[i], r.x[i] - hi[i]});
  if (pr.n_eq > 0) {
    Eigen::VectorXd c(pr.n_eq);
    pr.equality(r.x, c, nullptr);
    viol = std::max(viol, c.cwiseAbs().maxCoeff());
  }
  if (pr.n_ineq > 0) {
    Eigen::VectorXd c(pr.n_ineq);
    pr.inequality(r.x, c, nullptr);
    viol = std::max(viol, c.maxCoeff());
  }
  r.constraint_violation = viol;
  const bool converged = code >= nlopt::SUCCESS && code <= nlopt::XTOL_REACHED;
  const bool feasible = viol <= opt.constraint_tol;
  r.success = converged && feasible && std::isfinite(r.objective);
  r.message = "SLSQP: " + describe(code) + (thrown.empty() ? "" : " (" + thrown + ")") +
              " after " + std::to_string(r.evaluations) + " evaluations, constraint violation " +
              format_number(viol) +
              (converged && !feasible ? " exceeds constraint_tol = " + format_number(opt.constraint_tol)
                                      : "");
  return r;
}

}  // namespace sinew
