// Planar vector helpers and tree kinematics used by the builder (build.cpp) and the cable
// geometry (cable_geometry.cpp). Internal to compiler/model.
#pragma once

#include "compiler/model/symbolic_model.h"

namespace sinew {

Vec rotate(const GiNaC::ex& angle, const Vec& v);  // counter-clockwise by angle (rad)
Vec add(const Vec& a, const Vec& b);
Vec sub(const Vec& a, const Vec& b);
Vec scale(const GiNaC::ex& k, const Vec& a);
GiNaC::ex dot(const Vec& a, const Vec& b);
GiNaC::ex cross(const Vec& a, const Vec& b);  // z component of a x b

// sin(x)^2 -> 1 - cos(x)^2 after expansion, so squared distances between points on
// rotating bodies lose their sin^2 + cos^2 pairs. Only for small polynomial-in-trig terms.
GiNaC::ex simplify_trig(const GiNaC::ex& e);

// Angle of `body` relative to its parent (offset + sign * q for revolute joints), rad.
GiNaC::ex relative_angle(const SymbolicModel& m, int body);

// Value of e at the mechanism's reference configuration and the parameter defaults.
// Throws UserError (naming `element`) when e is not a finite number there.
double at_reference(const SymbolicModel& m, const GiNaC::ex& e, const std::string& element = {});

// Fills body_angle, body_origin, point_world, pulley_world. Needs m.mech, m.q, m.fold.
void build_kinematics(SymbolicModel& m);

}  // namespace sinew
