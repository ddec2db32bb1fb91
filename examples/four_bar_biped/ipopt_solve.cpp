#include "examples/four_bar_biped/ipopt_solve.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <exception>
#include <limits>
#include <sstream>

namespace sinew::biped {

namespace {

using Ipopt::Index;
using Ipopt::Number;

class GaitTnlp : public Ipopt::TNLP {
 public:
  GaitTnlp(const NlpProblem& p, const Eigen::VectorXd& x0, const IpoptOptions& o,
           IpoptResult& out)
      : p_(p), x0_(x0), opt_(o), out_(out) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = p_.n;
    m = p_.n_eq + p_.n_ineq;
    nnz_jac = n * m;
    nnz_h = opt_.hessian == IpoptHessian::Differences ? n * (n + 1) / 2 : 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl,
                       Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = p_.lower.size() ? std::max(p_.lower[i], -2e19) : -2e19;
      xu[i] = p_.upper.size() ? std::min(p_.upper[i], 2e19) : 2e19;
    }
    for (Index j = 0; j < m; ++j) {
      gl[j] = j < p_.n_eq ? 0 : -2e19;
      gu[j] = 0;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = x0_[i];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    return guard([&] {
      ++out_.evaluations;
      f = p_.objective(Eigen::Map<const Eigen::VectorXd>(x, n), nullptr);
    });
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    return guard([&] {
      Eigen::VectorXd gr(n);
      p_.objective(Eigen::Map<const Eigen::VectorXd>(x, n), &gr);
      std::copy(gr.data(), gr.data() + n, g);
    });
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return guard([&] {
      const Eigen::Map<const Eigen::VectorXd> xv(x, n);
      Eigen::VectorXd c;
      if (p_.n_eq) {
        c.resize(p_.n_eq);
        p_.equality(xv, c, nullptr);
        std::copy(c.data(), c.data() + p_.n_eq, g);
      }
      if (p_.n_ineq) {
        c.resize(p_.n_ineq);
        p_.inequality(xv, c, nullptr);
        std::copy(c.data(), c.data() + p_.n_ineq, g + p_.n_eq);
      }
      (void)m;
    });
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* iRow, Index* jCol,
                  Number* values) override {
    if (!values) {
      for (Index r = 0, k = 0; r < m; ++r)
        for (Index c = 0; c < n; ++c, ++k) {
          iRow[k] = r;
          jCol[k] = c;
        }
      return true;
    }
    return guard([&] {
      const Eigen::Map<const Eigen::VectorXd> xv(x, n);
      Eigen::VectorXd c;
      Eigen::MatrixXd J;
      Index k = 0;
      auto put = [&](int rows) {
        for (Index r = 0; r < rows; ++r)
          for (Index col = 0; col < n; ++col) values[k++] = J(r, col);
      };
      if (p_.n_eq) {
        c.resize(p_.n_eq);
        J.resize(p_.n_eq, n);
        p_.equality(xv, c, &J);
        put(p_.n_eq);
      }
      if (p_.n_ineq) {
        c.resize(p_.n_ineq);
        J.resize(p_.n_ineq, n);
        p_.inequality(xv, c, &J);
        put(p_.n_ineq);
      }
    });
  }
  // The Hessian of obj_factor f + lambda^T g (lower triangle, row by row), by central
  // differences of the exact gradients: column j from the gradients at x +- h_j e_j.
  bool eval_h(Index n, const Number* x, bool, Number obj_factor, Index m, const Number* lambda,
              bool, Index, Index* iRow, Index* jCol, Number* values) override {
    if (!values) {
      for (Index r = 0, k = 0; r < n; ++r)
        for (Index c = 0; c <= r; ++c, ++k) {
          iRow[k] = r;
          jCol[k] = c;
        }
      return true;
    }
    return guard([&] {
      const Eigen::Map<const Eigen::VectorXd> lam(lambda, m);
      const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(x, n);
      auto lagrangian_gradient = [&](const Eigen::VectorXd& xv) {
        Eigen::VectorXd g(n), c;
        Eigen::MatrixXd J;
        p_.objective(xv, &g);
        g *= obj_factor;
        if (p_.n_eq) {
          c.resize(p_.n_eq);
          J.resize(p_.n_eq, n);
          p_.equality(xv, c, &J);
          g += J.transpose() * lam.head(p_.n_eq);
        }
        if (p_.n_ineq) {
          c.resize(p_.n_ineq);
          J.resize(p_.n_ineq, n);
          p_.inequality(xv, c, &J);
          g += J.transpose() * lam.tail(p_.n_ineq);
        }
        return g;
      };
      Eigen::MatrixXd H(n, n);
      for (Index j = 0; j < n; ++j) {
        const double h = opt_.hessian_step * std::max(1.0, std::abs(x0[j]));
        Eigen::VectorXd a = x0, b = x0;
        a[j] += h;
        b[j] -= h;
        H.col(j) = (lagrangian_gradient(a) - lagrangian_gradient(b)) / (2 * h);
      }
      H = 0.5 * (H + H.transpose()).eval();
      for (Index r = 0, k = 0; r < n; ++r)
        for (Index c = 0; c <= r; ++c) values[k++] = H(r, c);
    });
  }
  void finalize_solution(Ipopt::SolverReturn status, Index n, const Number* x, const Number*,
                         const Number*, Index m, const Number* g, const Number*, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    out_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    out_.objective = obj;
    double viol = 0;
    for (Index j = 0; j < m; ++j) viol = std::max(viol, j < p_.n_eq ? std::abs(g[j]) : g[j]);
    // the violation of the x returned, rows and bounds, evaluated again: IPOPT's g is of its
    // own last iterate (with honor_original_bounds off below they coincide; an x moved onto
    // its bounds afterwards violated a torque row by 3e-6 where g said 1e-8)
    const bool again = guard([&] {
      Eigen::VectorXd c;
      if (p_.n_eq) {
        c.resize(p_.n_eq);
        p_.equality(out_.x, c, nullptr);
        viol = std::max(viol, c.cwiseAbs().maxCoeff());
      }
      if (p_.n_ineq) {
        c.resize(p_.n_ineq);
        p_.inequality(out_.x, c, nullptr);
        viol = std::max(viol, c.maxCoeff());
      }
    });
    if (!again) viol = std::numeric_limits<double>::infinity();
    for (Index i = 0; i < n; ++i) {
      if (p_.lower.size()) viol = std::max(viol, p_.lower[i] - x[i]);
      if (p_.upper.size()) viol = std::max(viol, x[i] - p_.upper[i]);
    }
    out_.constraint_violation = std::max(viol, 0.0);
    status_ = status;
  }
  Ipopt::SolverReturn status() const { return status_; }

 private:
  template <class F>
  bool guard(F&& f) {
    try {
      f();
      return true;
    } catch (const std::exception&) {
      return false;  // IPOPT then cuts the step back
    }
  }
  const NlpProblem& p_;
  Eigen::VectorXd x0_;
  const IpoptOptions& opt_;
  IpoptResult& out_;
  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
};

const char* status_name(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    default: return "failed";
  }
}

}  // namespace

IpoptResult solve_ipopt(const NlpProblem& problem, const Eigen::VectorXd& x0,
                        const IpoptOptions& opt) {
  IpoptResult out;
  out.x = x0;
  Ipopt::SmartPtr<GaitTnlp> nlp = new GaitTnlp(problem, x0, opt, out);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", opt.print_level);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetStringValue("hessian_approximation",
                                 opt.hessian == IpoptHessian::Differences ? "exact"
                                                                          : "limited-memory");
  app->Options()->SetStringValue("mu_strategy", opt.warm_start ? "monotone" : "adaptive");
  if (opt.warm_start) {
    app->Options()->SetNumericValue("mu_init", 1e-6);
    for (const char* o : {"bound_push", "bound_frac", "slack_bound_push", "slack_bound_frac"})
      app->Options()->SetNumericValue(o, 1e-8);
  }
  app->Options()->SetNumericValue("tol", opt.tol);
  app->Options()->SetNumericValue("constr_viol_tol", opt.constraint_tol);
  app->Options()->SetIntegerValue("max_iter", opt.max_iterations);
  app->Options()->SetNumericValue("acceptable_tol", 1e-4);
  app->Options()->SetIntegerValue("acceptable_iter", 10);
  app->Options()->SetNumericValue("acceptable_constr_viol_tol", opt.constraint_tol);
  // return IPOPT's iterate as it is (within bound_relax_factor, 1e-8 relative, of the variable
  // bounds), not moved onto the bounds afterwards: at a bound where a row is steep in that
  // variable (the double support's duration at its minimum) the move violates the row
  app->Options()->SetStringValue("honor_original_bounds", "no");
  Ipopt::ApplicationReturnStatus st = app->Initialize();
  if (st == Ipopt::Solve_Succeeded) st = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(nlp));
  if (Ipopt::IsValid(app->Statistics())) out.iterations = app->Statistics()->IterationCount();
  out.success = (st == Ipopt::Solve_Succeeded || st == Ipopt::Solved_To_Acceptable_Level) &&
                out.constraint_violation <= 10 * opt.constraint_tol;
  std::ostringstream s;
  s << "IPOPT: " << status_name(st) << ", " << out.iterations << " iterations, max violation "
    << out.constraint_violation;
  out.status = s.str();
  return out;
}

}  // namespace sinew::biped
