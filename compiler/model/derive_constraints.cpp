// Loop constraints and contact points (conventions: docs/dynamics.md). Each comes with its
// Jacobian and the bias Jdot qd = d/dt(J) qd, so that the second time derivative is
// J qdd + Jdot qd; their kernels are entries of kernel_table.cpp.
#include "compiler/model/derive_context.h"
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"
#include "compiler/model/rotation.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// f, J = df/dq and the bias d/dt(J) qd
void with_derivatives(const SymbolicModel& m, ConstraintRows& c) {
  c.jacobian = jacobian(c.f, m.q);
  for (const ex& v : times_qd(c.jacobian, m)) c.bias.push_back(time_derivative(v, m));
}

}  // namespace

std::vector<std::string> loop_row_names(const Mechanism& mech) {
  const std::vector<std::string> axes = axis_names(mech.dim);
  std::vector<std::string> rows;
  for (const Loop& loop : mech.loops) {
    for (int i = 0; i < mech.dim; ++i) rows.push_back(loop.name + "/" + axes[i]);
    if (!loop.orientation) continue;
    if (mech.dim == 2) {
      rows.push_back(loop.name + "/theta");
    } else {
      for (size_t i = 0; i < 3; ++i) rows.push_back(loop.name + "/r" + axes[i]);
    }
  }
  return rows;
}

// Phi of every loop: position of b minus position of a in the frame of the two bodies'
// common ancestor (so only the joints of the loop appear), then the orientation rows.
ConstraintRows loop_constraints(const SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  ConstraintRows out;
  for (size_t l = 0; l < mech.loops.size(); ++l) {
    const Loop& loop = mech.loops[l];
    const int c = common_ancestor(mech, loop.a.body, loop.b.body);
    const Vec d = sub(point_in_frame(m, loop.b.body, loop.b.at, c),
                      point_in_frame(m, loop.a.body, loop.a.at, c));
    for (size_t i = 0; i < d.size(); ++i) out.f.push_back(d[i]);
    if (!loop.orientation) continue;
    if (mech.dim == 2) {
      out.f.push_back(angle_in_frame(m, loop.b.body, loop.a.body) - m.loop_angle_offset[l]);
    } else {
      const Vec v = rotation_vector_part(rotation_in_frame(m, loop.b.body, loop.a.body));
      for (size_t i = 0; i < 3; ++i) out.f.push_back(v[i]);
    }
  }
  out.rows = loop_row_names(mech);
  with_derivatives(m, out);
  return out;
}

ConstraintRows contact_points(const SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  const size_t dim = static_cast<size_t>(mech.dim);
  const std::vector<std::string> axes = axis_names(mech.dim);
  ConstraintRows out;
  out.positions = matrix(mech.contacts.size(), dim);
  for (size_t i = 0; i < mech.contacts.size(); ++i) {
    const Contact& c = mech.contacts[i];
    const Vec p = point_in_frame(m, c.point.body, c.point.at, 0);  // folds the point
    out.names.push_back(c.name);
    for (size_t k = 0; k < dim; ++k) {
      out.positions(i, k) = p[k];
      out.f.push_back(p[k]);
      out.rows.push_back(c.name + "/" + axes[k]);
    }
  }
  with_derivatives(m, out);
  return out;
}

}  // namespace sinew
