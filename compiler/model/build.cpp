// build: Mechanism -> SymbolicModel (kernel inputs, kinematics, cables, energy).
// Planar and spatial; cables and pulleys are planar only.
#include <algorithm>
#include <set>

#include "compiler/model/cable_geometry.h"
#include "compiler/model/kinematics.h"
#include "compiler/model/symbolic_model.h"

namespace sinew {

using GiNaC::ex;

namespace {

// Decide which spec parameters stay inputs, fold the others. Definitions only refer to
// earlier parameters, so one pass in spec order folds transitively.
void setup_parameters(SymbolicModel& m, ParameterMode mode) {
  for (const Parameter& prm : m.mech->params) {
    const ex def = prm.definition.subs(m.fold);
    const bool input = mode == ParameterMode::Symbolic ? GiNaC::is_a<GiNaC::numeric>(def)
                       : mode == ParameterMode::Folded ? false
                                                       : prm.symbolic;
    if (input) {
      m.p.push_back(prm.sym);
      m.p_names.push_back(prm.name);
      m.p_units.push_back(prm.unit);
      m.p_defaults.push_back(prm.value);
    } else {
      m.fold[prm.sym] = def;
    }
  }
  // forces of inextensible cables, on/off switches of elastic ones: inputs of the kernels
  for (const Cable& c : m.mech->cables) {
    const bool inext = c.model == CableModel::Inextensible;
    GiNaC::symbol s((inext ? "F_" : "active_") + c.name);
    m.cable_force.push_back(s);
    m.p.push_back(s);
    m.p_names.push_back(s.get_name());
    m.p_units.push_back(inext ? "N" : "1");
    m.p_defaults.push_back(inext ? 0.0 : 1.0);
  }
  // time, last: the input of the reduced (rheonomic) kernels of prescribed coordinates
  if (m.mech->has_prescribed()) {
    m.p.push_back(m.mech->time);
    m.p_names.push_back("t");
    m.p_units.push_back("s");
    m.p_defaults.push_back(0.0);
  }
}

void build_cables(SymbolicModel& m) {
  for (size_t i = 0; i < m.mech->cables.size(); ++i) {
    const Cable& c = m.mech->cables[i];
    m.cables.push_back(build_cable(m, c));
    if (c.model == CableModel::Inextensible) {
      m.cable_tension.push_back(m.cable_force[i]);
    } else {
      const ex k = c.stiffness.subs(m.fold), rest = c.rest_length.subs(m.fold);
      m.cable_tension.push_back(m.cable_force[i] * k * (m.cables[i].length - rest));
    }
  }
}

// The spec numbers derive reads (SymbolicModel::body_inertia, ...), folded once.
void fold_spec_numbers(SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  m.body_inertia.resize(mech.bodies.size());
  for (size_t b = 1; b < mech.bodies.size(); ++b) {
    const Body& body = mech.bodies[b];
    BodyInertia& in = m.body_inertia[b];
    in.mass = body.mass.subs(m.fold);
    for (const ex& c : body.com) in.com.push_back(c.subs(m.fold));
    in.inertia = GiNaC::ex_to<GiNaC::matrix>(body.inertia.subs(m.fold));
  }
  for (const ex& g : mech.gravity) m.gravity.push_back(g.subs(m.fold));
  for (const Pulley& p : mech.pulleys) m.pulley_radius.push_back(p.radius.subs(m.fold));
  for (const ex& x : mech.support_x) m.support_x.push_back(x.subs(m.fold));
  for (const Loop& l : mech.loops) m.loop_angle_offset.push_back(l.angle_offset.subs(m.fold));
  for (const Coordinate& c : mech.coords) m.program.push_back(c.program.subs(m.fold));
}

void build_energy(SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  const size_t dim = static_cast<size_t>(mech.dim);
  Vec g(dim);
  for (size_t i = 0; i < dim; ++i) g[i] = m.gravity[i];
  ex mass = 0, potential = 0;
  Vec moment(dim, ex(0));
  for (size_t b = 1; b < mech.bodies.size(); ++b) {
    const ex mb = m.body_inertia[b].mass;
    if (mb.is_zero()) continue;
    const Vec& r = m.body_com[b];
    mass += mb;
    moment = add(moment, scale(mb, r));
    potential -= mb * dot(g, r);  // U = -m g . r (g points down: U = m |g| height)
  }
  m.total_mass = mass;
  m.com = mass.is_zero() ? Vec(dim, ex(0)) : scale(1 / mass, moment);
  m.gravity_potential = potential;

  for (size_t i = 0; i < mech.cables.size(); ++i) {
    const Cable& c = mech.cables[i];
    if (c.model != CableModel::Elastic) continue;
    const ex k = c.stiffness.subs(m.fold), rest = c.rest_length.subs(m.fold);
    const ex stretch = m.cables[i].length - rest;
    potential += m.cable_force[i] * k * stretch * stretch / 2;
  }
  for (const Spring& s : mech.springs) {
    Vec a(dim);
    for (size_t i = 0; i < dim; ++i) a[i] = s.from.at[i].subs(m.fold);
    const Vec d = sub(point_in_frame(m, s.to.body, s.to.at, s.from.body), a);
    const ex stretch = GiNaC::sqrt(simplify_trig(dot(d, d))) - s.rest_length.subs(m.fold);
    potential += s.stiffness.subs(m.fold) * stretch * stretch / 2;
  }
  m.potential = potential;
}

// DynamicsMode::Auto: the mechanism declares something only a dynamic model uses
bool wants_dynamics(const Mechanism& mech) {
  if (mech.dim == 3 || !mech.loops.empty() || !mech.contacts.empty()) return true;
  if (mech.has_prescribed()) return true;
  for (const Coordinate& c : mech.coords)
    if (c.actuated) return true;
  for (const Body& b : mech.bodies)
    if (b.joint.type == JointType::PlanarFloating || b.joint.type == JointType::Free) return true;
  return false;
}

bool has_mass(const Mechanism& mech) {
  for (const Body& b : mech.bodies)
    if (!b.mass.is_zero()) return true;
  return false;
}

}  // namespace

std::vector<std::string> kernel_parameter_names(const Mechanism& mech, ParameterMode mode) {
  SymbolicModel m;
  m.mech = &mech;
  setup_parameters(m, mode);
  return m.p_names;
}

SymbolicModel build_model(const Mechanism& mech, const BuildOptions& opt) {
  if (mech.dim == 3 && (!mech.cables.empty() || !mech.pulleys.empty())) {
    const SourceLoc& at = mech.cables.empty() ? mech.pulleys[0].loc : mech.cables[0].loc;
    throw UserError(at, "model '" + mech.name + "'",
                    "cables and pulleys are planar only: the builder has no spatial cable "
                    "geometry yet",
                    "use planar: true, or model the cable as a spring between two points");
  }
  SymbolicModel m;
  m.mech = &mech;
  // coordinates first, in spec order: GiNaC orders terms by symbol creation
  for (const Coordinate& c : mech.coords) {
    m.q.emplace_back(c.name);
    m.qd.emplace_back(c.name + "_dot");
  }
  setup_parameters(m, opt.parameters);
  m.dynamics = opt.dynamics == DynamicsMode::On ||
               (opt.dynamics == DynamicsMode::Auto && wants_dynamics(mech));
  m.dynamics = m.dynamics && has_mass(mech);
  m.nlp_derivatives = m.dynamics && opt.nlp_derivatives;
  m.recursive_dynamics = opt.formulation == DynamicsFormulation::Recursive;
  m.kernels = opt.kernels;
  fold_spec_numbers(m);
  build_kinematics(m);
  build_cables(m);
  build_energy(m);
  return m;
}

}  // namespace sinew
