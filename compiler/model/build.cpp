// build: Mechanism -> SymbolicModel (kernel inputs, kinematics, cables, energy).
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

void build_energy(SymbolicModel& m) {
  const Mechanism& mech = *m.mech;
  const Vec g = {mech.gravity[0].subs(m.fold), mech.gravity[1].subs(m.fold)};
  ex mass = 0, potential = 0;
  Vec moment = {0, 0};
  for (size_t b = 1; b < mech.bodies.size(); ++b) {
    const ex mb = mech.bodies[b].mass.subs(m.fold);
    if (mb.is_zero()) continue;
    const Vec r = point_in_frame(m, static_cast<int>(b), mech.bodies[b].com, 0);
    mass += mb;
    moment = add(moment, scale(mb, r));
    potential -= mb * dot(g, r);  // U = -m g . r (g points down: U = m |g| y)
  }
  m.total_mass = mass;
  if (!mass.is_zero()) m.com = {moment[0] / mass, moment[1] / mass};
  else m.com = {0, 0};

  for (size_t i = 0; i < mech.cables.size(); ++i) {
    const Cable& c = mech.cables[i];
    if (c.model != CableModel::Elastic) continue;
    const ex k = c.stiffness.subs(m.fold), rest = c.rest_length.subs(m.fold);
    const ex stretch = m.cables[i].length - rest;
    potential += m.cable_force[i] * k * stretch * stretch / 2;
  }
  for (const Spring& s : mech.springs) {
    const Vec a = {s.from.at[0].subs(m.fold), s.from.at[1].subs(m.fold)};
    const Vec d = sub(point_in_frame(m, s.to.body, s.to.at, s.from.body), a);
    const ex stretch = GiNaC::sqrt(simplify_trig(dot(d, d))) - s.rest_length.subs(m.fold);
    potential += s.stiffness.subs(m.fold) * stretch * stretch / 2;
  }
  m.potential = potential;
}

}  // namespace

SymbolicModel build_model(const Mechanism& mech, const BuildOptions& opt) {
  if (mech.dim != 2)
    throw UserError(mech.loc, "model '" + mech.name + "'",
                    "spatial (planar: false) models are not supported by the v1 builder yet",
                    "use planar: true; 3D support comes with the dynamics work");
  SymbolicModel m;
  m.mech = &mech;
  // coordinates first, in spec order: GiNaC orders terms by symbol creation
  for (const Coordinate& c : mech.coords) {
    m.q.emplace_back(c.name);
    m.qd.emplace_back(c.name + "_dot");
  }
  setup_parameters(m, opt.parameters);
  build_kinematics(m);
  build_cables(m);
  build_energy(m);
  return m;
}

}  // namespace sinew
