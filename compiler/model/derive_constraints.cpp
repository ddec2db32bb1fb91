// Loop constraints, contact points and the actuation matrix (conventions: docs/dynamics.md).
// Each constraint comes with its Jacobian and the bias Jdot qd = d/dt(J) qd, so that the
// second time derivative is J qdd + Jdot qd.
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"
#include "compiler/model/rotation.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// f, df/dq and d/dt(df/dq) qd as three kernels named <base>, <jac>, <bias>
void add_with_derivatives(const SymbolicModel& m, KernelSet& ks, const std::vector<ex>& f,
                          const std::vector<std::string>& rows, const std::string& jac_name,
                          const std::string& bias_name, const std::string& units) {
  const matrix j = jacobian(f, m.q);
  std::vector<ex> bias;
  for (const ex& v : times_qd(j, m)) bias.push_back(time_derivative(v, m));
  add_kernel(ks, jac_name, "d/dq of the rows above, " + units + " per unit q", j, rows,
             ks.in.q_names);
  add_kernel(ks, bias_name,
             "d/dt(" + jac_name + ") qd: second time derivative = J qdd + this, " + units + "/s^2",
             column(bias), rows, {}, true);
  if (!m.nlp_derivatives) return;
  // row i*n + j, column k: d J_ij / d q_k
  const size_t n = m.q.size();
  matrix dj(static_cast<unsigned>(j.rows() * n), static_cast<unsigned>(n));
  std::vector<std::string> drows;
  for (unsigned i = 0; i < j.rows(); ++i)
    for (size_t c = 0; c < n; ++c) {
      drows.push_back(rows[i] + "," + ks.in.q_names[c]);
      for (size_t k = 0; k < n; ++k)
        dj(static_cast<unsigned>(i * n + c), static_cast<unsigned>(k)) =
            differentiate(j(i, static_cast<unsigned>(c)), m.q[k]);
    }
  add_kernel(ks, jac_name + "_dq",
             "d " + jac_name + " / dq: row i*n + j, column k = d J_ij / d q_k", dj, drows,
             ks.in.q_names);
  add_kernel(ks, bias_name + "_dq", "d " + bias_name + " / dq", jacobian(bias, m.q), rows,
             ks.in.q_names, true);
  add_kernel(ks, bias_name + "_dqd", "d " + bias_name + " / dqd", jacobian(bias, m.qd), rows,
             ks.in.q_names, true);
}

Vec local_point(const SymbolicModel& m, const PointRef& p) {
  Vec v(static_cast<size_t>(m.mech->dim));
  for (size_t i = 0; i < v.size(); ++i) v[i] = p.at[i].subs(m.fold);
  return v;
}

// Phi of every loop: position of b minus position of a in the frame of the two bodies'
// common ancestor (so only the joints of the loop appear), then the orientation rows.
void loops(const SymbolicModel& m, KernelSet& ks) {
  const Mechanism& mech = *m.mech;
  const std::vector<std::string> axes = axis_names(mech.dim);
  std::vector<ex> phi;
  std::vector<std::string> rows;
  for (const Loop& loop : mech.loops) {
    const int c = common_ancestor(mech, loop.a.body, loop.b.body);
    const Vec d = sub(point_in_frame(m, loop.b.body, loop.b.at, c),
                      point_in_frame(m, loop.a.body, loop.a.at, c));
    for (size_t i = 0; i < d.size(); ++i) {
      phi.push_back(d[i]);
      rows.push_back(loop.name + "/" + axes[i]);
    }
    if (!loop.orientation) continue;
    if (mech.dim == 2) {
      phi.push_back(angle_in_frame(m, loop.b.body, loop.a.body) - loop.angle_offset.subs(m.fold));
      rows.push_back(loop.name + "/theta");
    } else {
      const Vec v = rotation_vector_part(rotation_in_frame(m, loop.b.body, loop.a.body));
      for (size_t i = 0; i < 3; ++i) {
        phi.push_back(v[i]);
        rows.push_back(loop.name + "/r" + axes[i]);
      }
    }
  }
  ks.desc.loop_row_names = rows;
  add_kernel(ks, "constraints",
             "loop closures Phi(q) = 0: point b - point a in the common "
             "ancestor's frame, m; orientation rows, rad (planar) or sin(angle) axis (spatial)",
             column(phi), rows);
  add_with_derivatives(m, ks, phi, rows, "constraint_jacobian", "constraint_bias", "m");
}

void contacts(const SymbolicModel& m, KernelSet& ks) {
  const Mechanism& mech = *m.mech;
  const size_t dim = static_cast<size_t>(mech.dim);
  const std::vector<std::string> axes = axis_names(mech.dim);
  matrix pos(mech.contacts.size(), dim);
  std::vector<ex> stacked;
  std::vector<std::string> names, rows;
  for (size_t i = 0; i < mech.contacts.size(); ++i) {
    const Contact& c = mech.contacts[i];
    const Vec p = point_in_frame(m, c.point.body, local_point(m, c.point), 0);
    names.push_back(c.name);
    for (size_t k = 0; k < dim; ++k) {
      pos(i, k) = p[k];
      stacked.push_back(p[k]);
      rows.push_back(c.name + "/" + axes[k]);
    }
  }
  add_kernel(ks, "contact_positions", "world position of each contact point, m", pos, names, axes);
  add_with_derivatives(m, ks, stacked, rows, "contact_jacobian", "contact_bias", "m");
}

void actuation(const SymbolicModel& m, KernelSet& ks) {
  const Mechanism& mech = *m.mech;
  std::vector<size_t> act;
  std::vector<std::string> names;
  for (size_t i = 0; i < mech.coords.size(); ++i)
    if (mech.coords[i].actuated) {
      act.push_back(i);
      names.push_back(mech.coords[i].name);
    }
  if (act.empty()) return;
  matrix b(mech.coords.size(), act.size());
  for (size_t a = 0; a < act.size(); ++a) b(act[a], a) = 1;
  add_kernel(ks, "actuation_matrix",
             "B: generalized force = B tau, tau the joint actuator "
             "efforts (N*m or N), 1",
             b, ks.in.q_names, names);
}

}  // namespace

void derive_constraints(const SymbolicModel& m, KernelSet& ks) {
  if (!m.mech->loops.empty()) loops(m, ks);
  if (!m.mech->contacts.empty()) contacts(m, ks);
  actuation(m, ks);
}

}  // namespace sinew
