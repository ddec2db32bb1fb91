#include "runtime/analysis/continuation.h"

#include "runtime/analysis/joint_ranges.h"

#include <cmath>
#include <stdexcept>

namespace sinew {

namespace {

bool sign_change(double a, double b) { return (a > 0 && b < 0) || (a < 0 && b > 0); }

// The arclength problem in scaled variables u = (x / D, (lambda - a) / L), L = b - a, so that
// moving towards b is moving towards u_lambda = 1 whatever the units of x and lambda.
struct ScaledArc {
  const ParametricSystem& sys;
  Eigen::VectorXd D;
  double a, L;
  NonlinearOptions solver;

  int n() const { return sys.n; }
  Eigen::VectorXd x(const Eigen::VectorXd& u) const { return D.cwiseProduct(u.head(n())); }
  double lambda(const Eigen::VectorXd& u) const { return a + L * u[n()]; }
  Eigen::VectorXd u(const Eigen::VectorXd& x, double lambda) const {
    Eigen::VectorXd r(n() + 1);
    r.head(n()) = x.cwiseQuotient(D);
    r[n()] = (lambda - a) / L;
    return r;
  }
  // G_u = [G_x D, G_lambda L], n x (n+1)
  Eigen::MatrixXd Gu(const Eigen::VectorXd& u) const {
    Eigen::MatrixXd Gx(n(), n());
    Eigen::VectorXd Gl(n());
    sys.jacobian(x(u), lambda(u), Gx);
    sys.dlambda(x(u), lambda(u), Gl);
    Eigen::MatrixXd M(n(), n() + 1);
    M.leftCols(n()) = Gx * D.asDiagonal();
    M.col(n()) = L * Gl;
    return M;
  }
  Eigen::MatrixXd bordered(const Eigen::VectorXd& u, const Eigen::VectorXd& t) const {
    Eigen::MatrixXd E(n() + 1, n() + 1);
    E.topRows(n()) = Gu(u);
    E.row(n()) = t.transpose();
    return E;
  }
  // Unit tangent at u oriented like t_ref: [[G_u], [t_ref^T]] t = e_{n+1}.
  Eigen::VectorXd tangent(const Eigen::VectorXd& u, const Eigen::VectorXd& t_ref) const {
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n() + 1);
    e[n()] = 1;
    Eigen::VectorXd t = bordered(u, t_ref).colPivHouseholderQr().solve(e);
    return t / t.norm();
  }
  // Unit tangent with no reference: the null vector of G_u, lambda increasing.
  Eigen::VectorXd first_tangent(const Eigen::VectorXd& u) const {
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(Gu(u), Eigen::ComputeFullV);
    Eigen::VectorXd t = svd.matrixV().col(n());
    return t[n()] < 0 ? Eigen::VectorXd(-t) : t;
  }
  double det(const Eigen::VectorXd& u, const Eigen::VectorXd& t) const {
    return bordered(u, t).determinant();
  }
  // G(u) = 0 on the hyperplane t . (u - u_pred) = 0.
  NonlinearResult correct(const Eigen::VectorXd& u_pred, const Eigen::VectorXd& t) const {
    NonlinearSystem s;
    s.n = n() + 1;
    s.residual = [&](const Eigen::VectorXd& u, Eigen::VectorXd& F) {
      Eigen::VectorXd G(n());
      sys.residual(x(u), lambda(u), G);
      F.resize(n() + 1);
      F.head(n()) = G;
      F[n()] = t.dot(u - u_pred);
    };
    s.jacobian = [&](const Eigen::VectorXd& u, Eigen::MatrixXd& J) { J = bordered(u, t); };
    return solve_nonlinear(s, u_pred, solver);
  }
};

NonlinearResult solve_at(const ParametricSystem& sys, const Eigen::VectorXd& guess, double lambda,
                         const NonlinearOptions& opt) {
  NonlinearSystem s;
  s.n = sys.n;
  s.residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F) { sys.residual(x, lambda, F); };
  s.jacobian = [&](const Eigen::VectorXd& x, Eigen::MatrixXd& J) { sys.jacobian(x, lambda, J); };
  return solve_nonlinear(s, guess, opt);
}

// Bisects the step from u along t (length ds) for the sign change of test(u_h, t_h); the
// test's value at h = 0 is f0. Returns the located point in u.
template <class Test>
Eigen::VectorXd locate(const ScaledArc& arc, const Eigen::VectorXd& u, const Eigen::VectorXd& t,
                       double ds, double f0, const Test& test, Eigen::VectorXd u_hi) {
  double lo = 0, hi = ds;
  Eigen::VectorXd u_best = u_hi;
  for (int i = 0; i < 60 && hi - lo > 1e-13 * ds; ++i) {
    const double mid = 0.5 * (lo + hi);
    NonlinearResult s = arc.correct(u + mid * t, t);
    if (!s.converged) break;
    const Eigen::VectorXd tm = arc.tangent(s.x, t);
    u_best = s.x;
    (sign_change(f0, test(s.x, tm)) ? hi : lo) = mid;
  }
  return u_best;
}

}  // namespace

Curve sweep_natural(const Corrector& correct, const Eigen::VectorXd& x0, double a, double b,
                    int steps, const ContinuationOptions& opt, const ProgressFn& progress) {
  if (steps < 1) throw std::invalid_argument("sweep: steps must be >= 1");
  Curve c;
  NonlinearResult s = correct(x0, a);
  if (!s.converged) {
    c.message = "no solution at the start value " + format_number(a) + ": " + s.message;
    return c;
  }
  c.points.push_back({s.x, a, s, 0});
  if (progress && !progress(0, a)) {
    c.message = "cancelled";
    return c;
  }
  Eigen::VectorXd xc = s.x, xp;
  double lc = a, lp = a;
  bool have_prev = false;
  for (int i = 1; i <= steps; ++i) {
    const double target = i == steps ? b : a + (b - a) * i / steps;
    double h = target - lc;
    int halvings = 0;
    while (lc != target) {
      const double lt = std::abs(target - lc) <= std::abs(h) * (1 + 1e-12) ? target : lc + h;
      // secant predictor through the last two solutions
      const Eigen::VectorXd guess = have_prev ? Eigen::VectorXd(xc + (xc - xp) * ((lt - lc) / (lc - lp)))
                                              : xc;
      s = correct(guess, lt);
      if (s.converged) {
        xp = xc, lp = lc, xc = s.x, lc = lt, have_prev = true;
      } else if (++halvings > opt.max_halvings) {
        c.message = "stopped at " + format_number(lc) + ": no solution at " + format_number(lt) +
                    " after " + std::to_string(opt.max_halvings) +
                    " step halvings (a limit point may lie in between; trace_arclength can "
                    "pass it): " + s.message;
        return c;
      } else {
        h *= 0.5;
      }
    }
    c.points.push_back({xc, target, s, 0});
    if (progress && !progress(i, target)) {
      c.message = "cancelled";
      return c;
    }
  }
  c.completed = true;
  c.message = "reached " + format_number(b) + " in " + std::to_string(steps) + " steps";
  return c;
}

Curve sweep_natural(const ParametricSystem& sys, const Eigen::VectorXd& x0, double a, double b,
                    int steps, const ContinuationOptions& opt, const ProgressFn& progress) {
  Corrector correct = [&](const Eigen::VectorXd& guess, double lambda) {
    return solve_at(sys, guess, lambda, opt.solver);
  };
  return sweep_natural(correct, x0, a, b, steps, opt, progress);
}

Curve trace_arclength(const ParametricSystem& sys, const Eigen::VectorXd& x0, double a, double b,
                      const ContinuationOptions& opt, const ProgressFn& progress) {
  if (a == b) throw std::invalid_argument("arclength continuation: a and b must differ");
  const int n = sys.n;
  Eigen::VectorXd D = opt.x_scale.size() == n ? opt.x_scale : Eigen::VectorXd::Ones(n);
  ScaledArc arc{sys, D, a, b - a, opt.solver};
  Curve c;

  NonlinearResult s = solve_at(sys, x0, a, opt.solver);
  if (!s.converged) {
    c.message = "no solution at the start value " + format_number(a) + ": " + s.message;
    return c;
  }
  Eigen::VectorXd u = arc.u(s.x, a), t = arc.first_tangent(u);
  double det = arc.det(u, t);
  c.points.push_back({s.x, a, s, t[n]});
  if (progress && !progress(0, a)) {
    c.message = "cancelled";
    return c;
  }

  double ds = opt.ds;
  while (true) {
    if (static_cast<int>(c.points.size()) >= opt.max_points) {
      c.message = "stopped after " + std::to_string(opt.max_points) + " points at " +
                  format_number(arc.lambda(u));
      return c;
    }
    NonlinearResult cs = arc.correct(u + ds * t, t);
    Eigen::VectorXd t_new;
    // a sharp turn of the tangent means the corrector may have jumped to another branch
    if (cs.converged) t_new = arc.tangent(cs.x, t);
    if (!cs.converged || (t_new.dot(t) < 0.5 && ds > 2 * opt.ds_min)) {
      ds *= 0.5;
      if (ds < opt.ds_min) {
        c.message = "step size fell below ds_min = " + format_number(opt.ds_min) + " at " +
                    format_number(arc.lambda(u)) + ": " + cs.message;
        return c;
      }
      continue;
    }
    // a copy, never a reference: cs.x is overwritten with x (size n, not n + 1) below
    const Eigen::VectorXd u_new = cs.x;
    const double det_new = arc.det(u_new, t_new);
    const int k = static_cast<int>(c.points.size()) - 1;
    if (sign_change(t[n], t_new[n])) {
      auto test = [&](const Eigen::VectorXd&, const Eigen::VectorXd& tm) { return tm[n]; };
      Eigen::VectorXd ue = locate(arc, u, t, ds, t[n], test, u_new);
      c.limit_points.push_back({arc.lambda(ue), arc.x(ue), k});
    }
    if (sign_change(det, det_new)) {
      auto test = [&](const Eigen::VectorXd& um, const Eigen::VectorXd& tm) {
        return arc.det(um, tm);
      };
      Eigen::VectorXd ue = locate(arc, u, t, ds, det, test, u_new);
      c.branch_points.push_back({arc.lambda(ue), arc.x(ue), k});
    }
    cs.x = arc.x(u_new);
    c.points.push_back({cs.x, arc.lambda(u_new), cs, t_new[n]});

    if (u_new[n] >= 1) {
      // land on b: natural solve from the interpolation between the last two points
      const double theta = (1 - u[n]) / (u_new[n] - u[n]);
      const Eigen::VectorXd guess = arc.x(u + theta * (u_new - u));
      NonlinearResult sb = solve_at(sys, guess, b, opt.solver);
      if (sb.converged) c.points.back() = {sb.x, b, sb, t_new[n]};
      c.completed = true;
      c.message = "reached " + format_number(c.points.back().lambda) + " with " +
                  std::to_string(c.limit_points.size()) + " limit point(s) and " +
                  std::to_string(c.branch_points.size()) + " branch point(s)";
      if (progress) progress(k + 1, c.points.back().lambda);
      return c;
    }
    if (progress && !progress(k + 1, c.points.back().lambda)) {
      c.message = "cancelled";
      return c;
    }
    if (u_new[n] < 0) {
      c.message = "the curve turned back past the start value " + format_number(a) + " after " +
                  std::to_string(c.limit_points.size()) + " limit point(s)";
      return c;
    }
    if (cs.iterations <= 4) ds = std::min(1.5 * ds, opt.ds_max);
    u = u_new;
    t = t_new;
    det = det_new;
  }
}

// ---- on the static equilibrium ---------------------------------------------------------

SweepQuantity SweepQuantity::parameter(const StaticModel& model, const std::string& name) {
  const int j = model.param(name);
  for (int c : model.inextensible_cables())
    if (model.cable_param(c) == j)
      throw std::invalid_argument("parameter '" + name + "' is the tension of inextensible cable '" +
                                  model.info().cable_names[c] +
                                  "', an unknown of the equilibrium: sweep its length instead");
  return {Kind::Parameter, j, name};
}

SweepQuantity SweepQuantity::cable_length(const StaticModel& model, const std::string& cable) {
  const int c = model.cable(cable);
  if (!model.info().inextensible[c])
    throw std::invalid_argument("cable '" + cable +
                                "' is elastic: sweep its rest-length parameter instead");
  return {Kind::CableLength, c, "length of cable '" + cable + "'"};
}

namespace {

// Position of the swept cable among the inextensible cables (the target_lengths slot).
int length_slot(const StaticModel& model, const SweepQuantity& qty) {
  const auto& inext = model.inextensible_cables();
  for (size_t i = 0; i < inext.size(); ++i)
    if (inext[i] == qty.index) return static_cast<int>(i);
  return -1;
}

void set_quantity(Eigen::VectorXd& p, Eigen::VectorXd& lengths, const SweepQuantity& qty,
                  int slot, double value) {
  if (qty.kind == SweepQuantity::Kind::Parameter)
    p[qty.index] = value;
  else
    lengths[slot] = value;
}

Eigen::VectorXd unknowns(const StaticModel& model, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& p) {
  const auto& inext = model.inextensible_cables();
  Eigen::VectorXd x(model.nq() + static_cast<int>(inext.size()));
  x.head(model.nq()) = q;
  for (size_t i = 0; i < inext.size(); ++i)
    x[model.nq() + static_cast<int>(i)] = p[model.cable_param(inext[i])];
  return x;
}

void add_stability(SweepPoint& pt, const StaticModel& model, const SweepOptions& opt) {
  if (!opt.stability || !pt.equilibrium.converged) return;
  const Eigen::MatrixXd H = equilibrium_stiffness(model, pt.equilibrium.q, pt.equilibrium.p);
  pt.stability =
      opt.ranges ? analyse_stability_on_stops(H, held_coordinates(*opt.ranges,
                                                                  pt.equilibrium.active_bounds),
                                              opt.ranges->names, opt.stability_options)
                 : analyse_stability(H, opt.stability_options);
}

}  // namespace

SweepResult sweep_equilibrium(const StaticModel& model, const EquilibriumInput& base,
                              const SweepQuantity& qty, double a, double b, int steps,
                              const SweepOptions& opt, const ProgressFn& progress) {
  const int n = model.nq(), slot = length_slot(model, qty);
  const int ni = static_cast<int>(model.inextensible_cables().size());
  SweepResult out;
  out.quantity = qty.name;
  EquilibriumResult last;
  Corrector correct = [&](const Eigen::VectorXd& guess, double value) {
    EquilibriumInput in = base;
    set_quantity(in.p, in.target_lengths, qty, slot, value);
    in.q0 = guess.head(n);
    in.F0 = guess.tail(ni);
    last = opt.ranges ? solve_bounded_equilibrium(model, in, *opt.ranges, opt.equilibrium)
                      : solve_equilibrium(model, in, opt.equilibrium);
    NonlinearResult r;
    r.x = unknowns(model, last.q, last.p);
    r.converged = last.converged;
    r.residual_norm = last.residual;
    r.iterations = last.iterations;
    r.message = last.message;
    return r;
  };
  // sweep_natural reports each point right after the solve that produced it
  ProgressFn record = [&](int point, double value) {
    out.points.push_back({value, last, std::nullopt});
    add_stability(out.points.back(), model, opt);
    return !progress || progress(point, value);
  };
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(n + ni);
  x0.head(n) = base.q0;
  if (base.F0.size() == ni) x0.tail(ni) = base.F0;
  Curve c = sweep_natural(correct, x0, a, b, steps, opt.continuation, record);
  out.completed = c.completed;
  out.message = c.message;
  return out;
}

SweepResult trace_equilibrium(const StaticModel& model, const EquilibriumInput& base,
                              const SweepQuantity& qty, double a, double b,
                              const SweepOptions& opt, const ProgressFn& progress) {
  if (opt.ranges)
    throw std::invalid_argument(
        "trace_equilibrium: the arclength trace cannot hold joint ranges as bounds; use the "
        "natural sweep (sweep_equilibrium) with SweepOptions::ranges");
  const int n = model.nq(), slot = length_slot(model, qty);
  const int ni = static_cast<int>(model.inextensible_cables().size());
  EquilibriumEquations eq(model, base.p, base.target_lengths, true);
  auto at = [&](double value) { set_quantity(eq.p, eq.target_lengths, qty, slot, value); };
  ParametricSystem sys;
  sys.n = eq.size();
  sys.residual = [&](const Eigen::VectorXd& x, double v, Eigen::VectorXd& G) {
    at(v);
    eq.residual(x, G);
  };
  sys.jacobian = [&](const Eigen::VectorXd& x, double v, Eigen::MatrixXd& J) {
    at(v);
    eq.jacobian(x, J);
  };
  sys.dlambda = [&](const Eigen::VectorXd& x, double v, Eigen::VectorXd& Gl) {
    at(v);
    Gl = Eigen::VectorXd::Zero(sys.n);
    if (qty.kind == SweepQuantity::Kind::CableLength) {
      Gl[n + slot] = -1;
      return;
    }
    const Eigen::VectorXd q = x.head(n), pf = eq.p_at(x);
    Gl.head(n) = model.static_residual_dp(q, pf).col(qty.index);
    const Eigen::VectorXd dl = model.cable_lengths_dparam(q, pf, qty.index);
    for (int i = 0; i < ni; ++i) Gl[n + i] = dl[model.inextensible_cables()[i]];
  };

  SweepResult out;
  out.quantity = qty.name;
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(sys.n);
  x0.head(n) = base.q0;
  if (base.F0.size() == ni) x0.tail(ni) = base.F0;
  ContinuationOptions copt = opt.continuation;
  if (copt.x_scale.size() != sys.n) {
    // forces in N next to angles in rad: scale each force by its size at the start
    at(a);
    NonlinearResult s0 = solve_nonlinear(eq.system(), x0, copt.solver);
    copt.x_scale = Eigen::VectorXd::Ones(sys.n);
    for (int i = 0; i < ni; ++i) copt.x_scale[n + i] = std::max(1.0, std::abs(s0.x[n + i]));
  }
  Curve c = trace_arclength(sys, x0, a, b, copt, progress);

  const StaticModelInfo& info = model.info();
  for (const CurvePoint& cp : c.points) {
    at(cp.lambda);
    NonlinearResult s = cp.solve;
    s.x = cp.x;
    SweepPoint pt{cp.lambda, describe_equilibrium(eq, s), std::nullopt};
    EquilibriumResult& r = pt.equilibrium;
    r.message = "static equilibrium: " + r.message;
    for (int i = 0; i < model.ncables(); ++i)
      if (!info.inextensible[i] && info.tension_only[i] && r.tensions[i].tension < 0) {
        r.valid = false;
        r.warnings.push_back("cable '" + info.cable_names[i] + "' pushes (" +
                             format_number(r.tensions[i].tension) +
                             " N): this branch holds its cable set fixed");
      }
    add_stability(pt, model, opt);
    out.points.push_back(std::move(pt));
  }
  out.limit_points = c.limit_points;
  out.branch_points = c.branch_points;
  out.completed = c.completed;
  out.message = c.message;
  return out;
}

}  // namespace sinew
