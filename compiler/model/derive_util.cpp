#include "compiler/model/derive_util.h"

#include <algorithm>

#include "compiler/model/differentiate.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

matrix column(const std::vector<ex>& v) {
  matrix m(v.size(), 1);
  for (size_t i = 0; i < v.size(); ++i) m(i, 0) = v[i];
  return m;
}

std::vector<ex> gradient(const ex& f, const std::vector<GiNaC::symbol>& q) {
  std::vector<ex> g;
  for (const auto& s : q) g.push_back(differentiate(f, s));
  return g;
}

matrix jacobian(const std::vector<ex>& v, const std::vector<GiNaC::symbol>& x) {
  matrix j(v.size(), x.size());
  for (size_t r = 0; r < v.size(); ++r)
    for (size_t c = 0; c < x.size(); ++c) j(r, c) = differentiate(v[r], x[c]);
  return j;
}

ex time_derivative(const ex& f, const SymbolicModel& m) {
  ex d = 0;
  for (size_t k = 0; k < m.q.size(); ++k) {
    const ex dk = differentiate(f, m.q[k]);
    if (!dk.is_zero()) d += dk * m.qd[k];
  }
  return d;
}

std::vector<ex> times_qd(const matrix& a, const SymbolicModel& m) {
  std::vector<ex> v(a.rows());
  for (unsigned r = 0; r < a.rows(); ++r) {
    ex s = 0;
    for (unsigned c = 0; c < a.cols(); ++c)
      if (!a(r, c).is_zero()) s += a(r, c) * m.qd[c];
    v[r] = s;
  }
  return v;
}

std::vector<std::string> axis_names(int dim) {
  if (dim == 2) return {"x", "y"};
  return {"x", "y", "z"};
}

std::string kernel_unit(const std::string& name, bool all_rad) {
  // {kernel, unit when every coordinate is an angle, unit otherwise}; absent: ""
  static const struct {
    const char *name, *rad, *any;
  } kUnits[] = {
      {"potential", "J", "J"},
      {"potential_gradient", "N*m", ""},
      {"potential_hessian", "N*m/rad^2", ""},
      {"cable_lengths", "m", "m"},
      {"cable_length_jacobian", "m/rad", ""},
      {"cable_length_hessian", "m/rad^2", ""},
      {"cable_tensions", "N", "N"},
      {"static_residual", "N*m", ""},
      {"static_residual_jacobian", "N*m/rad", ""},
      {"joint_positions", "m", "m"},
      {"point_positions", "m", "m"},
      {"pulley_centers", "m", "m"},
      {"cable_segments", "m", "m"},
      {"com", "m", "m"},
      {"support_interval", "m", "m"},
      {"com_jacobian", "m/rad", ""},
      {"com_velocity", "m/s", "m/s"},
      {"com_bias", "m/s^2", "m/s^2"},
      {"motor_lengths", "m", "m"},
      {"motor_length_jacobian", "m/rad", ""},
      {"motor_attachments", "m", "m"},
      {"mass_matrix", "kg*m^2", ""},
      {"gravity", "N*m", ""},
      {"bias", "N*m", ""},
      {"coriolis_matrix", "N*m*s", ""},
      {"kinetic_energy", "J", "J"},
      {"angular_momentum", "kg*m^2/s", "kg*m^2/s"},
      {"angular_momentum_jacobian", "kg*m^2", ""},
      {"centroidal_angular_momentum", "kg*m^2/s", "kg*m^2/s"},
      {"centroidal_angular_momentum_jacobian", "kg*m^2", ""},
      {"contact_positions", "m", "m"},
      {"contact_jacobian", "m/rad", ""},
      {"contact_bias", "m/s^2", "m/s^2"},
      {"actuation_matrix", "1", "1"},
      {"reduced_mass_matrix", "kg*m^2", ""},
      {"reduced_bias", "N*m", ""},
      {"reduced_com_jacobian", "m/rad", ""},
      {"reduced_com_bias", "m/s^2", "m/s^2"},
  };
  for (const auto& u : kUnits)
    if (name == u.name) return all_rad ? u.rad : u.any;
  return "";
}

void add_kernel(KernelSet& ks, std::string name, std::string doc, matrix value,
                std::vector<std::string> rows, std::vector<std::string> cols, bool uses_qd) {
  ks.available.push_back(name);
  if (!ks.requested.empty() &&
      std::find(ks.requested.begin(), ks.requested.end(), name) == ks.requested.end())
    return;
  Kernel k;
  k.name = std::move(name);
  k.doc = std::move(doc);
  const auto& units = ks.in.q_units;
  k.unit = kernel_unit(k.name, std::all_of(units.begin(), units.end(),
                                         [](const std::string& u) { return u == "rad"; }));
  k.value = std::move(value);
  k.row_names = std::move(rows);
  k.col_names = std::move(cols);
  k.uses_qd = uses_qd;
  ks.kernels.push_back(std::move(k));
  if (ks.on_added) ks.on_added(ks.kernels.back().name);
}

}  // namespace sinew
