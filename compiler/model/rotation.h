// Exact 3x3 rotations for spatial kinematics (GiNaC expressions, nothing numeric).
// Internal to compiler/model.
#pragma once

#include <ginac/ginac.h>

#include "compiler/mechanism/mechanism.h"

namespace sinew {

GiNaC::matrix identity3();

// Rotation by `angle` (rad, right-handed) about the unit vector `axis` (Rodrigues:
// c I + s [a]x + (1 - c) a a^T). The axis must be of unit length; it is not normalised.
GiNaC::matrix axis_angle(const Vec& axis, const GiNaC::ex& angle);

// Rotation about coordinate axis 0 (x), 1 (y) or 2 (z) by `angle`, rad.
GiNaC::matrix elementary_rotation(int axis, const GiNaC::ex& angle);

Vec mul(const GiNaC::matrix& r, const Vec& v);                                 // r v
Vec mul_transposed(const GiNaC::matrix& r, const Vec& v);                      // r^T v
GiNaC::matrix mul_transposed(const GiNaC::matrix& a, const GiNaC::matrix& b);  // a^T b
Vec cross3(const Vec& a, const Vec& b);

// vector part of a rotation, 1/2 vee(r - r^T) = sin(angle) * axis: zero at the identity
Vec rotation_vector_part(const GiNaC::matrix& r);

}  // namespace sinew
