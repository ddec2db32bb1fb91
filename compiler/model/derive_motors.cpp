// Linear motors (Mechanism::motors): length L(q, p) = |to - from| and the lever arms
// dL/dq, with which a motor force F (> 0 extends) acts as tau = (dL/dq)^T F (docs/dynamics.md,
// "Linear motors"). Their kernels, and the derivatives in the kernel parameters p that give
// an attachment-point optimiser exact gradients, are entries of kernel_table.cpp.
#include "compiler/model/derive_context.h"
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

MotorGeometry motor_geometry(const SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  const size_t nm = mech.motors.size();
  const size_t dim = static_cast<size_t>(mech.dim);
  MotorGeometry g;
  g.ends = matrix(static_cast<unsigned>(nm), static_cast<unsigned>(2 * dim));
  for (size_t i = 0; i < nm; ++i) {
    const Motor& mo = mech.motors[i];
    g.names.push_back(mo.name);
    // in the frame of the two bodies' common ancestor: only the joints the motor spans appear
    // (point_in_frame folds the attachment points)
    const int c = common_ancestor(mech, mo.from.body, mo.to.body);
    const Vec d = sub(point_in_frame(m, mo.to.body, mo.to.at, c),
                      point_in_frame(m, mo.from.body, mo.from.at, c));
    g.length.push_back(GiNaC::sqrt(simplify_trig(dot(d, d))));
    const Vec wa = point_in_frame(m, mo.from.body, mo.from.at, 0),
              wb = point_in_frame(m, mo.to.body, mo.to.at, 0);
    for (size_t k = 0; k < dim; ++k) {
      g.ends(static_cast<unsigned>(i), static_cast<unsigned>(k)) = wa[k];
      g.ends(static_cast<unsigned>(i), static_cast<unsigned>(dim + k)) = wb[k];
    }
  }
  g.jacobian = jacobian(g.length, m.q);
  return g;
}

}  // namespace sinew
