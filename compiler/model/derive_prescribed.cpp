// Reduced (rheonomic) kernels of a mechanism with prescribed coordinates (docs/spec.md,
// "Prescribed coordinates"; docs/dynamics.md). With q = (q_F free, q_P prescribed), q_P =
// e(t) given, the equations of motion M qdd + h = B tau + S_P lambda_P hold row by row; the
// rows R of the unactuated coordinates carry no unknown force, so
//   M_RF(q) qdd_F = -(h_R(q, qd) + M_RP(q) e''(t)),  q_P = e(t), qd_P = e'(t),
// is a closed system for the free coordinates with time-varying terms. In the common case
// (a driven program, passive free coordinates) R = F and this is the classical reduced
// equation; when a prescribed coordinate is unactuated (a programmed pose that no actuator
// holds, e.g. the tipping of a biped about its foot) its row is a balance condition that
// the actuated free coordinates must satisfy.
//
// Derived from the Lagrangian M and h (plain expressions, differentiable), with e, e', e''
// by GiNaC's diff in t. The reduced kernels read q and qd at the free coordinates only; the
// prescribed slots of q and qd are ignored (fill them from `prescribed_motion` for the
// other kernels).
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

void derive_prescribed(const SymbolicModel& m, KernelSet& ks, const matrix& mm,
                       const std::vector<ex>& h) {
  const Mechanism& mech = *m.mech;
  const std::vector<std::string>& qn = ks.in.q_names;
  std::vector<unsigned> rows, free, prescribed;
  std::vector<std::string> row_names, free_names, prescribed_names;
  for (unsigned i = 0; i < mech.coords.size(); ++i) {
    const Coordinate& c = mech.coords[i];
    if (!c.actuated) rows.push_back(i), row_names.push_back(qn[i]);
    if (c.prescribed)
      prescribed.push_back(i), prescribed_names.push_back(qn[i]);
    else
      free.push_back(i), free_names.push_back(qn[i]);
  }
  const unsigned nr = static_cast<unsigned>(rows.size()), nf = static_cast<unsigned>(free.size()),
                 np = static_cast<unsigned>(prescribed.size());

  // program, rate, acceleration; q_P -> e, qd_P -> e'
  GiNaC::exmap on_program;
  matrix motion(np, 3);
  for (unsigned k = 0; k < np; ++k) {
    const ex e = mech.coords[prescribed[k]].program.subs(m.fold);
    const ex ed = differentiate(e, mech.time), edd = differentiate(ed, mech.time);
    motion(k, 0) = e;
    motion(k, 1) = ed;
    motion(k, 2) = edd;
    on_program[m.q[prescribed[k]]] = e;
    on_program[m.qd[prescribed[k]]] = ed;
  }
  add_kernel(ks, "prescribed_motion",
             "program of each prescribed coordinate at time t = p[np-1]: q, qd, qdd (rad, "
             "rad/s, rad/s^2; m for prismatic)",
             motion, prescribed_names, {"q", "qd", "qdd"});

  matrix m_rf(nr, nf), bias(nr, 1);
  for (unsigned r = 0; r < nr; ++r) {
    for (unsigned c = 0; c < nf; ++c) m_rf(r, c) = mm(rows[r], free[c]).subs(on_program);
    ex b = h[rows[r]];
    for (unsigned k = 0; k < np; ++k) b += mm(rows[r], prescribed[k]) * motion(k, 2);
    bias(r, 0) = b.subs(on_program);
  }
  add_kernel(ks, "reduced_mass_matrix",
             "M_RF: rows of the unactuated coordinates, columns of the free ones, with the "
             "programs substituted; M_RF qdd_F + reduced_bias = 0, kg m^2",
             m_rf, row_names, free_names);
  add_kernel(ks, "reduced_bias",
             "h_R + M_RP qdd_P(t) with q_P, qd_P on their programs (time-varying terms "
             "included), N*m",
             bias, row_names, {}, true);

  // derivatives in the free coordinates, for the variational equations of the reduced flow
  std::vector<GiNaC::symbol> qf, qdf;
  for (unsigned c : free) qf.push_back(m.q[c]), qdf.push_back(m.qd[c]);
  std::vector<ex> b(nr);
  for (unsigned r = 0; r < nr; ++r) b[r] = bias(r, 0);
  add_kernel(ks, "reduced_bias_dq", "d reduced_bias / d q_F (column j: free coordinate j)",
             jacobian(b, qf), row_names, free_names, true);
  add_kernel(ks, "reduced_bias_dqd", "d reduced_bias / d qd_F (column j: free coordinate j)",
             jacobian(b, qdf), row_names, free_names, true);
  matrix dm(nr * nf, nf);
  std::vector<std::string> dm_rows;
  for (unsigned r = 0; r < nr; ++r)
    for (unsigned c = 0; c < nf; ++c) {
      dm_rows.push_back(row_names[r] + "," + free_names[c]);
      for (unsigned k = 0; k < nf; ++k) dm(r * nf + c, k) = differentiate(m_rf(r, c), qf[k]);
    }
  add_kernel(ks, "reduced_mass_matrix_dq",
             "d M_RF / d q_F: row r*nF + c, column k = d M_rc / d q_k", dm, dm_rows, free_names);

  // centre of mass acceleration = reduced_com_jacobian qdd_F + reduced_com_bias: with the
  // total mass, the resultant of the external (ground) forces m (a_com - g)
  const std::vector<std::string> axes = axis_names(mech.dim);
  const matrix com_jac = jacobian(m.com, m.q);
  matrix jf(com_jac.rows(), nf), cb(com_jac.rows(), 1);
  for (unsigned r = 0; r < com_jac.rows(); ++r) {
    ex v = 0;
    for (unsigned c = 0; c < com_jac.cols(); ++c) v += com_jac(r, c) * m.qd[c];
    ex a = time_derivative(v, m);
    for (unsigned k = 0; k < np; ++k) a += com_jac(r, prescribed[k]) * motion(k, 2);
    cb(r, 0) = a.subs(on_program);
    for (unsigned c = 0; c < nf; ++c) jf(r, c) = com_jac(r, free[c]).subs(on_program);
  }
  add_kernel(ks, "reduced_com_jacobian", "d com / d q_F on the programs, m/rad", jf, axes,
             free_names);
  add_kernel(ks, "reduced_com_bias",
             "com acceleration at qdd_F = 0 on the programs (time-varying terms included), m/s^2",
             cb, axes, {}, true);
}

}  // namespace sinew
