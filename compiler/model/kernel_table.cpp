// The kernel table (kernel_table.h). Every derivative is GiNaC's diff of the built geometry;
// nothing is typed in. Hessians are built on the upper triangle and mirrored so they are
// exactly symmetric and share their entries. Shapes and conventions: docs/dynamics.md.
#include "compiler/model/kernel_table.h"

#include <algorithm>
#include <cctype>
#include <set>

#include "compiler/diagnostics.h"
#include "compiler/model/derive_context.h"
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

using Ctx = DeriveContext;

// ---- when a model has a kernel ----------------------------------------------------------
bool always(const SymbolicModel&) { return true; }
bool with_lift_off(const SymbolicModel& m) {
  return std::any_of(m.cables.begin(), m.cables.end(),
                     [](const CableGeometry& c) { return c.lift_off; });
}
bool with_support(const SymbolicModel& m) { return m.support_x.size() == 2; }
bool with_parameters(const SymbolicModel& m) { return !m.p.empty(); }
bool with_points(const SymbolicModel& m) { return !m.mech->points.empty(); }
bool with_pulleys(const SymbolicModel& m) { return !m.mech->pulleys.empty(); }
bool with_cables(const SymbolicModel& m) { return !m.mech->cables.empty(); }
bool with_motors(const SymbolicModel& m) { return !m.mech->motors.empty(); }
bool with_motors_and_parameters(const SymbolicModel& m) { return with_motors(m) && !m.p.empty(); }
bool with_dynamics(const SymbolicModel& m) { return m.dynamics; }
bool with_nlp(const SymbolicModel& m) { return m.nlp_derivatives; }
bool with_prescribed(const SymbolicModel& m) { return m.dynamics && m.mech->has_prescribed(); }
bool with_loops(const SymbolicModel& m) { return !m.mech->loops.empty(); }
bool with_loops_nlp(const SymbolicModel& m) { return with_loops(m) && m.nlp_derivatives; }
bool with_contacts(const SymbolicModel& m) { return !m.mech->contacts.empty(); }
bool with_contacts_nlp(const SymbolicModel& m) { return with_contacts(m) && m.nlp_derivatives; }
bool with_actuators(const SymbolicModel& m) {
  return std::any_of(m.mech->coords.begin(), m.mech->coords.end(),
                     [](const Coordinate& c) { return c.actuated; });
}

// ---- helpers ------------------------------------------------------------------------------
const std::vector<std::string>& qn(Ctx& c) { return c.in().q_names; }

std::vector<std::string> cable_names(const Mechanism& mech) {
  std::vector<std::string> v;
  for (const Cable& c : mech.cables) v.push_back(c.name);
  return v;
}

std::vector<std::string> rotation_axes(int dim) {
  return dim == 2 ? std::vector<std::string>{"z"} : std::vector<std::string>{"x", "y", "z"};
}

std::vector<ex> time_derivatives(const std::vector<ex>& v, const SymbolicModel& m) {
  std::vector<ex> out;
  for (const ex& e : v) out.push_back(time_derivative(e, m));
  return out;
}

// row i*n + j, column k: d A_ij / d x_k (the layout of cable_length_hessian); symmetric A
// differentiates its upper triangle only
KernelValue stacked_derivative(const matrix& a, const std::vector<std::string>& rows,
                               const std::vector<std::string>& cols,
                               const std::vector<GiNaC::symbol>& x,
                               const std::vector<std::string>& x_names, bool symmetric) {
  const unsigned nr = a.rows(), nc = a.cols(), nx = static_cast<unsigned>(x.size());
  KernelValue v{matrix(nr * nc, nx), {}, x_names, {}};
  for (unsigned i = 0; i < nr; ++i)
    for (unsigned j = 0; j < nc; ++j) {
      v.rows.push_back(rows[i] + "," + cols[j]);
      for (unsigned k = 0; k < nx; ++k)
        v.value(i * nc + j, k) =
            symmetric && j < i ? v.value(j * nc + i, k) : differentiate(a(i, j), x[k]);
    }
  return v;
}

// ---- statics ------------------------------------------------------------------------------
KernelValue cable_length_hessian(Ctx& c) {
  const size_t nc = c.mech.cables.size(), n = c.m.q.size();
  const std::vector<std::string> names = cable_names(c.mech);
  KernelValue v{matrix(nc * n, n), {}, qn(c), {}};
  for (size_t i = 0; i < nc; ++i) {
    const matrix& h = c.cable_length_hessians()[i];
    for (size_t r = 0; r < n; ++r) {
      v.rows.push_back(names[i] + "/" + qn(c)[r]);
      for (size_t k = 0; k < n; ++k) v.value(i * n + r, k) = h(r, k);
    }
  }
  return v;
}

// wrap angles, only where a wrap may leave its pulley: the analyses read them to tell which
// candidate path is active and to warn on a switch (cable_geometry.cpp)
KernelValue cable_wrap_angles(Ctx& c) {
  std::vector<ex> angles;
  std::vector<std::string> names;
  for (size_t i = 0; i < c.mech.cables.size(); ++i)
    for (size_t k = 0; k < c.mech.cables[i].path.size(); ++k)
      if (c.mech.cables[i].path[k].kind == PathElement::Kind::Wrap) {
        angles.push_back(c.m.cables[i].wrap_angles[k]);
        names.push_back(c.mech.cables[i].name + "/" +
                        c.mech.pulleys[c.mech.cables[i].path[k].pulley].name);
      }
  return {column(angles), names, {}, {}};
}

// static equilibrium with inextensible cables: d/dq of dU/dq + sum F_i dl_i/dq
KernelValue static_residual_jacobian(Ctx& c) {
  matrix j = c.potential_hessian();
  const size_t n = c.m.q.size();
  for (size_t i = 0; i < c.mech.cables.size(); ++i) {
    if (c.mech.cables[i].model != CableModel::Inextensible) continue;
    const matrix& h = c.cable_length_hessians()[i];
    for (size_t r = 0; r < n; ++r)
      for (size_t k = 0; k < n; ++k) j(r, k) += c.m.cable_force[i] * h(r, k);
  }
  return {j, qn(c), qn(c), {}};
}

KernelValue static_residual_dp(Ctx& c) {
  const std::vector<ex>& residual = c.static_residual();
  const size_t n = c.m.q.size(), np = c.m.p.size();
  matrix dp(n, np);
  for (size_t r = 0; r < n; ++r)
    for (size_t j = 0; j < np; ++j) dp(r, j) = differentiate(residual[r], c.m.p[j]);
  return {dp, qn(c), c.in().p_names, {}};
}

// ---- positions for drawing and checks -----------------------------------------------------
KernelValue joint_positions(Ctx& c) {
  const size_t dim = static_cast<size_t>(c.mech.dim);
  KernelValue v{matrix(c.mech.bodies.size() - 1, dim), {}, axis_names(c.mech.dim), {}};
  for (size_t b = 1; b < c.mech.bodies.size(); ++b) {
    v.rows.push_back(c.mech.bodies[b].name);
    for (size_t k = 0; k < dim; ++k) v.value(b - 1, k) = c.m.body_origin[b][k];
  }
  return v;
}

KernelValue point_positions(Ctx& c) {
  const size_t dim = static_cast<size_t>(c.mech.dim);
  KernelValue v{matrix(c.mech.points.size(), dim), {}, axis_names(c.mech.dim), {}};
  for (size_t i = 0; i < c.mech.points.size(); ++i) {
    v.rows.push_back(c.mech.points[i].name);
    for (size_t k = 0; k < dim; ++k) v.value(i, k) = c.m.point_world[i][k];
  }
  return v;
}

KernelValue pulley_centers(Ctx& c) {
  KernelValue v{matrix(c.mech.pulleys.size(), 3), {}, {"x", "y", "r"}, {}};
  for (size_t i = 0; i < c.mech.pulleys.size(); ++i) {
    v.rows.push_back(c.mech.pulleys[i].name);
    v.value(i, 0) = c.m.pulley_world[i][0];
    v.value(i, 1) = c.m.pulley_world[i][1];
    v.value(i, 2) = c.m.pulley_radius[i];
  }
  return v;
}

KernelValue cable_segments(Ctx& c) {
  size_t rows = 0;
  for (const CableGeometry& g : c.m.cables) rows += g.segments.size();
  KernelValue v{matrix(rows, 4), {}, {"x0", "y0", "x1", "y1"}, {}};
  size_t r = 0;
  for (size_t i = 0; i < c.m.cables.size(); ++i)
    for (size_t s = 0; s < c.m.cables[i].segments.size(); ++s, ++r) {
      const CableSegment& seg = c.m.cables[i].segments[s];
      v.rows.push_back(c.mech.cables[i].name + "/" + std::to_string(s));
      v.value(r, 0) = seg.start[0];
      v.value(r, 1) = seg.start[1];
      v.value(r, 2) = seg.end[0];
      v.value(r, 3) = seg.end[1];
    }
  return v;
}

// ---- motors -------------------------------------------------------------------------------
KernelValue motor_attachments(Ctx& c) {
  std::vector<std::string> cols;
  for (const char* end : {"from_", "to_"})
    for (const std::string& a : axis_names(c.mech.dim)) cols.push_back(end + a);
  return {c.motors().ends, c.motors().names, cols, {}};
}

KernelValue motor_length_dp(Ctx& c) {
  const MotorGeometry& g = c.motors();
  return {jacobian(g.length, c.m.p), g.names, c.in().p_names, {}};
}

KernelValue motor_length_jacobian_dp(Ctx& c) {
  const MotorGeometry& g = c.motors();
  return stacked_derivative(g.jacobian, g.names, qn(c), c.m.p, c.in().p_names, false);
}

// ---- dynamics -----------------------------------------------------------------------------
// M, G, h, T and C: the recursive algorithms (recursive_dynamics.h) by default, the
// Lagrangian route under DynamicsFormulation::Lagrangian; what is differentiated further
// (the NLP derivatives, the reduced kernels) always comes from the Lagrangian route, since
// GiNaC cannot differentiate values made of Let temporaries.
bool recursive(const Ctx& c) { return c.m.recursive_dynamics; }

KernelValue coriolis_matrix(Ctx& c) {
  return {recursive(c) ? c.recursive_coriolis() : c.christoffel_coriolis(), qn(c), qn(c), {}};
}

KernelValue angular_momentum_jacobian(Ctx& c) {
  return {jacobian(c.momentum().angular_momentum, c.m.qd), rotation_axes(c.mech.dim), qn(c), {}};
}

// centre of mass acceleration = reduced_com_jacobian qdd_F + reduced_com_bias: with the
// total mass, the resultant of the external (ground) forces m (a_com - g)
KernelValue reduced_com_jacobian(Ctx& c) {
  const Reduced& r = c.reduced();
  const matrix& j = c.com_jacobian();
  matrix jf(j.rows(), r.free.size());
  for (unsigned row = 0; row < j.rows(); ++row)
    for (unsigned k = 0; k < r.free.size(); ++k) jf(row, k) = j(row, r.free[k]).subs(r.on_program);
  return {jf, axis_names(c.mech.dim), r.free_names, {}};
}

KernelValue reduced_com_bias(Ctx& c) {
  const Reduced& r = c.reduced();
  const matrix& j = c.com_jacobian();
  matrix cb(j.rows(), 1);
  for (unsigned row = 0; row < j.rows(); ++row) {
    ex v = 0;
    for (unsigned k = 0; k < j.cols(); ++k) v += j(row, k) * c.m.qd[k];
    ex a = time_derivative(v, c.m);
    for (unsigned k = 0; k < r.prescribed.size(); ++k)
      a += j(row, r.prescribed[k]) * r.motion(k, 2);
    cb(row, 0) = a.subs(r.on_program);
  }
  return {cb, axis_names(c.mech.dim), {}, {}};
}

std::vector<GiNaC::symbol> free_symbols(const Reduced& r, const std::vector<GiNaC::symbol>& x) {
  std::vector<GiNaC::symbol> out;
  for (unsigned k : r.free) out.push_back(x[k]);
  return out;
}

std::vector<ex> column_of(const matrix& a) {
  std::vector<ex> v;
  for (unsigned i = 0; i < a.rows(); ++i) v.push_back(a(i, 0));
  return v;
}

// ---- loops and contacts -------------------------------------------------------------------
// the d/dq of J (row i*n + j, column k = d J_ij / d q_k) and of the bias, for an optimiser
KernelValue jacobian_dq(Ctx& c, const ConstraintRows& rows) {
  return stacked_derivative(rows.jacobian, rows.rows, qn(c), c.m.q, qn(c), false);
}

}  // namespace

// Each entry: name, doc, shape, unit_rad, unit_any, uses_qd, needs, present, derive
// (KernelEntry); grouped by what they describe, in the order of the generated table. Kept
// as rows by hand (clang-format would give every field its own line).
// clang-format off
const std::vector<KernelEntry>& kernel_table() {
  static const std::vector<KernelEntry> table = {
      // potential energy and its derivatives
      {"potential", "potential energy U(q): gravity + elastic cables + springs, J", "1 x 1", "J",
       "J", false, {}, always,
       [](Ctx& c) -> KernelValue { return {column({c.m.potential}), {}, {}, {}}; }},
      {"potential_gradient", "dU/dq, N*m (or N for prismatic coordinates)", "n x 1", "N*m", "",
       false, {"potential_gradient"}, always,
       [](Ctx& c) -> KernelValue { return {column(c.potential_gradient()), qn(c), {}, {}}; }},
      {"potential_hessian", "d2U/dq2 (stiffness matrix), N*m/rad^2", "n x n", "N*m/rad^2", "",
       false, {"potential_hessian"}, always,
       [](Ctx& c) -> KernelValue { return {c.potential_hessian(), qn(c), qn(c), {}}; }},
      // cable lengths, moment arms, curvature
      {"cable_lengths", "cable lengths l(q), m", "nc x 1", "m", "m", false, {}, always,
       [](Ctx& c) -> KernelValue {
         std::vector<ex> l;
         for (const CableGeometry& g : c.m.cables) l.push_back(g.length);
         return {column(l), cable_names(c.mech), {}, {}};
       }},
      {"cable_length_jacobian", "dl/dq (moment arms), m/rad", "nc x n", "m/rad", "", false,
       {"cable_length_gradients"}, always,
       [](Ctx& c) -> KernelValue {
         const auto& g = c.cable_length_gradients();
         matrix j(g.size(), c.m.q.size());
         for (size_t i = 0; i < g.size(); ++i)
           for (size_t k = 0; k < c.m.q.size(); ++k) j(i, k) = g[i][k];
         return {j, cable_names(c.mech), qn(c), {}};
       }},
      {"cable_length_hessian", "d2l/dq2 stacked per cable (row cable/q_i), m/rad^2", "nc*n x n",
       "m/rad^2", "", false, {"cable_length_hessians"}, always, cable_length_hessian},
      {"cable_tensions",
       "cable tensions, N: elastic active*K*(l - l_v), inextensible F_<cable>", "nc x 1", "N",
       "N", false, {}, always,
       [](Ctx& c) -> KernelValue {
         return {column(c.m.cable_tension), cable_names(c.mech), {}, {}};
       }},
      {"cable_wrap_angles",
       "wrap angle of each wrapped pulley, rad: > 0 while the cable touches it, <= 0 (the "
       "angle it would have if laid over it) where it has left",
       "nw x 1", "", "", false, {}, with_lift_off, cable_wrap_angles},
      // centre of mass
      {"com", "total centre of mass (x, y), m", "d x 1", "m", "m", false, {}, always,
       [](Ctx& c) -> KernelValue {
         return {column(c.m.com), axis_names(c.mech.dim), {},
                 c.mech.dim == 2 ? "" : "total centre of mass (x, y, z), m"};
       }},
      {"com_jacobian", "d com / dq, m/rad", "d x n", "m/rad", "", false, {"com_jacobian"}, always,
       [](Ctx& c) -> KernelValue {
         return {c.com_jacobian(), axis_names(c.mech.dim), qn(c), {}};
       }},
      // the ground support as a function of the parameters: the runtime evaluates it at the p
      // of each analysis (StaticModel::support), so a symbolic parameter moves it without GiNaC
      {"support_interval", "planar ground support [x_min, x_max] (spec's support:), m", "2 x 1",
       "m", "m", false, {}, with_support,
       [](Ctx& c) -> KernelValue { return {column(c.m.support_x), {"x_min", "x_max"}, {}, {}}; }},
      // static equilibrium with inextensible cables: dU/dq + sum F_i dl_i/dq = 0
      {"static_residual", "dU/dq + sum_i F_i dl_i/dq over inextensible cables, N*m", "n x 1",
       "N*m", "", false, {"static_residual"}, always,
       [](Ctx& c) -> KernelValue { return {column(c.static_residual()), qn(c), {}, {}}; }},
      {"static_residual_jacobian", "d static_residual / dq, N*m/rad", "n x n", "N*m/rad", "",
       false, {"potential_hessian", "cable_length_hessians"}, always, static_residual_jacobian},
      {"static_residual_dp", "d static_residual / dp", "n x np", "", "", false,
       {"static_residual"}, with_parameters, static_residual_dp},
      // positions for drawing and checks
      {"joint_positions", "world origin of each body frame (its joint), m", "nj x d", "m", "m",
       false, {}, always, joint_positions},
      {"point_positions", "world position of each named point, m", "npt x d", "m", "m", false, {},
       with_points, point_positions},
      {"pulley_centers", "world centre (x, y) and radius of each pulley, m", "npu x 3", "m", "m",
       false, {}, with_pulleys, pulley_centers},
      {"cable_segments", "straight cable pieces (x0, y0, x1, y1) in the world, m", "ns x 4", "m",
       "m", false, {}, with_cables, cable_segments},
      // linear motors (derive_motors.cpp)
      {"motor_lengths", "length of each linear motor |to - from|, m", "nm x 1", "m", "m", false,
       {"motors"}, with_motors,
       [](Ctx& c) -> KernelValue { return {column(c.motors().length), c.motors().names, {}, {}}; }},
      {"motor_length_jacobian",
       "lever arms dL/dq (row: motor): a force F > 0 (extension) gives tau = J^T F, m (per rad)",
       "nm x n", "m/rad", "", false, {"motors"}, with_motors,
       [](Ctx& c) -> KernelValue { return {c.motors().jacobian, c.motors().names, qn(c), {}}; }},
      {"motor_attachments", "world positions of each motor's two ends, m", "nm x 2*d", "m", "m",
       false, {"motors"}, with_motors, motor_attachments},
      {"motor_length_dp", "d motor_lengths / dp", "nm x np", "", "", false, {"motors"},
       with_motors_and_parameters, motor_length_dp},
      {"motor_length_jacobian_dp",
       "d motor_length_jacobian / dp: row i*n + j, column k = d J_ij / d p_k", "nm*n x np", "", "",
       false, {"motors"}, with_motors_and_parameters, motor_length_jacobian_dp},
      // dynamics (recursive_dynamics.h, derive_dynamics.cpp)
      {"kinetic_energy", "kinetic energy T(q, qd) = 1/2 qd^T M qd, J", "1 x 1", "J", "J", true,
       {"rnea", "lagrangian"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {column({recursive(c) ? c.rnea().kinetic_energy : c.lagrangian().kinetic_energy}),
                 {}, {}, {}};
       }},
      {"mass_matrix",
       "mass matrix M(q), symmetric positive definite, kg m^2 (kg for prismatic rows/columns)",
       "n x n", "kg*m^2", "", false, {"crba", "lagrangian"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {recursive(c) ? c.crba() : c.lagrangian().mass_matrix, qn(c), qn(c), {}};
       }},
      {"gravity", "G(q) = dU_gravity/dq, gravity part of the potential gradient, N*m", "n x 1",
       "N*m", "", false, {"recursive_gravity"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {column(recursive(c) ? c.recursive_gravity()
                                     : gradient(c.m.gravity_potential, c.m.q)),
                 qn(c), {}, {}};
       }},
      {"bias",
       "h(q, qd) = C qd + dU/dq (U as in potential): M qdd + h = generalized forces, N*m",
       "n x 1", "N*m", "", true, {"rnea", "lagrangian"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {column(recursive(c) ? c.rnea().bias : c.lagrangian().bias), qn(c), {}, {}};
       }},
      {"bias_dq", "d bias / dq (column j: d h / d q_j), N*m/rad", "n x n", "", "", true,
       {"lagrangian"}, with_nlp,
       [](Ctx& c) -> KernelValue {
         return {jacobian(c.lagrangian().bias, c.m.q), qn(c), qn(c), {}};
       }},
      {"bias_dqd", "d bias / dqd (column j: d h / d qd_j), N*m*s/rad", "n x n", "", "", true,
       {"lagrangian"}, with_nlp,
       [](Ctx& c) -> KernelValue {
         return {jacobian(c.lagrangian().bias, c.m.qd), qn(c), qn(c), {}};
       }},
      {"mass_matrix_dq", "d M / dq: row i*n + j, column k = d M_ij / d q_k", "n*n x n", "", "",
       false, {"lagrangian"}, with_nlp,
       [](Ctx& c) {
         return stacked_derivative(c.lagrangian().mass_matrix, qn(c), qn(c), c.m.q, qn(c), true);
       }},
      {"coriolis_matrix",
       "C(q, qd) from the Christoffel symbols of M (Mdot - 2C skew), N*m*s", "n x n", "N*m*s", "",
       true, {"recursive_coriolis", "christoffel_coriolis"}, with_dynamics, coriolis_matrix},
      // prescribed coordinates (derive_prescribed.cpp)
      {"prescribed_motion",
       "program of each prescribed coordinate at time t = p[np-1]: q, qd, qdd (rad, rad/s, "
       "rad/s^2; m for prismatic)",
       "nx x 3", "", "", false, {"reduced"}, with_prescribed,
       [](Ctx& c) -> KernelValue {
         return {c.reduced().motion, c.reduced().prescribed_names, {"q", "qd", "qdd"}, {}};
       }},
      {"reduced_mass_matrix",
       "M_RF: rows of the unactuated coordinates, columns of the free ones, with the programs "
       "substituted; M_RF qdd_F + reduced_bias = 0, kg m^2",
       "nr x nf", "kg*m^2", "", false, {"reduced"}, with_prescribed,
       [](Ctx& c) -> KernelValue {
         return {c.reduced().mass_matrix, c.reduced().row_names, c.reduced().free_names, {}};
       }},
      {"reduced_bias",
       "h_R + M_RP qdd_P(t) with q_P, qd_P on their programs (time-varying terms included), N*m",
       "nr x 1", "N*m", "", true, {"reduced"}, with_prescribed,
       [](Ctx& c) -> KernelValue { return {c.reduced().bias, c.reduced().row_names, {}, {}}; }},
      // derivatives in the free coordinates, for the variational equations of the reduced flow
      {"reduced_bias_dq", "d reduced_bias / d q_F (column j: free coordinate j)", "nr x nf", "",
       "", true, {"reduced"}, with_prescribed,
       [](Ctx& c) -> KernelValue {
         const Reduced& r = c.reduced();
         return {jacobian(column_of(r.bias), free_symbols(r, c.m.q)), r.row_names, r.free_names,
                 {}};
       }},
      {"reduced_bias_dqd", "d reduced_bias / d qd_F (column j: free coordinate j)", "nr x nf", "",
       "", true, {"reduced"}, with_prescribed,
       [](Ctx& c) -> KernelValue {
         const Reduced& r = c.reduced();
         return {jacobian(column_of(r.bias), free_symbols(r, c.m.qd)), r.row_names, r.free_names,
                 {}};
       }},
      {"reduced_mass_matrix_dq", "d M_RF / d q_F: row r*nF + c, column k = d M_rc / d q_k",
       "nr*nf x nf", "", "", false, {"reduced"}, with_prescribed,
       [](Ctx& c) {
         const Reduced& r = c.reduced();
         return stacked_derivative(r.mass_matrix, r.row_names, r.free_names,
                                   free_symbols(r, c.m.q), r.free_names, false);
       }},
      {"reduced_com_jacobian", "d com / d q_F on the programs, m/rad", "d x nf", "m/rad", "",
       false, {"reduced", "com_jacobian"}, with_prescribed, reduced_com_jacobian},
      {"reduced_com_bias",
       "com acceleration at qdd_F = 0 on the programs (time-varying terms included), m/s^2",
       "d x 1", "m/s^2", "m/s^2", true, {"reduced", "com_jacobian"}, with_prescribed,
       reduced_com_bias},
      // momentum (derive_dynamics.cpp)
      {"com_velocity", "total centre of mass velocity com_jacobian qd, m/s", "d x 1", "m/s", "m/s",
       true, {"momentum"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {column(c.momentum().com_velocity), axis_names(c.mech.dim), {}, {}};
       }},
      {"com_bias",
       "d(com_jacobian)/dt qd: com acceleration = com_jacobian qdd + com_bias, m/s^2", "d x 1",
       "m/s^2", "m/s^2", true, {"momentum"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {column(time_derivatives(c.momentum().com_velocity, c.m)),
                 axis_names(c.mech.dim), {}, {}};
       }},
      {"angular_momentum", "angular momentum about the world origin, world frame, kg m^2/s",
       "r x 1", "kg*m^2/s", "kg*m^2/s", true, {"momentum"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {column(c.momentum().angular_momentum), rotation_axes(c.mech.dim), {}, {}};
       }},
      {"angular_momentum_jacobian", "d angular_momentum / d qd, kg m^2 (per unit qd)", "r x n",
       "kg*m^2", "", false, {"momentum"}, with_dynamics, angular_momentum_jacobian},
      // The momentum about a fixed point P is L_O - P x M cdot: with total_mass, com_jacobian and
      // com_bias these give it and its rate along a path (the toe phase of runtime/gait).
      {"angular_momentum_bias",
       "d(angular_momentum_jacobian)/dt qd: angular momentum rate = angular_momentum_jacobian "
       "qdd + angular_momentum_bias, kg m^2/s^2",
       "r x 1", "", "", true, {"momentum"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {column(time_derivatives(c.momentum().angular_momentum, c.m)),
                 rotation_axes(c.mech.dim), {}, {}};
       }},
      {"total_mass", "total mass, kg", "1 x 1", "", "", false, {}, with_dynamics,
       [](Ctx& c) -> KernelValue { return {column({c.m.total_mass}), {}, {}, {}}; }},
      {"centroidal_angular_momentum",
       "angular momentum about the centre of mass, world frame, kg m^2/s", "r x 1", "kg*m^2/s",
       "kg*m^2/s", true, {"momentum"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {column(c.momentum().centroidal_angular_momentum), rotation_axes(c.mech.dim), {},
                 {}};
       }},
      {"centroidal_angular_momentum_jacobian",
       "d centroidal_angular_momentum / d qd (angular part of the centroidal momentum matrix), "
       "kg m^2",
       "r x n", "kg*m^2", "", false, {"momentum"}, with_dynamics,
       [](Ctx& c) -> KernelValue {
         return {jacobian(c.momentum().centroidal_angular_momentum, c.m.qd),
                 rotation_axes(c.mech.dim), qn(c), {}};
       }},
      // loop closures (derive_constraints.cpp)
      {"constraints",
       "loop closures Phi(q) = 0: point b - point a in the common ancestor's frame, m; "
       "orientation rows, rad (planar) or sin(angle) axis (spatial)",
       "nl x 1", "", "", false, {"loops"}, with_loops,
       [](Ctx& c) -> KernelValue { return {column(c.loops().f), c.loops().rows, {}, {}}; }},
      {"constraint_jacobian", "d/dq of the rows above, m per unit q", "nl x n", "", "", false,
       {"loops"}, with_loops,
       [](Ctx& c) -> KernelValue { return {c.loops().jacobian, c.loops().rows, qn(c), {}}; }},
      {"constraint_bias",
       "d/dt(constraint_jacobian) qd: second time derivative = J qdd + this, m/s^2", "nl x 1", "",
       "", true, {"loops"}, with_loops,
       [](Ctx& c) -> KernelValue { return {column(c.loops().bias), c.loops().rows, {}, {}}; }},
      {"constraint_jacobian_dq",
       "d constraint_jacobian / dq: row i*n + j, column k = d J_ij / d q_k", "nl*n x n", "", "",
       false, {"loops"}, with_loops_nlp, [](Ctx& c) { return jacobian_dq(c, c.loops()); }},
      {"constraint_bias_dq", "d constraint_bias / dq", "nl x n", "", "", true, {"loops"},
       with_loops_nlp,
       [](Ctx& c) -> KernelValue {
         return {jacobian(c.loops().bias, c.m.q), c.loops().rows, qn(c), {}};
       }},
      {"constraint_bias_dqd", "d constraint_bias / dqd", "nl x n", "", "", true, {"loops"},
       with_loops_nlp,
       [](Ctx& c) -> KernelValue {
         return {jacobian(c.loops().bias, c.m.qd), c.loops().rows, qn(c), {}};
       }},
      // contact points (derive_constraints.cpp)
      {"contact_positions", "world position of each contact point, m", "nk x d", "m", "m", false,
       {"contacts"}, with_contacts,
       [](Ctx& c) -> KernelValue {
         return {c.contacts().positions, c.contacts().names, axis_names(c.mech.dim), {}};
       }},
      {"contact_jacobian", "d/dq of the rows above, m per unit q", "nk*d x n", "m/rad", "", false,
       {"contacts"}, with_contacts,
       [](Ctx& c) -> KernelValue {
         return {c.contacts().jacobian, c.contacts().rows, qn(c), {}};
       }},
      {"contact_bias", "d/dt(contact_jacobian) qd: second time derivative = J qdd + this, m/s^2",
       "nk*d x 1", "m/s^2", "m/s^2", true, {"contacts"}, with_contacts,
       [](Ctx& c) -> KernelValue {
         return {column(c.contacts().bias), c.contacts().rows, {}, {}};
       }},
      {"contact_jacobian_dq", "d contact_jacobian / dq: row i*n + j, column k = d J_ij / d q_k",
       "nk*d*n x n", "", "", false, {"contacts"}, with_contacts_nlp,
       [](Ctx& c) { return jacobian_dq(c, c.contacts()); }},
      {"contact_bias_dq", "d contact_bias / dq", "nk*d x n", "", "", true, {"contacts"},
       with_contacts_nlp,
       [](Ctx& c) -> KernelValue {
         return {jacobian(c.contacts().bias, c.m.q), c.contacts().rows, qn(c), {}};
       }},
      {"contact_bias_dqd", "d contact_bias / dqd", "nk*d x n", "", "", true, {"contacts"},
       with_contacts_nlp,
       [](Ctx& c) -> KernelValue {
         return {jacobian(c.contacts().bias, c.m.qd), c.contacts().rows, qn(c), {}};
       }},
      {"actuation_matrix",
       "B: generalized force = B tau, tau the joint actuator efforts (N*m or N), 1", "n x na",
       "1", "1", false, {}, with_actuators,
       [](Ctx& c) -> KernelValue {
         std::vector<size_t> act;
         std::vector<std::string> names;
         for (size_t i = 0; i < c.mech.coords.size(); ++i)
           if (c.mech.coords[i].actuated) {
             act.push_back(i);
             names.push_back(c.mech.coords[i].name);
           }
         matrix b(c.mech.coords.size(), act.size());
         for (size_t a = 0; a < act.size(); ++a) b(act[a], a) = 1;
         return {b, qn(c), names, {}};
       }},
  };
  return table;
}
// clang-format on

const std::vector<IntermediateEntry>& intermediate_table() {
  static const std::vector<IntermediateEntry> table = {
      {"potential_gradient", {}},
      {"potential_hessian", {"potential_gradient"}},
      {"cable_length_gradients", {}},
      {"cable_length_hessians", {"cable_length_gradients"}},
      {"static_residual", {"potential_gradient", "cable_length_gradients"}},
      {"com_jacobian", {}},
      {"rigid_body_tree", {}},
      {"composite_inertias", {"rigid_body_tree"}},
      {"crba", {"composite_inertias"}},
      {"recursive_gravity", {"composite_inertias"}},
      {"rnea", {"rigid_body_tree"}},
      {"recursive_coriolis", {"rnea"}},
      {"body_motions", {}},
      {"lagrangian", {"body_motions"}},
      {"christoffel_coriolis", {"lagrangian"}},
      {"momentum", {"body_motions", "com_jacobian"}},
      {"motors", {}},
      {"loops", {}},
      {"contacts", {}},
      {"reduced", {"lagrangian"}},
  };
  return table;
}

std::vector<std::pair<std::string, int>> kernel_sizes(const SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  int segments = 0, wraps = 0, actuated = 0, prescribed = 0;
  for (size_t i = 0; i < m.cables.size(); ++i) {
    segments += static_cast<int>(m.cables[i].segments.size());
    for (const PathElement& e : mech.cables[i].path) wraps += e.kind == PathElement::Kind::Wrap;
  }
  for (const Coordinate& c : mech.coords) {
    actuated += c.actuated;
    prescribed += c.prescribed;
  }
  const int n = static_cast<int>(m.q.size());
  return {{"n", n},
          {"np", static_cast<int>(m.p.size())},
          {"nc", static_cast<int>(mech.cables.size())},
          {"d", mech.dim},
          {"r", mech.dim == 2 ? 1 : 3},
          {"nj", static_cast<int>(mech.bodies.size()) - 1},
          {"npt", static_cast<int>(mech.points.size())},
          {"npu", static_cast<int>(mech.pulleys.size())},
          {"ns", segments},
          {"nw", wraps},
          {"nm", static_cast<int>(mech.motors.size())},
          {"nl", static_cast<int>(loop_row_names(mech).size())},
          {"nk", static_cast<int>(mech.contacts.size())},
          {"na", actuated},
          {"nf", n - prescribed},
          {"nx", prescribed},
          {"nr", n - actuated}};
}

std::pair<int, int> evaluate_shape(const std::string& rule,
                                   const std::vector<std::pair<std::string, int>>& sizes) {
  const size_t x = rule.find(" x ");
  SINEW_ASSERT(x != std::string::npos, "kernel shape rule '" + rule + "' is not 'rows x cols'");
  auto product = [&](const std::string& side) {
    int value = 1;
    for (size_t at = 0; at <= side.size();) {
      const size_t star = std::min(side.find('*', at), side.size());
      const std::string factor = side.substr(at, star - at);
      at = star + 1;
      const auto digit = [](char ch) { return std::isdigit(static_cast<unsigned char>(ch)) != 0; };
      if (!factor.empty() && std::all_of(factor.begin(), factor.end(), digit)) {
        value *= std::stoi(factor);
        continue;
      }
      const auto it = std::find_if(sizes.begin(), sizes.end(),
                                   [&](const auto& s) { return s.first == factor; });
      SINEW_ASSERT(it != sizes.end(),
                   "kernel shape rule '" + rule + "': unknown size '" + factor + "'");
      value *= it->second;
    }
    return value;
  };
  return {product(rule.substr(0, x)), product(rule.substr(x + 3))};
}

std::vector<const KernelEntry*> requested_entries(const SymbolicModel& m,
                                                  const std::vector<std::string>& request) {
  std::vector<const KernelEntry*> present;
  for (const KernelEntry& e : kernel_table())
    if (e.present(m)) present.push_back(&e);
  if (request.empty()) return present;
  for (const std::string& name : request)
    if (std::none_of(present.begin(), present.end(),
                     [&](const KernelEntry* e) { return name == e->name; })) {
      std::string list;
      for (const KernelEntry* e : present)
        list += (list.empty() ? "" : ", ") + std::string(e->name);
      throw UserError(
          m.mech->loc, "kernel '" + name + "'", "this model has no kernel of that name",
          "request one of: " + list + " (dynamics kernels need --dynamics on or a dynamic spec)");
    }
  std::vector<const KernelEntry*> out;
  for (const KernelEntry* e : present)
    if (std::find(request.begin(), request.end(), e->name) != request.end()) out.push_back(e);
  return out;
}

std::vector<std::string> needs_closure(const std::vector<const KernelEntry*>& entries) {
  std::set<std::string> seen;
  std::vector<std::string> todo;
  for (const KernelEntry* e : entries)
    for (const char* need : e->needs) todo.push_back(need);
  while (!todo.empty()) {
    const std::string name = todo.back();
    todo.pop_back();
    if (!seen.insert(name).second) continue;
    const auto& table = intermediate_table();
    const auto it = std::find_if(table.begin(), table.end(),
                                 [&](const IntermediateEntry& i) { return name == i.name; });
    SINEW_ASSERT(it != table.end(), "kernel table: unknown intermediate '" + name + "'");
    for (const char* need : it->needs) todo.push_back(need);
  }
  return {seen.begin(), seen.end()};
}

}  // namespace sinew
