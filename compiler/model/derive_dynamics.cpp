// Dynamics kernels (conventions: docs/dynamics.md). M, G, h, T and C come from the
// recursive derivation (derive_recursive.cpp) by default; DynamicsFormulation::Lagrangian
// gives the route below instead, which is also what the NLP derivatives differentiate.
// The Lagrangian route is GiNaC's diff of the kinematics; nothing is typed in:
//   - M from body Jacobians, M = sum_b m_b Jv_b^T Jv_b + Jw_b^T I_b Jw_b (Jv: world CoM
//     velocity, Jw: angular velocity in the body frame, I_b about the CoM in that frame),
//     upper triangle mirrored so it is exactly symmetric;
//   - T from the body velocities v_b = Jv_b qd, w_b = Jw_b qd (not from M, so that
//     T = 1/2 qd^T M qd is a test and not a tautology);
//   - h = d/dt(dT/dqd) - dT/dq + dU/dq from T and U, without qdd;
//   - C from the Christoffel symbols of M, an independent route to h = C qd + G + dU_e/dq.
// Nothing is expanded: the products keep the relative-frame structure for CSE.
#include "compiler/model/derive_recursive.h"
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"
#include "compiler/model/rotation.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// Per body: what the kinetic energy needs.
struct BodyMotion {
  size_t id = 0;  // body id
  ex mass;
  matrix inertia;  // about the CoM, body frame (planar 1x1)
  matrix jv;       // d x n, world CoM velocity Jacobian
  matrix jw;       // 1 x n (planar) or 3 x n (body frame)
  Vec v, w;        // jv qd, jw qd
};

bool zero_matrix(const matrix& a) {
  for (unsigned r = 0; r < a.rows(); ++r)
    for (unsigned c = 0; c < a.cols(); ++c)
      if (!a(r, c).is_zero()) return false;
  return true;
}

std::vector<BodyMotion> body_motions(const SymbolicModel& m) {
  std::vector<BodyMotion> out;
  for (size_t b = 1; b < m.mech->bodies.size(); ++b) {
    const Body& body = m.mech->bodies[b];
    BodyMotion bm;
    bm.id = b;
    bm.mass = body.mass.subs(m.fold);
    bm.inertia = GiNaC::ex_to<matrix>(body.inertia.subs(m.fold));
    if (bm.mass.is_zero() && zero_matrix(bm.inertia)) continue;
    bm.jv = jacobian(m.body_com[b], m.q);
    bm.jw = m.omega_jacobian[b];
    bm.v = times_qd(bm.jv, m);
    bm.w = times_qd(bm.jw, m);
    out.push_back(std::move(bm));
  }
  return out;
}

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

// C_ij = sum_k 1/2 (dM_ij/dq_k + dM_ik/dq_j - dM_jk/dq_i) qd_k
matrix coriolis(const SymbolicModel& m, const matrix& mm) {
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

void derive_dynamics(const SymbolicModel& m, KernelSet& ks) {
  const std::vector<std::string>& qn = ks.in.q_names;
  const int dim = m.mech->dim;
  const std::vector<std::string> axes = axis_names(dim);
  const std::vector<std::string> rot_axes =
      dim == 2 ? std::vector<std::string>{"z"} : std::vector<std::string>{"x", "y", "z"};
  const bool momentum = m.wants("com_velocity") || m.wants("com_bias") ||
                        m.wants("angular_momentum") || m.wants("angular_momentum_jacobian") ||
                        m.wants("angular_momentum_bias") || m.wants("total_mass") ||
                        m.wants("centroidal_angular_momentum") ||
                        m.wants("centroidal_angular_momentum_jacobian");

  // The Lagrangian route: the kernels themselves under DynamicsFormulation::Lagrangian, and
  // whatever has to be differentiated further (GiNaC cannot differentiate the recursive
  // kernels: they are made of Let temporaries).
  const bool lagrangian = !m.recursive_dynamics;
  const bool prescribed = m.mech->has_prescribed();
  const bool need_lagrangian = lagrangian || m.nlp_derivatives || prescribed;
  ex t_lagrange;
  matrix mm_lagrange;
  std::vector<ex> h_lagrange(m.q.size());
  const std::vector<BodyMotion> bodies =
      need_lagrangian || momentum ? body_motions(m) : std::vector<BodyMotion>();
  if (need_lagrangian) {
    t_lagrange = kinetic_energy(bodies);
    mm_lagrange = mass_matrix(m, bodies);
    // h_i = d/dt(dT/dqd_i) - dT/dq_i + dU/dq_i (U: gravity, springs, elastic cables)
    for (size_t i = 0; i < m.q.size(); ++i)
      h_lagrange[i] = time_derivative(differentiate(t_lagrange, m.qd[i]), m) -
                      differentiate(t_lagrange, m.q[i]) + differentiate(m.potential, m.q[i]);
  }
  RecursiveDynamics rd;
  if (!lagrangian) rd = derive_recursive_dynamics(m, ks, m.wants("coriolis_matrix"));

  add_kernel(ks, "kinetic_energy", "kinetic energy T(q, qd) = 1/2 qd^T M qd, J",
             column({lagrangian ? t_lagrange : rd.kinetic_energy}), {}, {}, true);
  add_kernel(ks, "mass_matrix",
             "mass matrix M(q), symmetric positive definite, kg m^2 (kg for "
             "prismatic rows/columns)",
             lagrangian ? mm_lagrange : rd.mass_matrix, qn, qn);
  add_kernel(ks, "gravity", "G(q) = dU_gravity/dq, gravity part of the potential gradient, N*m",
             column(lagrangian ? gradient(m.gravity_potential, m.q) : rd.gravity), qn);
  add_kernel(ks, "bias",
             "h(q, qd) = C qd + dU/dq (U as in potential): M qdd + h = generalized "
             "forces, N*m",
             column(lagrangian ? h_lagrange : rd.bias), qn, {}, true);
  if (m.nlp_derivatives) {
    const std::vector<ex>& h = h_lagrange;
    const matrix& mm = mm_lagrange;
    add_kernel(ks, "bias_dq", "d bias / dq (column j: d h / d q_j), N*m/rad", jacobian(h, m.q), qn,
               qn, true);
    add_kernel(ks, "bias_dqd", "d bias / dqd (column j: d h / d qd_j), N*m*s/rad",
               jacobian(h, m.qd), qn, qn, true);
    // row i*n + j, column k: d M_ij / d q_k (the layout of cable_length_hessian)
    const size_t n = m.q.size();
    matrix dm(static_cast<unsigned>(n * n), static_cast<unsigned>(n));
    std::vector<std::string> rows;
    for (size_t i = 0; i < n; ++i)
      for (size_t j = 0; j < n; ++j) {
        rows.push_back(qn[i] + "," + qn[j]);
        for (size_t k = 0; k < n; ++k)
          dm(static_cast<unsigned>(i * n + j), static_cast<unsigned>(k)) =
              j < i ? dm(static_cast<unsigned>(j * n + i), static_cast<unsigned>(k))
                    : differentiate(mm(static_cast<unsigned>(i), static_cast<unsigned>(j)), m.q[k]);
      }
    add_kernel(ks, "mass_matrix_dq", "d M / dq: row i*n + j, column k = d M_ij / d q_k", dm, rows,
               qn);
  }
  add_kernel(ks, "coriolis_matrix",
             "C(q, qd) from the Christoffel symbols of M (Mdot - 2C "
             "skew), N*m*s",
             !lagrangian                  ? rd.coriolis
             : m.wants("coriolis_matrix") ? coriolis(m, mm_lagrange)
                                          : matrix(),
             qn, qn, true);

  if (prescribed) derive_prescribed(m, ks, mm_lagrange, h_lagrange);

  if (!momentum) {  // not requested (BuildOptions::kernels): known, not derived
    for (const char* name :
         {"total_mass", "com_velocity", "com_bias", "angular_momentum",
          "angular_momentum_jacobian", "angular_momentum_bias", "centroidal_angular_momentum",
          "centroidal_angular_momentum_jacobian"})
      ks.available.push_back(name);
    return;
  }
  const matrix com_jac = jacobian(m.com, m.q);
  const std::vector<ex> com_vel = times_qd(com_jac, m);
  std::vector<ex> com_bias;
  for (const ex& v : com_vel) com_bias.push_back(time_derivative(v, m));
  add_kernel(ks, "com_velocity", "total centre of mass velocity com_jacobian qd, m/s",
             column(com_vel), axes, {}, true);
  add_kernel(ks, "com_bias",
             "d(com_jacobian)/dt qd: com acceleration = com_jacobian qdd + "
             "com_bias, m/s^2",
             column(com_bias), axes, {}, true);

  const std::vector<ex> l_origin = angular_momentum(m, bodies);
  add_kernel(ks, "angular_momentum",
             "angular momentum about the world origin, world frame, "
             "kg m^2/s",
             column(l_origin), rot_axes, {}, true);
  add_kernel(ks, "angular_momentum_jacobian", "d angular_momentum / d qd, kg m^2 (per unit qd)",
             jacobian(l_origin, m.qd), rot_axes, qn);
  // The momentum about a fixed point P is L_O - P x M cdot: with total_mass, com_jacobian and
  // com_bias these give it and its rate along a path (the toe phase of runtime/gait).
  std::vector<ex> l_bias;
  for (const ex& l : l_origin) l_bias.push_back(time_derivative(l, m));
  add_kernel(ks, "angular_momentum_bias",
             "d(angular_momentum_jacobian)/dt qd: angular momentum rate = "
             "angular_momentum_jacobian qdd + angular_momentum_bias, kg m^2/s^2",
             column(l_bias), rot_axes, {}, true);
  add_kernel(ks, "total_mass", "total mass, kg", column({m.total_mass}));
  // about the CoM: L_G = L_O - M c x cdot
  std::vector<ex> l_com = l_origin;
  if (dim == 2) {
    l_com[0] -= m.total_mass * cross(m.com, com_vel);
  } else {
    const Vec cc = cross3(m.com, com_vel);
    for (size_t i = 0; i < 3; ++i) l_com[i] -= m.total_mass * cc[i];
  }
  add_kernel(ks, "centroidal_angular_momentum",
             "angular momentum about the centre of mass, "
             "world frame, kg m^2/s",
             column(l_com), rot_axes, {}, true);
  add_kernel(ks, "centroidal_angular_momentum_jacobian",
             "d centroidal_angular_momentum / d qd "
             "(angular part of the centroidal momentum matrix), kg m^2",
             jacobian(l_com, m.qd), rot_axes, qn);
}

}  // namespace sinew
