// Mechanism: the resolved, checked model of a spec. Stage 2 of the pipeline
//   SpecDoc --resolve--> Mechanism --build--> SymbolicModel --derive--> KernelSet --emit--> C++
//
// Names are resolved to integer ids exactly once (in resolve); every object keeps the spec
// location it came from so later stages can still report "cable 'long' at quail.yaml:40:5".
// Quantities are GiNaC expressions in the parameter symbols (spec values may be expressions
// such as 0.75*r_c). Lengths in metres, angles in radians, masses in kg, forces in N,
// unless the spec says otherwise in a parameter's `unit`.
//
// The data model is dimension-agnostic: vectors hold `dim` entries (2 for planar models,
// 3 for spatial ones) and joints carry a type and an axis, so 3D and prismatic joints fit
// without changing the structures; the v1 builder implements planar revolute joints.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <string>
#include <vector>

#include "compiler/diagnostics.h"

namespace sinew {

using Vec = std::vector<GiNaC::ex>;  // size == Mechanism::dim

struct Parameter {
  std::string name;
  GiNaC::symbol sym;        // the symbol every expression of the spec uses
  GiNaC::ex definition;     // numeric, or an expression of *earlier* parameters
  double value = 0;         // numeric value of definition at the defaults
  bool symbolic = false;    // true: stays a symbol and becomes a kernel input p[i]
  std::string unit;         // free text, e.g. "N/m"; empty when not given
  std::string doc;
  SourceLoc loc;
};

// Revolute/Prismatic: 1 coordinate. PlanarFloating (planar only): x, y, theta of the body
// frame in the parent frame, 3 coordinates. Free (spatial only): x, y, z then Z-Y-X Euler
// angles (yaw, pitch, roll) of the body frame in the parent frame, 6 coordinates.
enum class JointType { Revolute, Prismatic, Fixed, PlanarFloating, Free };

// number of generalized coordinates a joint type adds
inline int joint_dofs(JointType t) {
  switch (t) {
    case JointType::Revolute:
    case JointType::Prismatic: return 1;
    case JointType::Fixed: return 0;
    case JointType::PlanarFloating: return 3;
    case JointType::Free: return 6;
  }
  return 0;
}

struct Joint {
  std::string name;          // also the generalized coordinate's name (q1, knee, ...)
  JointType type = JointType::Revolute;
  int parent = 0;            // body id; 0 is ground
  Vec at;                    // joint origin in the parent's frame
  Vec axis;                  // rotation/translation axis in the parent's frame (3D); planar:
                             // {0,0,+1} or {0,0,-1}; sign flips the coordinate's direction
  GiNaC::ex offset = 0;      // body angle (or position) = offset + q at q = 0
  // spatial only (the spec's `rotation:`): orientation of the body frame in the parent
  // frame at q = 0, 3x3 orthonormal, v_parent = rotation * v_body. The joint motion acts in
  // the parent frame on top of it: revolute R = Rot(axis, offset + q) * rotation. Identity
  // when not given, for floating joints and in planar models.
  GiNaC::matrix rotation{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  int coord = -1;            // index of its first coordinate in Mechanism::coords (it owns
                             // joint_dofs(type) consecutive ones); -1 for fixed joints
  SourceLoc loc;
};

// Planar inertia is a scalar about the centre of mass (izz); spatial is 3x3 about the CoM
// in the body frame. Point masses have zero inertia.
struct Body {
  std::string name;
  int id = 0;
  Joint joint;               // the joint connecting this body to joint.parent
  GiNaC::ex mass = 0;
  Vec com;                   // centre of mass in the body frame
  GiNaC::matrix inertia;     // 1x1 (planar) or 3x3 (spatial), about the com
  SourceLoc loc;
};

struct Point {
  std::string name;          // unique over the mechanism; referenced as "point: name"
  int body = 0;
  Vec at;                    // in the body frame
  SourceLoc loc;
};

struct Pulley {
  std::string name;
  int body = 0;
  Vec center;                // in the body frame
  GiNaC::ex radius;          // > 0 (checked at the defaults)
  SourceLoc loc;
};

// Side of the pulley centre the cable passes on, looking along the cable from its first
// path element to its last. For an upright leg with the cable running upwards, "right"
// is the +x side. right = the cable turns counter-clockwise around the centre.
enum class Side { Left, Right };

// Whether a wrap may leave its pulley. WhenTouching: the cable touches the pulley only while
// its wrap angle is positive; otherwise that part of the path is the straight segment past
// it. Always: the cable follows the arc for any wrap angle, negative ones included (the
// linear wrap terms of the papers' models).
enum class WrapMode { WhenTouching, Always };

struct PathElement {
  enum class Kind { Attach, Wrap };
  Kind kind = Kind::Attach;
  int body = 0;              // Attach: body the end is fixed to
  Vec at;                    // Attach: point in that body's frame
  std::string point;         // Attach: named point it came from, if any
  int pulley = -1;           // Wrap: pulley id
  Side side = Side::Right;   // Wrap
  WrapMode wrap = WrapMode::WhenTouching;  // Wrap
  SourceLoc loc;
};

enum class CableModel { Inextensible, Elastic };

struct Cable {
  std::string name;
  std::vector<PathElement> path;  // Attach, Wrap..., Attach
  CableModel model = CableModel::Inextensible;
  GiNaC::ex stiffness = 0;        // Elastic: N/m
  GiNaC::ex rest_length = 0;      // Elastic: m, the unloaded length l_v
  bool tension_only = true;       // Elastic: a slack cable pushes nothing
  SourceLoc loc;
};

struct PointRef {
  int body = 0;
  Vec at;
  std::string point;              // named point it came from, if any
  SourceLoc loc;
};

// A linear motor (actuator) between a point of one body and a point of another: length
// L(q) = |to - from|, and a force F > 0 extends it, acting on the mechanism as the
// generalized force tau = (dL/dq)^T F (virtual work). A motor across one joint is
// mono-articular, across two bi-articular; its attachment coordinates may be symbolic
// parameters (design variables).
struct Motor {
  std::string name;
  PointRef from, to;  // e.g. the distal and the proximal attachment
  SourceLoc loc;
};

// A linear spring between two points: U = 1/2 k (|b - a| - rest)^2.
struct Spring {
  std::string name;
  PointRef from, to;
  GiNaC::ex stiffness = 0;
  GiNaC::ex rest_length = 0;
  SourceLoc loc;
};

// A closed kinematic loop: point a (on one body) and point b (on another) coincide, and with
// `orientation` the two bodies keep their relative angle (planar: 1 equation; spatial: 3).
// Planar: 2 (+1) constraint equations Phi(q) = 0; spatial: 3 (+3).
struct Loop {
  std::string name;
  PointRef a, b;
  bool orientation = false;
  GiNaC::ex angle_offset = 0;     // planar, with orientation: theta_b - theta_a = angle_offset
  SourceLoc loc;
};

// A point that can touch the ground plane (planar: y = 0; spatial: z = 0), e.g. heel, toe.
// When in contact it is held by a unilateral constraint (normal force >= 0) and friction.
struct Contact {
  std::string name;
  PointRef point;
  SourceLoc loc;
};

struct Coordinate {
  std::string name;
  int body = 0;                   // body whose joint this coordinate drives
  std::string unit;               // "rad" or "m"
  SourceLoc loc;
  bool actuated = false;          // a joint actuator applies a generalized force here
  // the joint's range for this coordinate (spec 'range'), rad or m; none: unbounded
  bool has_range = false;
  double range_lo = 0, range_hi = 0;
  SourceLoc range_loc;
  // Rheonomic coordinate (the joint's `prescribed:`): q(t) is this expression of the time
  // symbol Mechanism::time and the parameters; empty (is_zero() and !prescribed) otherwise.
  // Whether the program is driven (actuated) or must be met by the free coordinates
  // (unactuated) decides which equations the reduced model keeps (docs/spec.md).
  bool prescribed = false;
  GiNaC::ex program = 0;          // q(t), rad or m
  // What the simulator does when the coordinate reaches an end of its range (the joint's
  // 'stops'): None ends the run there; Plastic and Restitution are impacts, the coordinate
  // held on the stop after a plastic one (docs/spec.md, docs/dynamics_runtime.md).
  enum class Stop { None, Plastic, Restitution } stop = Stop::None;
  double restitution = 0;         // e in [0, 1], Stop::Restitution
};

struct Mechanism {
  std::string name;
  std::string file;               // the spec file it came from
  // FNV-1a 64 of the spec text (runtime/spec_hash.h), then of each --set override
  // ("\n--set name=value", %.17g) when there are any: what sinew_model_info::spec_hash says
  std::string spec_hash;
  int dim = 2;                    // 2: planar (x right, y up); 3: spatial (z up)
  Vec gravity;                    // acceleration vector in the world frame, m/s^2
  std::vector<Parameter> params;  // in spec order
  std::vector<Body> bodies;       // bodies[0] is ground; parents come before children
  std::vector<Coordinate> coords; // generalized coordinates q, in spec order
  std::vector<Point> points;
  std::vector<Pulley> pulleys;
  std::vector<Cable> cables;
  std::vector<Spring> springs;
  std::vector<Loop> loops;
  std::vector<Contact> contacts;
  std::vector<Motor> motors;
  std::vector<GiNaC::ex> support_x; // planar: [x_min, x_max] of the ground support (e.g. the
                                    // toes), for the "CoM over the support" check; may be empty
  std::vector<double> reference_q;  // configuration used to fix branch choices (wrap
                                    // angle offsets, atan2 cuts); zeros if not given
  SourceLoc loc;
  // time, s: the only symbol besides parameters that a `prescribed:` expression may use.
  // Becomes the last kernel parameter p[np-1] ("t") when a coordinate is prescribed.
  GiNaC::symbol time{"t"};

  bool has_prescribed() const {
    for (const Coordinate& c : coords)
      if (c.prescribed) return true;
    return false;
  }

  // numeric value of an expression at the parameter defaults (throws if not numeric)
  double value_of(const GiNaC::ex& e) const;
  // substitution list: every non-symbolic parameter -> its definition, recursively folded
  GiNaC::exmap folding_map() const;
  int find_body(const std::string& name) const;     // -1 if none
  int find_pulley(const std::string& name) const;   // -1 if none
  int find_param(const std::string& name) const;    // -1 if none
};

}  // namespace sinew
