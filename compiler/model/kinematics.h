// Vector helpers and tree kinematics used by the builder (build.cpp), the cable geometry
// (cable_geometry.cpp) and the derivation (derive*.cpp). Internal to compiler/model.
// Planar models describe orientation by one angle, spatial ones by 3x3 rotations.
#pragma once

#include "compiler/model/symbolic_model.h"

namespace sinew {

Vec rotate(const GiNaC::ex& angle, const Vec& v);  // planar: counter-clockwise by angle (rad)
// element-wise on vectors of any size (2 or 3)
Vec add(const Vec& a, const Vec& b);
Vec sub(const Vec& a, const Vec& b);
Vec scale(const GiNaC::ex& k, const Vec& a);
GiNaC::ex dot(const Vec& a, const Vec& b);
GiNaC::ex cross(const Vec& a, const Vec& b);  // planar: z component of a x b

// sin(x)^2 -> 1 - cos(x)^2 after expansion, so squared distances between points on
// rotating bodies lose their sin^2 + cos^2 pairs. Only for small polynomial-in-trig terms.
GiNaC::ex simplify_trig(const GiNaC::ex& e);

// Planar: angle of `body` relative to its parent, rad: offset + sign * q (revolute),
// offset + theta (planar_floating), offset (fixed), 0 (prismatic: its offset is a position).
// Origin of `body`'s frame in its parent's frame (folded), m: depends on the body's own
// prismatic or floating coordinates only.
Vec joint_origin(const SymbolicModel& m, int body);

// Spatial: angular velocity Jacobian of `body`'s joint alone, in the body's own frame, 3 x n.
GiNaC::matrix joint_omega_jacobian(const SymbolicModel& m, int body);

GiNaC::ex relative_angle(const SymbolicModel& m, int body);

// Deepest body that is an ancestor of (or equal to) both a and b; 0 = ground.
int common_ancestor(const Mechanism& mech, int a, int b);

// Planar: angle of `body` relative to `frame`, rad, through their common ancestor.
GiNaC::ex angle_in_frame(const SymbolicModel& m, int body, int frame);

// Spatial: rotation of `body`'s frame relative to `frame`'s (columns: body axes in frame),
// through their common ancestor, so it only contains the joints between the two.
GiNaC::matrix rotation_in_frame(const SymbolicModel& m, int body, int frame);

// Value of e at the mechanism's reference configuration and the parameter defaults.
// Throws UserError (naming `element`) when e is not a finite number there.
double at_reference(const SymbolicModel& m, const GiNaC::ex& e, const std::string& element = {});

// Fills joint_rotation, body_angle / body_rotation, body_origin, body_com, omega_jacobian,
// point_world, pulley_world. Needs m.mech, m.q, m.fold.
void build_kinematics(SymbolicModel& m);

}  // namespace sinew
