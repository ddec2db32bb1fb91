// Hand-built KernelSets for the code generation tests (the spec -> KernelSet stage is
// tested on its own). Each call creates fresh GiNaC symbols.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "compiler/model/kernel_set.h"

namespace sinew::testing {

inline GiNaC::matrix column(const std::vector<GiNaC::ex>& v) {
  GiNaC::matrix m(static_cast<unsigned>(v.size()), 1);
  for (unsigned i = 0; i < v.size(); ++i) m(i, 0) = v[i];
  return m;
}

inline GiNaC::matrix row(const std::vector<GiNaC::ex>& v) {
  GiNaC::matrix m(1, static_cast<unsigned>(v.size()));
  for (unsigned i = 0; i < v.size(); ++i) m(0, i) = v[i];
  return m;
}

inline GiNaC::matrix scalar(const GiNaC::ex& e) { return row({e}); }

// Gradient (column) and Hessian of f with respect to xs.
inline GiNaC::matrix gradient(const GiNaC::ex& f, const std::vector<GiNaC::symbol>& xs) {
  std::vector<GiNaC::ex> g;
  for (const auto& x : xs) g.push_back(f.diff(x));
  return column(g);
}

inline GiNaC::matrix hessian(const GiNaC::ex& f, const std::vector<GiNaC::symbol>& xs) {
  GiNaC::matrix h(static_cast<unsigned>(xs.size()), static_cast<unsigned>(xs.size()));
  for (unsigned i = 0; i < xs.size(); ++i)
    for (unsigned j = 0; j < xs.size(); ++j) h(i, j) = f.diff(xs[i]).diff(xs[j]);
  return h;
}

inline Kernel kernel(std::string name, std::string doc, GiNaC::matrix value,
                     std::vector<std::string> rows = {}, std::vector<std::string> cols = {},
                     bool uses_qd = false) {
  Kernel k;
  k.name = std::move(name);
  k.doc = std::move(doc);
  k.value = std::move(value);
  k.row_names = std::move(rows);
  k.col_names = std::move(cols);
  k.uses_qd = uses_qd;
  return k;
}

// Model "m" with one kernel "f" of the given value: coordinates q, parameters p (with their
// defaults), each named after its symbol.
inline KernelSet one_kernel_set(const std::vector<GiNaC::symbol>& q,
                                const std::vector<GiNaC::symbol>& p,
                                std::vector<double> p_defaults, GiNaC::matrix value) {
  KernelSet s;
  s.model = "m";
  for (const GiNaC::symbol& x : q) {
    s.in.q.push_back(x);
    s.in.q_names.push_back(x.get_name());
  }
  for (const GiNaC::symbol& x : p) {
    s.in.p.push_back(x);
    s.in.p_names.push_back(x.get_name());
  }
  s.in.p_defaults = std::move(p_defaults);
  s.kernels.push_back(kernel("f", "test", std::move(value)));
  return s;
}

// Two-link planar pendulum, angles q1 (from straight down) and q2 (relative), point masses
// at the link ends. Potential and its derivatives, positions (sin/cos of q1 and q1 + q2),
// mass matrix, kinetic energy (reads qd) and a kernel with structural zeros and constants.
inline KernelSet pendulum_set() {
  using GiNaC::cos;
  using GiNaC::sin;
  KernelSet ks;
  ks.model = "pendulum2";
  ks.source = "pendulum2.yaml";
  GiNaC::symbol q1("q1"), q2("q2"), qd1("qd1"), qd2("qd2");
  GiNaC::symbol m1("m1"), m2("m2"), l1("l1"), l2("l2"), g("g");
  ks.in.q = {q1, q2};
  ks.in.qd = {qd1, qd2};
  ks.in.p = {m1, m2, l1, l2, g};
  ks.in.q_names = {"q1", "q2"};
  ks.in.q_units = {"rad", "rad"};
  ks.in.p_names = {"m1", "m2", "l1", "l2", "g"};
  ks.in.p_units = {"kg", "kg", "m", "m", "m/s^2"};
  ks.in.p_defaults = {1.0, 0.5, 0.3, 0.25, 9.81};

  GiNaC::ex x1 = l1 * sin(q1), y1 = -l1 * cos(q1);
  GiNaC::ex x2 = x1 + l2 * sin(q1 + q2), y2 = y1 - l2 * cos(q1 + q2);
  GiNaC::ex U = g * (m1 * y1 + m2 * y2);
  // velocities by the chain rule: v = sum_i d(pos)/dq_i * qd_i
  auto vel = [&](const GiNaC::ex& e) { return e.diff(q1) * qd1 + e.diff(q2) * qd2; };
  GiNaC::ex T = GiNaC::numeric(1, 2) * m1 * (GiNaC::pow(vel(x1), 2) + GiNaC::pow(vel(y1), 2)) +
                GiNaC::numeric(1, 2) * m2 * (GiNaC::pow(vel(x2), 2) + GiNaC::pow(vel(y2), 2));
  const std::vector<std::string> qn = {"q1", "q2"};
  ks.kernels.push_back(kernel("potential", "gravitational potential energy U (J)", scalar(U)));
  ks.kernels.push_back(kernel("potential_gradient", "dU/dq (J/rad)", gradient(U, ks.in.q), qn, {}));
  ks.kernels.push_back(
      kernel("potential_hessian", "d2U/dq2 (J/rad^2)", hessian(U, ks.in.q), qn, qn));
  GiNaC::matrix pos(2, 2);
  pos(0, 0) = x1;
  pos(0, 1) = y1;
  pos(1, 0) = x2;
  pos(1, 1) = y2;
  ks.kernels.push_back(
      kernel("positions", "link end positions (m)", pos, {"link1", "link2"}, {"x", "y"}));
  GiNaC::ex Texp = T.expand();
  ks.kernels.push_back(
      kernel("mass_matrix", "M(q) = d2T/dqd2 (kg m^2)", hessian(Texp, ks.in.qd), qn, qn));
  ks.kernels.push_back(kernel("kinetic_energy", "T(q, qd) (J)", scalar(T), {}, {}, true));
  GiNaC::matrix st(2, 2);
  st(0, 0) = 0;
  st(0, 1) = GiNaC::numeric(1, 3);
  st(1, 0) = GiNaC::pow(l1, 2) * g;
  st(1, 1) = 0;
  ks.kernels.push_back(kernel("structure", "zeros, a constant and l1^2 g", st));
  ks.meta = {{"bodies", {"link1", "link2"}}};
  return ks;
}

// A cable from a point on a two-link arm to a pulley of radius r at (ax, ay): tangent
// length sqrt(d^2 - r^2) plus the wrap r * (atan2 + asin); its gradient, Hessian, elastic
// energy, speed (reads qd), and one kernel using every other supported function.
inline KernelSet cable_set() {
  using GiNaC::pow;
  KernelSet ks;
  ks.model = "cable_arm";
  ks.source = "cable_arm.yaml";
  GiNaC::symbol q1("q1"), q2("q2"), qd1("qd1"), qd2("qd2");
  GiNaC::symbol ax("ax"), ay("ay"), r("r"), l1("l1"), l2("l2"), k("k"), l0("l0");
  ks.in.q = {q1, q2};
  ks.in.qd = {qd1, qd2};
  ks.in.p = {ax, ay, r, l1, l2, k, l0};
  ks.in.q_names = {"shoulder", "elbow"};
  ks.in.p_names = {"ax", "ay", "r", "l1", "l2", "k", "l0"};
  ks.in.p_defaults = {-1.0, 0.05, 0.05, 0.5, 0.2, 2000.0, 0.9};
  GiNaC::ex bx = l1 * GiNaC::cos(q1) + l2 * GiNaC::cos(q1 + q2);
  GiNaC::ex by = l1 * GiNaC::sin(q1) + l2 * GiNaC::sin(q1 + q2);
  GiNaC::ex d = GiNaC::sqrt(pow(bx - ax, 2) + pow(by - ay, 2));
  GiNaC::ex L = GiNaC::sqrt(pow(d, 2) - pow(r, 2)) +
                r * (GiNaC::atan2(by - ay, bx - ax) + GiNaC::asin(r / d));
  const std::vector<std::string> qn = {"shoulder", "elbow"};
  ks.kernels.push_back(kernel("cable_length", "cable length (m)", scalar(L), {"cable"}, {}));
  GiNaC::matrix J(1, 2);
  J(0, 0) = L.diff(q1);
  J(0, 1) = L.diff(q2);
  ks.kernels.push_back(kernel("cable_jacobian", "dL/dq (m/rad)", J, {"cable"}, qn));
  ks.kernels.push_back(kernel("cable_hessian", "d2L/dq2 (m/rad^2)", hessian(L, ks.in.q), qn, qn));
  ks.kernels.push_back(
      kernel("elastic_energy", "k/2 (L - l0)^2 (J)", scalar(k / 2 * pow(L - l0, 2))));
  ks.kernels.push_back(
      kernel("cable_speed", "dL/dt (m/s)", scalar(J(0, 0) * qd1 + J(0, 1) * qd2), {}, {}, true));
  std::vector<GiNaC::ex> f = {
      GiNaC::exp(-pow(q1, 2)) * GiNaC::log(2 + pow(q2, 2)),
      GiNaC::tan(q1 / 3) - GiNaC::acos(q2 / 4),
      GiNaC::atan(q1 * q2) + GiNaC::abs(q1 - q2),
      pow(1 + pow(q1, 2), GiNaC::numeric(1, 3)) + pow(2 + GiNaC::sin(q1), q2),
      pow(1 + pow(q2, 2), GiNaC::numeric(-3, 2)) + pow(1 + pow(q1, 2), GiNaC::numeric(5, 2)),
      1 / (2 + q1) + 1 / GiNaC::sqrt(3 + q2) + GiNaC::Pi * q1 + GiNaC::numeric(9.81) * q2 +
          pow(q1 + l1, GiNaC::numeric(2.0)) + pow(q2 + l2, 7),
  };
  ks.kernels.push_back(kernel("functions", "one of every supported function", column(f)));
  ks.meta = {{"cables", {"cable"}}, {"kinds", {"elastic"}}};
  return ks;
}

// sin(q1 + q2) in three kernels: evaluate_all must compute it once.
inline KernelSet shared_sin_set() {
  KernelSet ks;
  ks.model = "shared";
  ks.source = "shared.yaml";
  GiNaC::symbol q1("q1"), q2("q2"), a("a");
  ks.in.q = {q1, q2};
  ks.in.p = {a};
  ks.in.q_names = {"q1", "q2"};
  ks.in.p_names = {"a"};
  ks.in.p_defaults = {2.0};
  GiNaC::ex s = GiNaC::sin(q1 + q2);
  ks.kernels.push_back(kernel("k1", "a sin(q1 + q2)", scalar(a * s)));
  ks.kernels.push_back(kernel("k2", "sin(q1 + q2) + q1", scalar(s + q1)));
  ks.kernels.push_back(
      kernel("k3", "sin(q1 + q2)^2 and q2^2", row({GiNaC::pow(s, 2), GiNaC::pow(q2, 2)})));
  return ks;
}

}  // namespace sinew::testing
