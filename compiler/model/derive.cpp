// derive: SymbolicModel -> KernelSet. Every derivative is GiNaC's diff of the built
// geometry; nothing is typed in. Hessians are built on the upper triangle and mirrored so
// they are exactly symmetric and share their entries.
#include "compiler/model/derive.h"

#include <algorithm>

#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"
#include "compiler/model/kinematics.h"
#include "runtime/sinew_abi.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// d2 f / dq2 from its gradient, upper triangle mirrored
matrix hessian(const std::vector<ex>& grad, const std::vector<GiNaC::symbol>& q) {
  const size_t n = q.size();
  matrix h(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) h(i, j) = h(j, i) = differentiate(grad[i], q[j]);
  return h;
}

std::vector<std::string> names_of_points(const Mechanism& mech) {
  std::vector<std::string> v;
  for (const Point& p : mech.points) v.push_back(p.name);
  return v;
}

// The model-wide fields of the ABI (runtime/sinew_abi.h) but the loop rows, which
// derive_constraints names with the rows it builds.
void describe(const SymbolicModel& m, ModelDescription& d) {
  const Mechanism& mech = *m.mech;
  d.spec_hash = mech.spec_hash;
  d.dim = mech.dim;
  for (size_t i = 0; i < mech.cables.size(); ++i) {
    const Cable& c = mech.cables[i];
    const bool inext = c.model == CableModel::Inextensible;
    d.cable_names.push_back(c.name);
    d.cable_kinds.push_back(inext ? SINEW_CABLE_INEXTENSIBLE : SINEW_CABLE_ELASTIC);
    d.cable_tension_only.push_back(inext || c.tension_only ? 1 : 0);
    // the kernel input build_model made for the cable (its force or its on/off switch)
    const std::string input = m.cable_force[i].get_name();
    const auto at = std::find(m.p_names.begin(), m.p_names.end(), input);
    d.cable_params.push_back(at == m.p_names.end() ? -1
                                                   : static_cast<int>(at - m.p_names.begin()));
  }
  for (const Motor& mo : mech.motors) d.motor_names.push_back(mo.name);
  for (const Contact& c : mech.contacts) d.contact_names.push_back(c.name);
  for (const Coordinate& c : mech.coords)
    if (c.actuated) d.actuator_names.push_back(c.name);
  if (mech.support_x.size() == 2) {
    d.has_support = true;
    d.support_x[0] = mech.value_of(mech.support_x[0]);
    d.support_x[1] = mech.value_of(mech.support_x[1]);
  }
}

}  // namespace

KernelSet derive_kernels(const SymbolicModel& m,
                         const std::function<void(const std::string&)>& on_kernel) {
  const Mechanism& mech = *m.mech;
  const size_t n = m.q.size(), nc = mech.cables.size(), np = m.p.size();
  KernelSet ks;
  ks.model = mech.name;
  ks.requested = m.kernels;
  ks.on_added = on_kernel;
  // the file name only: the generated text must not depend on where the spec was read from
  ks.source = mech.file.substr(mech.file.find_last_of('/') + 1);
  ks.in.q = m.q;
  ks.in.qd = m.qd;
  ks.in.p = m.p;
  for (const Coordinate& c : mech.coords) {
    ks.in.q_names.push_back(c.name);
    ks.in.q_units.push_back(c.unit.empty() ? "rad" : c.unit);
  }
  ks.in.p_names = m.p_names;
  ks.in.p_units = m.p_units;
  ks.in.p_defaults = m.p_defaults;

  const std::vector<std::string>& qn = ks.in.q_names;
  std::vector<std::string> cable_names, cable_kinds, tension_only;
  for (const Cable& c : mech.cables) {
    cable_names.push_back(c.name);
    cable_kinds.push_back(c.model == CableModel::Inextensible ? "inextensible" : "elastic");
    tension_only.push_back(c.model == CableModel::Elastic && c.tension_only ? "true" : "false");
  }
  auto add = [&](std::string name, std::string doc, matrix value,
                 std::vector<std::string> rows = {}, std::vector<std::string> cols = {}) {
    add_kernel(ks, std::move(name), std::move(doc), std::move(value), std::move(rows),
               std::move(cols));
  };
  const size_t dim = static_cast<size_t>(mech.dim);
  const std::vector<std::string> axes = axis_names(mech.dim);

  // potential energy and its derivatives
  // Skipped when no kernel asks for it (--kernels): for a 40-link chain the gradient of the
  // expanded potential alone is most of a mass_matrix,gravity,bias compile.
  const bool static_kernels = m.wants("potential_gradient") || m.wants("potential_hessian") ||
                              m.wants("static_residual") || m.wants("static_residual_jacobian") ||
                              m.wants("static_residual_dp");
  const std::vector<ex> grad_u =
      static_kernels ? gradient(m.potential, m.q) : std::vector<ex>(n, ex(0));
  add("potential", "potential energy U(q): gravity + elastic cables + springs, J",
      column({m.potential}));
  add("potential_gradient", "dU/dq, N*m (or N for prismatic coordinates)", column(grad_u), qn);
  const bool hessians = m.wants("potential_hessian") || m.wants("static_residual_jacobian") ||
                        m.wants("cable_length_hessian");
  const matrix hess_u = hessians ? hessian(grad_u, m.q) : matrix(n, n);
  add("potential_hessian", "d2U/dq2 (stiffness matrix), N*m/rad^2", hess_u, qn, qn);

  // cable lengths, moment arms, curvature
  std::vector<ex> lengths;
  for (const CableGeometry& c : m.cables) lengths.push_back(c.length);
  add("cable_lengths", "cable lengths l(q), m", column(lengths), cable_names);
  matrix jac(nc, n), hess_l(nc * n, n);
  std::vector<std::vector<ex>> grad_l(nc);
  std::vector<std::string> hess_rows;
  for (size_t i = 0; i < nc; ++i) {
    grad_l[i] = gradient(lengths[i], m.q);
    for (size_t j = 0; j < n; ++j) jac(i, j) = grad_l[i][j];
    const matrix h = hessians ? hessian(grad_l[i], m.q) : matrix(n, n);
    for (size_t r = 0; r < n; ++r) {
      hess_rows.push_back(cable_names[i] + "/" + qn[r]);
      for (size_t c = 0; c < n; ++c) hess_l(i * n + r, c) = h(r, c);
    }
  }
  add("cable_length_jacobian", "dl/dq (moment arms), m/rad", jac, cable_names, qn);
  add("cable_length_hessian", "d2l/dq2 stacked per cable (row cable/q_i), m/rad^2", hess_l,
      hess_rows, qn);
  add("cable_tensions", "cable tensions, N: elastic active*K*(l - l_v), inextensible F_<cable>",
      column(m.cable_tension), cable_names);

  // wrap angles, only where a wrap may leave its pulley: the analyses read them to tell
  // which candidate path is active and to warn on a switch (cable_geometry.cpp)
  bool lift_off = false;
  for (const CableGeometry& c : m.cables) lift_off = lift_off || c.lift_off;
  if (lift_off) {
    std::vector<ex> angles;
    std::vector<std::string> names;
    for (size_t i = 0; i < nc; ++i)
      for (size_t k = 0; k < mech.cables[i].path.size(); ++k)
        if (mech.cables[i].path[k].kind == PathElement::Kind::Wrap) {
          angles.push_back(m.cables[i].wrap_angles[k]);
          names.push_back(cable_names[i] + "/" + mech.pulleys[mech.cables[i].path[k].pulley].name);
        }
    add("cable_wrap_angles",
        "wrap angle of each wrapped pulley, rad: > 0 while the cable touches it, <= 0 (the "
        "angle it would have if laid over it) where it has left",
        column(angles), names);
  }

  // centre of mass
  add("com", dim == 2 ? "total centre of mass (x, y), m" : "total centre of mass (x, y, z), m",
      column(m.com), axes);
  add("com_jacobian", "d com / dq, m/rad",
      m.wants("com_jacobian") ? jacobian(m.com, m.q) : matrix(dim, n), axes, qn);

  // the ground support as a function of the parameters: the runtime evaluates it at the p
  // of each analysis (StaticModel::support), so a symbolic parameter moves it without GiNaC
  if (mech.support_x.size() == 2)
    add("support_interval", "planar ground support [x_min, x_max] (spec's support:), m",
        column({mech.support_x[0].subs(m.fold), mech.support_x[1].subs(m.fold)}),
        {"x_min", "x_max"});

  // static equilibrium with inextensible cables: dU/dq + sum F_i dl_i/dq = 0
  std::vector<ex> residual = grad_u;
  matrix residual_jac = hess_u;
  for (size_t i = 0; i < nc; ++i) {
    if (mech.cables[i].model != CableModel::Inextensible) continue;
    const ex& f = m.cable_force[i];
    const matrix h = hessians ? hessian(grad_l[i], m.q) : matrix(n, n);
    for (size_t r = 0; r < n; ++r) {
      residual[r] += f * grad_l[i][r];
      for (size_t c = 0; c < n; ++c) residual_jac(r, c) += f * h(r, c);
    }
  }
  add("static_residual", "dU/dq + sum_i F_i dl_i/dq over inextensible cables, N*m",
      column(residual), qn);
  add("static_residual_jacobian", "d static_residual / dq, N*m/rad", residual_jac, qn, qn);
  if (np > 0) {
    matrix dp(n, np);
    for (size_t r = 0; r < n; ++r)
      for (size_t j = 0; j < np; ++j) dp(r, j) = differentiate(residual[r], m.p[j]);
    add("static_residual_dp", "d static_residual / dp", dp, qn, ks.in.p_names);
  }

  // positions for drawing and checks
  std::vector<std::string> joint_names;
  matrix joints(mech.bodies.size() - 1, dim);
  for (size_t b = 1; b < mech.bodies.size(); ++b) {
    joint_names.push_back(mech.bodies[b].name);
    for (size_t c = 0; c < dim; ++c) joints(b - 1, c) = m.body_origin[b][c];
  }
  add("joint_positions", "world origin of each body frame (its joint), m", joints, joint_names,
      axes);
  if (!mech.points.empty()) {
    matrix pts(mech.points.size(), dim);
    for (size_t i = 0; i < mech.points.size(); ++i)
      for (size_t c = 0; c < dim; ++c) pts(i, c) = m.point_world[i][c];
    add("point_positions", "world position of each named point, m", pts, names_of_points(mech),
        axes);
  }
  if (!mech.pulleys.empty()) {
    matrix centres(mech.pulleys.size(), 3);
    std::vector<std::string> names;
    for (size_t i = 0; i < mech.pulleys.size(); ++i) {
      names.push_back(mech.pulleys[i].name);
      centres(i, 0) = m.pulley_world[i][0];
      centres(i, 1) = m.pulley_world[i][1];
      centres(i, 2) = mech.pulleys[i].radius.subs(m.fold);
    }
    add("pulley_centers", "world centre (x, y) and radius of each pulley, m", centres, names,
        {"x", "y", "r"});
  }
  if (nc > 0) {
    size_t rows = 0;
    for (const CableGeometry& c : m.cables) rows += c.segments.size();
    matrix path(rows, 4);
    std::vector<std::string> names;
    size_t r = 0;
    for (size_t i = 0; i < nc; ++i)
      for (size_t s = 0; s < m.cables[i].segments.size(); ++s, ++r) {
        const CableSegment& seg = m.cables[i].segments[s];
        names.push_back(cable_names[i] + "/" + std::to_string(s));
        path(r, 0) = seg.start[0];
        path(r, 1) = seg.start[1];
        path(r, 2) = seg.end[0];
        path(r, 3) = seg.end[1];
      }
    add("cable_segments", "straight cable pieces (x0, y0, x1, y1) in the world, m", path, names,
        {"x0", "y0", "x1", "y1"});
  }

  derive_motors(m, ks);
  if (m.dynamics) derive_dynamics(m, ks);
  derive_constraints(m, ks);

  for (const std::string& name : ks.requested)
    if (std::find(ks.available.begin(), ks.available.end(), name) == ks.available.end()) {
      std::string list;
      for (const std::string& a : ks.available) list += (list.empty() ? "" : ", ") + a;
      throw UserError(
          mech.loc, "kernel '" + name + "'", "this model has no kernel of that name",
          "request one of: " + list + " (dynamics kernels need --dynamics on or a dynamic spec)");
    }
  ks.requested.clear();
  ks.available.clear();
  ks.on_added = nullptr;
  describe(m, ks.desc);
  ks.meta.push_back({"cables", cable_names});
  ks.meta.push_back({"cable_models", cable_kinds});
  ks.meta.push_back({"tension_only", tension_only});
  std::vector<std::string> support;
  for (const ex& e : mech.support_x)
    support.push_back(std::to_string(at_reference(m, e.subs(m.fold))));
  ks.meta.push_back({"support_x", support});
  std::vector<std::string> wraps;
  for (size_t i = 0; i < nc; ++i)
    for (size_t k = 0; k < m.cables[i].reference_wrap.size(); ++k)
      if (mech.cables[i].path[k].kind == PathElement::Kind::Wrap)
        wraps.push_back(cable_names[i] + "/" + mech.pulleys[mech.cables[i].path[k].pulley].name +
                        "=" + std::to_string(m.cables[i].reference_wrap[k]));
  ks.meta.push_back({"reference_wrap_angles", wraps});
  return ks;
}

}  // namespace sinew
