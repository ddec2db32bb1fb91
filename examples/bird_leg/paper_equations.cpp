#include "examples/bird_leg/paper_equations.h"

#include <cmath>

#include "runtime/solvers/nonlinear.h"

namespace sinew::bird_leg::paper {

double l4(double q4, bool printed_eq6) {
  const double la = std::sqrt(l_c * l_c + L_at * L_at + l_at * l_at -
                              2 * l_c * l_at * std::cos(q4) - 2 * l_c * L_at * std::sin(q4));
  const double U = l_c - l_at * std::cos(q4) - L_at * std::sin(q4);
  const double V = -l_at * std::sin(q4) + L_at * std::cos(q4);
  const double a4 = (printed_eq6 ? std::atan(U / V) : std::atan(V / U)) - std::acos(r_g / la);
  return std::sqrt(la * la - r_g * r_g) + r_g * a4;
}

double dl4_eq14(double q4) {
  const double c = std::cos(q4), s = std::sin(q4);
  const double la = std::sqrt(l_c * l_c + L_at * L_at + l_at * l_at - 2 * l_c * l_at * c -
                              2 * l_c * L_at * s);                        // eq 5
  const double dla = (2 * l_c * l_at * s - 2 * l_c * L_at * c) / (2 * la);  // eq 16
  const double U = l_c - l_at * c - L_at * s, V = -l_at * s + L_at * c;  // eq 15
  const double dU = l_at * s - L_at * c, dV = -l_at * c - L_at * s;      // eq 17
  const double da4 = (dV * U - dU * V) / (U * U + V * V) -
                     r_g / (la * std::sqrt(la * la - r_g * r_g)) * dla;  // eq 17
  return la / std::sqrt(la * la - r_g * r_g) * dla + r_g * da4;         // eq 14
}

static double variable_length_rd(const Eigen::Vector4d& q, double rd, bool printed_eq6) {
  return rd * q[0] - r_c * q[1] + r_g * q[2] + l4(q[3], printed_eq6);
}

double variable_length(const Eigen::Vector4d& q, bool printed_eq6) {
  return variable_length_rd(q, r_d, printed_eq6);
}

// eq 2 (m g = 1)
static double y_com(const Eigen::Vector4d& q, double rd) {
  const double t1 = q[0], t2 = t1 + q[1], t3 = t2 + q[2], t4 = t3 + q[3];
  return rd + l_p * std::cos(t1) + l_j * std::cos(t2) + l_c * std::cos(t3) +
         (l_CoM - l_at) * std::cos(t4) + (L_CoM - L_at) * std::sin(t4);
}

Equilibrium solve_eq18(double length, const Eigen::Vector4d& q0, double F0, double finger_radius,
                       bool printed_eq6, Derivative derivative) {
  const double h = 1e-7;
  auto grad = [&](auto f, const Eigen::Vector4d& q) {
    Eigen::Vector4d g;
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector4d a = q, b = q;
      a[i] += h;
      b[i] -= h;
      g[i] = (f(a) - f(b)) / (2 * h);
    }
    return g;
  };
  auto y = [&](const Eigen::Vector4d& q) { return y_com(q, finger_radius); };
  auto l = [&](const Eigen::Vector4d& q) {
    return variable_length_rd(q, finger_radius, printed_eq6);
  };
  NonlinearSystem sys;
  sys.n = 5;
  sys.residual = [&](const Eigen::VectorXd& x, Eigen::VectorXd& F) {
    const Eigen::Vector4d q = x.head<4>();
    Eigen::Vector4d dl = grad(l, q);
    if (derivative == Derivative::printed_eq14_17) dl[3] = dl4_eq14(q[3]);
    F.head<4>() = grad(y, q) + x[4] * dl;
    F[4] = l(q) - length;
  };
  sys.jacobian = [&](const Eigen::VectorXd& x, Eigen::MatrixXd& J) {
    Eigen::VectorXd Fa(5), Fb(5);
    for (int j = 0; j < 5; ++j) {
      Eigen::VectorXd a = x, b = x;
      a[j] += 1e-6;
      b[j] -= 1e-6;
      sys.residual(a, Fa);
      sys.residual(b, Fb);
      J.col(j) = (Fa - Fb) / 2e-6;
    }
  };
  Eigen::VectorXd x0(5);
  x0 << q0, F0;
  NonlinearOptions opt;
  opt.tol = 1e-9;  // central differences of central differences: ~1e-9 is their floor
  const NonlinearResult res = solve_nonlinear(sys, x0, opt);
  return {res.x.head<4>(), res.x[4], res.converged};
}

}  // namespace sinew::bird_leg::paper
