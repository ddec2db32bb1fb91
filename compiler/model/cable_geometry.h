// Planar cable (belt) geometry: tangent segments, wrap arcs, winding sides. See the file
// comment of cable_geometry.cpp for the formulas and the continuity argument.
#pragma once

#include "compiler/model/symbolic_model.h"

namespace sinew {

// Length, segments and wraps of one cable. Needs kinematics built (body_angle). Throws
// UserError when the geometry is infeasible at the reference configuration.
CableGeometry build_cable(const SymbolicModel& m, const Cable& cable);

}  // namespace sinew
