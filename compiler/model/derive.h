// derive: SymbolicModel -> KernelSet (the named outputs of a static model).
//
// Kernels, with n = nq and nc cables in spec order:
//   potential 1x1, potential_gradient nx1, potential_hessian nxn,
//   cable_lengths ncx1, cable_length_jacobian ncxn, cable_length_hessian (nc*n)xn,
//   cable_tensions ncx1, com 2x1, com_jacobian 2xn,
//   static_residual nx1, static_residual_jacobian nxn, static_residual_dp nxnp (np > 0),
//   joint_positions, point_positions, pulley_centers, cable_segments (drawing).
#pragma once

#include "compiler/model/kernel_set.h"
#include "compiler/model/symbolic_model.h"

namespace sinew {

KernelSet derive_kernels(const SymbolicModel& m);

}  // namespace sinew
