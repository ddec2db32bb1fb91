#include "compiler/model/derive_context.h"

#include <utility>

#include "compiler/diagnostics.h"
#include "compiler/model/derive_util.h"
#include "compiler/model/differentiate.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

DeriveContext::DeriveContext(const SymbolicModel& model, KernelSet& out,
                             std::set<std::string> allowed)
    : m(model), mech(*model.mech), out_(out), allowed_(std::move(allowed)) {}

template <class T, class F>
const T& DeriveContext::once(std::optional<T>& slot, const char* name, F&& compute) {
  if (slot) return *slot;
  SINEW_ASSERT(allowed_.count(name),
               "derive: intermediate '" + std::string(name) +
                   "' is outside the closure of the request: an entry of kernel_table.cpp "
                   "does not list it (or what needs it) in its `needs`");
  computed_.push_back(name);
  T value = compute();
  slot.emplace(std::move(value));
  return *slot;
}

Let& DeriveContext::let() {
  if (!let_) let_.emplace(out_);
  return *let_;
}

namespace {

// d2 f / dq2 from its gradient, upper triangle mirrored
matrix hessian(const std::vector<ex>& grad, const std::vector<GiNaC::symbol>& q) {
  const size_t n = q.size();
  matrix h(n, n);
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i; j < n; ++j) h(i, j) = h(j, i) = differentiate(grad[i], q[j]);
  return h;
}

}  // namespace

const std::vector<ex>& DeriveContext::potential_gradient() {
  return once(grad_u_, "potential_gradient", [&] { return gradient(m.potential, m.q); });
}

const matrix& DeriveContext::potential_hessian() {
  return once(hess_u_, "potential_hessian", [&] { return hessian(potential_gradient(), m.q); });
}

const std::vector<std::vector<ex>>& DeriveContext::cable_length_gradients() {
  return once(grad_l_, "cable_length_gradients", [&] {
    std::vector<std::vector<ex>> g;
    for (const CableGeometry& c : m.cables) g.push_back(gradient(c.length, m.q));
    return g;
  });
}

const std::vector<matrix>& DeriveContext::cable_length_hessians() {
  return once(hess_l_, "cable_length_hessians", [&] {
    std::vector<matrix> h;
    for (const std::vector<ex>& g : cable_length_gradients()) h.push_back(hessian(g, m.q));
    return h;
  });
}

const std::vector<ex>& DeriveContext::static_residual() {
  return once(residual_, "static_residual", [&] {
    std::vector<ex> r = potential_gradient();
    for (size_t i = 0; i < mech.cables.size(); ++i) {
      if (mech.cables[i].model != CableModel::Inextensible) continue;
      const std::vector<ex>& dl = cable_length_gradients()[i];
      for (size_t k = 0; k < r.size(); ++k) r[k] += m.cable_force[i] * dl[k];
    }
    return r;
  });
}

const matrix& DeriveContext::com_jacobian() {
  return once(com_jac_, "com_jacobian", [&] { return jacobian(m.com, m.q); });
}

const std::vector<TreeBody>& DeriveContext::rigid_body_tree() {
  return once(tree_, "rigid_body_tree", [&] { return sinew::rigid_body_tree(m); });
}

const CompositeTree& DeriveContext::composite_inertias() {
  return once(composite_, "composite_inertias",
              [&] { return sinew::composite_inertias(m, rigid_body_tree(), let()); });
}

const matrix& DeriveContext::crba() {
  return once(crba_, "crba", [&] { return sinew::crba(m, composite_inertias(), let()); });
}

const std::vector<ex>& DeriveContext::recursive_gravity() {
  return once(rec_gravity_, "recursive_gravity",
              [&] { return sinew::recursive_gravity(m, composite_inertias(), let()); });
}

const RneaResult& DeriveContext::rnea() {
  return once(rnea_, "rnea", [&] { return sinew::rnea(m, rigid_body_tree(), let()); });
}

const matrix& DeriveContext::recursive_coriolis() {
  return once(rec_coriolis_, "recursive_coriolis",
              [&] { return sinew::coriolis(m, rnea().bias, let()); });
}

const std::vector<BodyMotion>& DeriveContext::body_motions() {
  return once(bodies_, "body_motions", [&] { return sinew::body_motions(m); });
}

const Lagrangian& DeriveContext::lagrangian() {
  return once(lagrangian_, "lagrangian", [&] { return lagrangian_dynamics(m, body_motions()); });
}

const matrix& DeriveContext::christoffel_coriolis() {
  return once(christoffel_, "christoffel_coriolis",
              [&] { return sinew::christoffel_coriolis(m, lagrangian().mass_matrix); });
}

const Momentum& DeriveContext::momentum() {
  return once(momentum_, "momentum",
              [&] { return sinew::momentum(m, body_motions(), com_jacobian()); });
}

const MotorGeometry& DeriveContext::motors() {
  return once(motors_, "motors", [&] { return motor_geometry(m); });
}

const ConstraintRows& DeriveContext::loops() {
  return once(loops_, "loops", [&] { return loop_constraints(m); });
}

const ConstraintRows& DeriveContext::contacts() {
  return once(contacts_, "contacts", [&] { return contact_points(m); });
}

const Reduced& DeriveContext::reduced() {
  return once(reduced_, "reduced", [&] {
    const Lagrangian& l = lagrangian();
    return reduced_dynamics(m, out_.in.q_names, l.mass_matrix, l.bias);
  });
}

}  // namespace sinew
