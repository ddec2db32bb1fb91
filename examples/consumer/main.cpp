// The consumer's program: evaluates the generated kernels of my_leg.yaml directly and through
// the runtime's model interface, checks them (the gradient against central differences of the
// potential, M symmetric positive definite) and finds an equilibrium of the leg, a critical
// point of the potential (potential_gradient = 0), with the runtime's nonlinear solver. Exit
// status 1 when a check fails.
#include <cmath>
#include <cstdio>

#include "my_leg.h"
#include "runtime/kernel_model.h"
#include "runtime/solvers/nonlinear.h"

int main() {
  const sinew::FunctionTableModel model(my_leg_model_info(), "generated (linked)");
  const std::vector<double>& p = model.p_defaults();
  const double q[2] = {0.3, -0.6};

  // a kernel called directly, by its C name
  double U = 0, grad[2], M[4];
  my_leg_potential(q, nullptr, p.data(), &U);
  my_leg_potential_gradient(q, nullptr, p.data(), grad);
  // and through the runtime, by its name
  model.eval(model.require("mass_matrix"), q, nullptr, p.data(), M);
  std::printf("model %s: %d coordinates, %d kernels\n", model.name().c_str(), model.nq(),
              model.nkernels());
  std::printf("U = %.12g J, dU/dq = (%.12g, %.12g)\n", U, grad[0], grad[1]);
  std::printf("M = [[%.12g, %.12g], [%.12g, %.12g]]\n", M[0], M[1], M[2], M[3]);

  bool ok = true;
  for (int i = 0; i < 2; ++i) {  // the gradient against central differences
    const double h = 1e-6;
    double qp[2] = {q[0], q[1]}, qm[2] = {q[0], q[1]}, Up = 0, Um = 0;
    qp[i] += h;
    qm[i] -= h;
    my_leg_potential(qp, nullptr, p.data(), &Up);
    my_leg_potential(qm, nullptr, p.data(), &Um);
    if (std::fabs((Up - Um) / (2 * h) - grad[i]) > 1e-6 * (1 + std::fabs(grad[i]))) ok = false;
  }
  if (M[1] != M[2] || M[0] <= 0 || M[0] * M[3] - M[1] * M[2] <= 0) ok = false;

  // an equilibrium: dU/dq = 0, with the Hessian as Jacobian
  sinew::NonlinearSystem rest;
  rest.n = 2;
  rest.residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F) {
    model.eval(model.require("potential_gradient"), x.data(), nullptr, p.data(), F.data());
  };
  rest.jacobian = [&](const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
    double H[4];
    model.eval(model.require("potential_hessian"), x.data(), nullptr, p.data(), H);
    J = Eigen::Map<const Eigen::Matrix<double, 2, 2, Eigen::RowMajor>>(H);
  };
  const sinew::NonlinearResult r = sinew::solve_nonlinear(rest, Eigen::Vector2d(q[0], q[1]));
  std::printf("equilibrium: q = (%.9f, %.9f) rad, %s\n", r.x[0], r.x[1], r.message.c_str());
  ok = ok && r.converged;
  std::printf("%s\n", ok ? "checks passed" : "CHECK FAILED");
  return ok ? 0 : 1;
}
