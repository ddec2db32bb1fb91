// Linear motors (Mechanism::motors): length L(q, p) = |to - from| and the lever arms
// dL/dq, with which a motor force F (> 0 extends) acts as tau = (dL/dq)^T F; and their
// derivatives in the kernel parameters p, so an attachment-point optimiser gets exact
// gradients (docs/dynamics.md, "Linear motors").
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

void derive_motors(const SymbolicModel& m, KernelSet& ks) {
  const Mechanism& mech = *m.mech;
  if (mech.motors.empty()) return;
  const size_t nm = mech.motors.size(), n = m.q.size(), np = m.p.size();
  const size_t dim = static_cast<size_t>(mech.dim);
  const std::vector<std::string>& qn = ks.in.q_names;
  std::vector<std::string> names;
  std::vector<ex> length;
  matrix ends(static_cast<unsigned>(nm), static_cast<unsigned>(2 * dim));
  for (size_t i = 0; i < nm; ++i) {
    const Motor& mo = mech.motors[i];
    names.push_back(mo.name);
    Vec a(dim), b(dim);
    for (size_t k = 0; k < dim; ++k) {
      a[k] = mo.from.at[k].subs(m.fold);
      b[k] = mo.to.at[k].subs(m.fold);
    }
    // in the frame of the two bodies' common ancestor: only the joints the motor spans appear
    const int c = common_ancestor(mech, mo.from.body, mo.to.body);
    const Vec d = sub(point_in_frame(m, mo.to.body, b, c), point_in_frame(m, mo.from.body, a, c));
    length.push_back(GiNaC::sqrt(simplify_trig(dot(d, d))));
    const Vec wa = point_in_frame(m, mo.from.body, a, 0), wb = point_in_frame(m, mo.to.body, b, 0);
    for (size_t k = 0; k < dim; ++k) {
      ends(static_cast<unsigned>(i), static_cast<unsigned>(k)) = wa[k];
      ends(static_cast<unsigned>(i), static_cast<unsigned>(dim + k)) = wb[k];
    }
  }
  const matrix jac = jacobian(length, m.q);
  add_kernel(ks, "motor_lengths", "length of each linear motor |to - from|, m", column(length),
             names);
  add_kernel(ks, "motor_length_jacobian",
             "lever arms dL/dq (row: motor): a force F > 0 (extension) gives tau = J^T F, "
             "m (per rad)",
             jac, names, qn);
  const std::vector<std::string> axes = axis_names(mech.dim);
  std::vector<std::string> end_cols;
  for (const char* end : {"from_", "to_"})
    for (const std::string& a : axes) end_cols.push_back(end + a);
  add_kernel(ks, "motor_attachments", "world positions of each motor's two ends, m", ends, names,
             end_cols);
  if (np == 0) return;
  matrix ldp(static_cast<unsigned>(nm), static_cast<unsigned>(np));
  matrix jdp(static_cast<unsigned>(nm * n), static_cast<unsigned>(np));
  std::vector<std::string> jrows;
  for (size_t i = 0; i < nm; ++i) {
    for (size_t k = 0; k < np; ++k)
      ldp(static_cast<unsigned>(i), static_cast<unsigned>(k)) = differentiate(length[i], m.p[k]);
    for (size_t j = 0; j < n; ++j) {
      jrows.push_back(names[i] + "," + qn[j]);
      for (size_t k = 0; k < np; ++k)
        jdp(static_cast<unsigned>(i * n + j), static_cast<unsigned>(k)) =
            differentiate(jac(static_cast<unsigned>(i), static_cast<unsigned>(j)), m.p[k]);
    }
  }
  add_kernel(ks, "motor_length_dp", "d motor_lengths / dp", ldp, names, ks.in.p_names);
  add_kernel(ks, "motor_length_jacobian_dp",
             "d motor_length_jacobian / dp: row i*n + j, column k = d J_ij / d p_k", jdp, jrows,
             ks.in.p_names);
}

}  // namespace sinew
