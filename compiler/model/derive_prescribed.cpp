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
// by GiNaC's diff in t. The kernels (and their derivatives in the free coordinates, for the
// variational equations of the reduced flow) are entries of kernel_table.cpp. The reduced kernels read q and qd at the free coordinates only; the
// prescribed slots of q and qd are ignored (fill them from `prescribed_motion` for the
// other kernels).
#include "compiler/model/derive_context.h"
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

Reduced reduced_dynamics(const SymbolicModel& m, const std::vector<std::string>& qn,
                         const matrix& mm, const std::vector<ex>& h) {
  const Mechanism& mech = *m.mech;
  Reduced out;
  for (unsigned i = 0; i < mech.coords.size(); ++i) {
    const Coordinate& c = mech.coords[i];
    if (!c.actuated) out.rows.push_back(i), out.row_names.push_back(qn[i]);
    if (c.prescribed)
      out.prescribed.push_back(i), out.prescribed_names.push_back(qn[i]);
    else
      out.free.push_back(i), out.free_names.push_back(qn[i]);
  }
  const unsigned nr = static_cast<unsigned>(out.rows.size()),
                 nf = static_cast<unsigned>(out.free.size()),
                 np = static_cast<unsigned>(out.prescribed.size());

  // program, rate, acceleration; q_P -> e, qd_P -> e'
  GiNaC::exmap& on_program = out.on_program;
  out.motion = matrix(np, 3);
  for (unsigned k = 0; k < np; ++k) {
    const ex e = m.program[out.prescribed[k]];
    const ex ed = differentiate(e, mech.time), edd = differentiate(ed, mech.time);
    out.motion(k, 0) = e;
    out.motion(k, 1) = ed;
    out.motion(k, 2) = edd;
    on_program[m.q[out.prescribed[k]]] = e;
    on_program[m.qd[out.prescribed[k]]] = ed;
  }

  out.mass_matrix = matrix(nr, nf);
  out.bias = matrix(nr, 1);
  for (unsigned r = 0; r < nr; ++r) {
    for (unsigned c = 0; c < nf; ++c)
      out.mass_matrix(r, c) = mm(out.rows[r], out.free[c]).subs(on_program);
    ex b = h[out.rows[r]];
    for (unsigned k = 0; k < np; ++k) b += mm(out.rows[r], out.prescribed[k]) * out.motion(k, 2);
    out.bias(r, 0) = b.subs(on_program);
  }
  return out;
}

}  // namespace sinew
