// The Lagrangian route to the dynamics, and the momentum of the model (conventions:
// docs/dynamics.md). M, G, h, T and C come from the recursive derivation
// (recursive_dynamics.h) by default; DynamicsFormulation::Lagrangian gives the route below
// instead, which is also what the NLP derivatives and the prescribed coordinates
// differentiate (the kernel table, kernel_table.cpp, picks).
// The Lagrangian route is GiNaC's diff of the kinematics; nothing is typed in:
//   - M from body Jacobians, M = sum_b m_b Jv_b^T Jv_b + Jw_b^T I_b Jw_b (Jv: world CoM
//     velocity, Jw: angular velocity in the body frame, I_b about the CoM in that frame),
//     upper triangle mirrored so it is exactly symmetric;
//   - T from the body velocities v_b = Jv_b qd, w_b = Jw_b qd (not from M, so that
//     T = 1/2 qd^T M qd is a test and not a tautology);
//   - h = d/dt(dT/dqd) - dT/dq + dU/dq from T and U, without qdd;
//   - C from the Christoffel symbols of M, an independent route to h = C qd + G + dU_e/dq.
// Nothing is expanded: the products keep the relative-frame structure for CSE.
#include "compiler/model/derive_context.h"
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"
#include "compiler/model/rotation.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

bool zero_matrix(const matrix& a) {
  for (unsigned r = 0; r < a.rows(); ++r)
    for (unsigned c = 0; c < a.cols(); ++c)
      if (!a(r, c).is_zero()) return false;
  return true;
}

}  // namespace

std::vector<BodyMotion> body_motions(const SymbolicModel& m) {
  std::vector<BodyMotion> out;
  for (size_t b = 1; b < m.mech->bodies.size(); ++b) {
    BodyMotion bm;
    bm.id = b;
    bm.mass = m.body_inertia[b].mass;
    bm.inertia = m.body_inertia[b].inertia;
    if (bm.mass.is_zero() && zero_matrix(bm.inertia)) continue;
    bm.jv = jacobian(m.body_com[b], m.q);
    bm.jw = m.omega_jacobian[b];
    bm.v = times_qd(bm.jv, m);
    bm.w = times_qd(bm.jw, m);
    out.push_back(std::move(bm));
  }
  return out;
}

namespace {

// a^T I b for columns i of a and j of b
ex quadratic(const matrix& a, unsigned i, const matrix& inertia, const matrix& b, unsigned j) {
  ex s = 0;
  for (unsigned r = 0; r < inertia.rows(); ++r) {
    if (a(r, i).is_zero()) continue;
    ex t = 0;
    for (unsigned c = 0; c < inertia.cols(); ++c) t += inertia(r, c) * b(c, j);
    s += a(r, i) * t;
  }
  return s;
}

matrix mass_matrix(const SymbolicModel& m, const std::vector<BodyMotion>& bodies) {
  const unsigned n = static_cast<unsigned>(m.q.size());
  matrix mm(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = i; j < n; ++j) {
      ex s = 0;
      for (const BodyMotion& b : bodies) {
        ex lin = 0;
        for (unsigned r = 0; r < b.jv.rows(); ++r) lin += b.jv(r, i) * b.jv(r, j);
        if (!lin.is_zero()) s += b.mass * lin;
        s += quadratic(b.jw, i, b.inertia, b.jw, j);
      }
      mm(i, j) = mm(j, i) = s;
    }
  return mm;
}

ex kinetic_energy(const std::vector<BodyMotion>& bodies) {
  ex t = 0;
  for (const BodyMotion& b : bodies) {
    t += b.mass * dot(b.v, b.v) / 2;
    const Vec iw = mul(b.inertia, b.w);
    t += dot(b.w, iw) / 2;
  }
  return t;
}

}  // namespace

// C_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k
matrix christoffel_coriolis(const SymbolicModel& m, const matrix& mm) {
  const size_t n = m.q.size();
  std::vector<matrix> dm(n, matrix(n, n));  // dm[k](i, j) = dM_ij/dq_k
  for (size_t k = 0; k < n; ++k)
    for (unsigned i = 0; i < n; ++i)
      for (unsigned j = i; j < n; ++j) dm[k](i, j) = dm[k](j, i) = differentiate(mm(i, j), m.q[k]);
  matrix c(n, n);
  for (unsigned i = 0; i < n; ++i)
    for (unsigned j = 0; j < n; ++j) {
      ex s = 0;
      for (unsigned k = 0; k < n; ++k) {
        const ex gamma = dm[k](i, j) + dm[j](i, k) - dm[i](j, k);
        if (!gamma.is_zero()) s += gamma * m.qd[k] / 2;
      }
      c(i, j) = s;
    }
  return c;
}

namespace {

// angular momentum about the world origin: planar z (1), spatial world vector (3)
std::vector<ex> angular_momentum(const SymbolicModel& m, const std::vector<BodyMotion>& bodies) {
  const bool planar = m.mech->dim == 2;
  std::vector<ex> l(planar ? 1 : 3, ex(0));
  for (const BodyMotion& bm : bodies) {
    const Vec& r = m.body_com[bm.id];
    const Vec iw = mul(bm.inertia, bm.w);  // body frame
    if (planar) {
      l[0] += bm.mass * cross(r, bm.v) + iw[0];
    } else {
      const Vec rv = cross3(r, bm.v), spin = mul(m.body_rotation[bm.id], iw);
      for (size_t i = 0; i < 3; ++i) l[i] += bm.mass * rv[i] + spin[i];
    }
  }
  return l;
}

}  // namespace

Lagrangian lagrangian_dynamics(const SymbolicModel& m, const std::vector<BodyMotion>& bodies) {
  Lagrangian out;
  out.kinetic_energy = kinetic_energy(bodies);
  out.mass_matrix = mass_matrix(m, bodies);
  // h_i = d/dt(dT/dqd_i) - dT/dq_i + dU/dq_i (U: gravity, springs, elastic cables)
  out.bias.resize(m.q.size());
  for (size_t i = 0; i < m.q.size(); ++i)
    out.bias[i] = time_derivative(differentiate(out.kinetic_energy, m.qd[i]), m) -
                  differentiate(out.kinetic_energy, m.q[i]) +
                  differentiate(m.potential, m.q[i]);
  return out;
}

Momentum momentum(const SymbolicModel& m, const std::vector<BodyMotion>& bodies,
                  const matrix& com_jacobian) {
  Momentum out;
  out.com_velocity = times_qd(com_jacobian, m);
  out.angular_momentum = angular_momentum(m, bodies);
  // about the CoM: L_G = L_O - M c x cdot
  out.centroidal_angular_momentum = out.angular_momentum;
  std::vector<ex>& l_com = out.centroidal_angular_momentum;
  if (m.mech->dim == 2) {
    l_com[0] -= m.total_mass * cross(m.com, out.com_velocity);
  } else {
    const Vec cc = cross3(m.com, out.com_velocity);
    for (size_t i = 0; i < 3; ++i) l_com[i] -= m.total_mass * cc[i];
  }
  return out;
}

}  // namespace sinew
