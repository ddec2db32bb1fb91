// derive: SymbolicModel -> KernelSet (the named outputs of a model).
//
// Kernels, with n = nq, nc cables in spec order and d = 2 (planar) or 3 (spatial):
//   potential 1x1, potential_gradient nx1, potential_hessian nxn,
//   cable_lengths ncx1, cable_length_jacobian ncxn, cable_length_hessian (nc*n)xn,
//   cable_tensions ncx1, com dx1, com_jacobian dxn,
//   static_residual nx1, static_residual_jacobian nxn, static_residual_dp nxnp (np > 0),
//   joint_positions, point_positions, pulley_centers, cable_segments (drawing);
// with dynamics (SymbolicModel::dynamics): kinetic_energy, mass_matrix, gravity, bias,
//   coriolis_matrix, com_velocity, com_bias, angular_momentum(_jacobian),
//   centroidal_angular_momentum(_jacobian);
// with loops: constraints, constraint_jacobian, constraint_bias; with contacts:
//   contact_positions, contact_jacobian, contact_bias; with actuated coordinates:
//   actuation_matrix. Shapes and conventions: docs/dynamics.md.
#pragma once

#include <functional>
#include <string>

#include "compiler/model/kernel_set.h"
#include "compiler/model/symbolic_model.h"

namespace sinew {

// on_kernel (may be empty) is called with each kernel's name as soon as its value is derived,
// in the order of the list above: the only progress there is inside this one call.
KernelSet derive_kernels(const SymbolicModel& m,
                         const std::function<void(const std::string&)>& on_kernel = {});

}  // namespace sinew
