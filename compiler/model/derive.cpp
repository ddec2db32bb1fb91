// derive: SymbolicModel -> KernelSet. The kernels are the entries of the kernel table
// (kernel_table.cpp); this file picks the entries of a request, derives them in table order
// from one DeriveContext, and adds what the model says about itself.
#include "compiler/model/derive.h"

#include <algorithm>
#include <set>

#include "compiler/diagnostics.h"
#include "compiler/model/derive_context.h"
#include "compiler/model/derive_util.h"
#include "compiler/model/kernel_table.h"
#include "compiler/model/kinematics.h"
#include "runtime/sinew_abi.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

namespace {

// The model-wide fields of the ABI (runtime/sinew_abi.h): the same whichever kernels a
// request derives.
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
    d.cable_params.push_back(at == m.p_names.end() ? -1 : static_cast<int>(at - m.p_names.begin()));
  }
  for (const Motor& mo : mech.motors) d.motor_names.push_back(mo.name);
  for (const Contact& c : mech.contacts) d.contact_names.push_back(c.name);
  for (const Coordinate& c : mech.coords)
    if (c.actuated) d.actuator_names.push_back(c.name);
  d.loop_row_names = loop_row_names(mech);
  if (mech.support_x.size() == 2) {
    d.has_support = true;
    d.support_x[0] = mech.value_of(mech.support_x[0]);
    d.support_x[1] = mech.value_of(mech.support_x[1]);
  }
}

}  // namespace

KernelSet derive_kernels(const SymbolicModel& m,
                         const std::function<void(const std::string&)>& on_kernel,
                         std::vector<std::string>* intermediates) {
  const Mechanism& mech = *m.mech;
  const size_t nc = mech.cables.size();
  KernelSet ks;
  ks.model = mech.name;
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

  const std::vector<const KernelEntry*> entries = requested_entries(m, m.kernels);
  const std::vector<std::string> closure = needs_closure(entries);
  DeriveContext ctx(m, ks, std::set<std::string>(closure.begin(), closure.end()));
  const auto sizes = kernel_sizes(m);
  const bool all_rad = std::all_of(ks.in.q_units.begin(), ks.in.q_units.end(),
                                   [](const std::string& u) { return u == "rad"; });
  for (const KernelEntry* e : entries) {
    KernelValue v = e->derive(ctx);
    const auto [rows, cols] = evaluate_shape(e->shape, sizes);
    SINEW_ASSERT(
        static_cast<int>(v.value.rows()) == rows && static_cast<int>(v.value.cols()) == cols,
        "kernel '" + std::string(e->name) + "' is " + std::to_string(v.value.rows()) + " x " +
            std::to_string(v.value.cols()) + ", its table entry says " + e->shape + " = " +
            std::to_string(rows) + " x " + std::to_string(cols));
    Kernel k;
    k.name = e->name;
    k.doc = v.doc.empty() ? e->doc : v.doc;
    k.unit = all_rad ? e->unit_rad : e->unit_any;
    k.value = std::move(v.value);
    k.row_names = std::move(v.rows);
    k.col_names = std::move(v.cols);
    k.uses_qd = e->uses_qd;
    ks.kernels.push_back(std::move(k));
    if (on_kernel) on_kernel(ks.kernels.back().name);
  }
  if (intermediates) *intermediates = ctx.computed();

  describe(m, ks.desc);
  std::vector<std::string> cable_names, cable_kinds, tension_only;
  for (const Cable& c : mech.cables) {
    cable_names.push_back(c.name);
    cable_kinds.push_back(c.model == CableModel::Inextensible ? "inextensible" : "elastic");
    tension_only.push_back(c.model == CableModel::Elastic && c.tension_only ? "true" : "false");
  }
  ks.meta.push_back({"cables", cable_names});
  ks.meta.push_back({"cable_models", cable_kinds});
  ks.meta.push_back({"tension_only", tension_only});
  std::vector<std::string> support;
  for (const ex& e : m.support_x) support.push_back(std::to_string(at_reference(m, e)));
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
