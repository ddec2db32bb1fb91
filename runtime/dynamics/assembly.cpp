#include "runtime/dynamics/assembly.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/dynamics/kkt.h"

namespace sinew {

namespace {

// Phi rows: the loops, then the height of each contact on the ground, then dim rows per
// pinned contact (its position minus the target); with their names.
struct Closure {
  const DynamicModel& model;
  const Eigen::VectorXd& p;
  const ContactSet& ground;
  const std::vector<PinnedContact>& pinned;

  int rows() const {
    return model.nloop_rows() + static_cast<int>(ground.active.size()) +
           model.contact_dim() * static_cast<int>(pinned.size());
  }
  Eigen::VectorXd residual(const Eigen::VectorXd& q) const {
    const int m = model.nloop_rows(), dim = model.contact_dim(),
              ng = static_cast<int>(ground.active.size());
    Eigen::VectorXd F(rows());
    F.head(m) = model.constraints(q, p);
    if (ng > 0 || !pinned.empty()) {
      const Eigen::MatrixXd pos = model.contact_positions(q, p);
      for (int i = 0; i < ng; ++i) F[m + i] = pos(ground.active[i], dim - 1);
      for (size_t i = 0; i < pinned.size(); ++i)
        F.segment(m + ng + dim * static_cast<int>(i), dim) =
            pos.row(pinned[i].contact).transpose() - pinned[i].at;
    }
    return F;
  }
  Eigen::MatrixXd jacobian(const Eigen::VectorXd& q) const {
    const int m = model.nloop_rows(), dim = model.contact_dim(),
              ng = static_cast<int>(ground.active.size());
    Eigen::MatrixXd J(rows(), model.nq());
    J.topRows(m) = model.constraint_jacobian(q, p);
    if (ng > 0 || !pinned.empty()) {
      const Eigen::MatrixXd Jc = model.contact_jacobian(q, p);
      for (int i = 0; i < ng; ++i) J.row(m + i) = Jc.row(dim * ground.active[i] + dim - 1);
      for (size_t i = 0; i < pinned.size(); ++i)
        J.middleRows(m + ng + dim * static_cast<int>(i), dim) =
            Jc.middleRows(dim * pinned[i].contact, dim);
    }
    return J;
  }
  std::string row_name(int i) const {
    const int m = model.nloop_rows(), ng = static_cast<int>(ground.active.size()),
              dim = model.contact_dim();
    if (i < m) return model.constraint_name(i);
    if (i < m + ng) return "height of '" + model.contact_name(ground.active[i - m]) + "'";
    const int k = (i - m - ng) / dim, axis = (i - m - ng) % dim;
    return std::string(1, "xyz"[axis]) + " of pinned '" +
           model.contact_name(pinned[k].contact) + "'";
  }
};

}  // namespace

AssemblyResult assemble(const DynamicModel& model, const Eigen::VectorXd& q0,
                        const Eigen::VectorXd& p, const std::vector<int>& independent,
                        const ContactSet& on_ground, const AssemblyOptions& options) {
  return assemble(model, q0, p, independent, on_ground, {}, options);
}

AssemblyResult assemble(const DynamicModel& model, const Eigen::VectorXd& q0,
                        const Eigen::VectorXd& p, const std::vector<int>& independent,
                        const ContactSet& on_ground, const std::vector<PinnedContact>& pinned,
                        const AssemblyOptions& options) {
  const int n = model.nq();
  model.check(on_ground);
  for (const PinnedContact& pc : pinned) {
    model.check(ContactSet{{pc.contact}});
    if (pc.at.size() != model.contact_dim())
      throw std::invalid_argument("assemble: pinned contact '" + model.contact_name(pc.contact) +
                                  "' has a target of " + std::to_string(pc.at.size()) +
                                  " coordinates, contact_dim = " +
                                  std::to_string(model.contact_dim()));
  }
  std::vector<int> dep;
  for (int i = 0; i < n; ++i)
    if (std::find(independent.begin(), independent.end(), i) == independent.end())
      dep.push_back(i);
  for (int i : independent)
    if (i < 0 || i >= n)
      throw std::invalid_argument("assemble: independent coordinate " + std::to_string(i) +
                                  " out of range (nq = " + std::to_string(n) + ")");
  const Closure cl{model, p, on_ground, pinned};
  const int ne = cl.rows();
  const int nd = static_cast<int>(dep.size());
  auto full = [&](const Eigen::VectorXd& x) {
    Eigen::VectorXd q = q0;
    for (int j = 0; j < nd; ++j) q[dep[j]] = x[j];
    return q;
  };
  auto dep_jacobian = [&](const Eigen::VectorXd& q) {
    const Eigen::MatrixXd J = cl.jacobian(q);
    Eigen::MatrixXd Jd(ne, nd);
    for (int j = 0; j < nd; ++j) Jd.col(j) = J.col(dep[j]);
    return Jd;
  };
  Eigen::VectorXd x(nd);
  for (int j = 0; j < nd; ++j) x[j] = q0[dep[j]];

  AssemblyResult r;
  r.equations = ne;
  r.unknowns = nd;
  std::string how;
  if (ne == nd && nd > 0) {
    NonlinearSystem sys;
    sys.n = nd;
    sys.residual = [&](const Eigen::VectorXd& xx, Eigen::VectorXd& F) { F = cl.residual(full(xx)); };
    sys.jacobian = [&](const Eigen::VectorXd& xx, Eigen::MatrixXd& J) { J = dep_jacobian(full(xx)); };
    const NonlinearResult nr = solve_nonlinear(sys, x, options.solver);
    r.iterations = nr.iterations;
    how = nr.method;
    if (nr.converged) x = nr.x;
  }
  // Gauss-Newton for non-square systems, and to find the closest miss of a square one
  if (ne != nd || cl.residual(full(x)).norm() > options.solver.tol) {
    how = "Gauss-Newton";
    Eigen::VectorXd F = cl.residual(full(x));
    for (int it = 0; it < options.solver.max_iterations && F.norm() > options.solver.tol; ++it) {
      ++r.iterations;
      const Eigen::VectorXd dx = solve_least_squares(dep_jacobian(full(x)), -F, 1e-12).x;
      double step = 1;
      bool improved = false;
      for (int h = 0; h < 30 && !improved; ++h, step *= 0.5) {
        const Eigen::VectorXd F1 = cl.residual(full(x + step * dx));
        if (F1.squaredNorm() < F.squaredNorm()) {
          x += step * dx;
          F = F1;
          improved = true;
        }
      }
      if (!improved) break;  // a least-squares minimum (or stationary point) of |Phi|
    }
  }
  r.q = full(x);
  const Eigen::VectorXd F = cl.residual(r.q);
  r.residual = F.norm();
  r.converged = r.residual <= options.solver.tol;
  if (ne > 0 && nd > 0) {
    r.rank = solve_least_squares(dep_jacobian(r.q), F, options.rank_tol).rank;
  }
  r.singular = r.rank < std::min(ne, nd);
  if (r.converged) {
    r.message = "assembled in " + std::to_string(r.iterations) + " iterations, |Phi| = " +
                format_number(r.residual) + " (" + how + ")";
    if (r.singular)
      r.message += "; but the closure is singular there: dPhi/dq_dependent has rank " +
                   std::to_string(r.rank) + " < " + std::to_string(std::min(ne, nd)) +
                   " (a dead point: the dependent coordinates are not locally unique)";
    else if (ne > nd)
      r.message += "; " + std::to_string(ne - nd) + " redundant closure equations";
  } else {
    int worst = 0;
    F.cwiseAbs().maxCoeff(&worst);
    r.message = "closure unreachable: the closest configuration found leaves |Phi| = " +
                format_number(r.residual) + " (worst row '" + cl.row_name(worst) + "' = " +
                format_number(F[worst]) + ") after " + std::to_string(r.iterations) +
                " iterations" +
                (r.singular ? "; dPhi/dq_dependent is singular there (rank " +
                                  std::to_string(r.rank) + ")"
                            : "");
  }
  return r;
}

}  // namespace sinew
