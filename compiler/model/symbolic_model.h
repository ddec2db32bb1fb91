// SymbolicModel: the mechanism as GiNaC expressions of the coordinates q and the kernel
// parameters p. Stage 3 of the pipeline (build); derive (derive.h) turns it into a
// KernelSet. Everything here is geometry, velocity Jacobians and energy; derive differentiates.
//
// Parameter treatment: a spec parameter either folds to its number before anything is
// derived, or stays a symbol and becomes a kernel input (ParameterMode). Folding happens
// once, on the Mechanism's expressions, so no derived expression ever carries a folded
// parameter.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "compiler/mechanism/mechanism.h"

namespace sinew {

enum class ParameterMode {
  Spec,      // as the spec says (symbolic: true -> input), the default
  Symbolic,  // every spec parameter is an input (e.g. for design studies, benchmarks)
  Folded,    // every spec parameter folds to its number (smallest kernels)
};

// Whether derive emits the dynamics kernels (mass_matrix, bias, ...; docs/dynamics.md).
// They need a body with mass. Auto emits them when the mechanism also declares something
// only a dynamic model uses (spatial, loops, contacts, actuated coordinates, floating
// joints), so the static v1 specs keep exactly their kernels.
enum class DynamicsMode { Auto, On, Off };

// How derive obtains M, G, h, T and C (docs/dynamics.md). Recursive: composite-rigid-body
// and Newton-Euler recursions (O(n^2) and O(n) operations for a chain; the default).
// Lagrangian: Jacobians of the world positions and derivatives of T (O(n^3) and more), kept
// as the independent check of the recursive kernels.
enum class DynamicsFormulation { Recursive, Lagrangian };

struct BuildOptions {
  ParameterMode parameters = ParameterMode::Spec;
  DynamicsMode dynamics = DynamicsMode::Auto;
  // With dynamics: also the derivatives an optimiser of trajectories needs (bias_dq,
  // bias_dqd, mass_matrix_dq, constraint_jacobian_dq; docs/dynamics.md). Off by default:
  // they are several times the size of the rest.
  bool nlp_derivatives = false;
  DynamicsFormulation formulation = DynamicsFormulation::Recursive;
  // Only these kernels (by name; empty: all). Derive skips the work of the others where it
  // is separable (the Hessians, the momentum kernels); an unknown name is a UserError.
  std::vector<std::string> kernels;
};

// One straight piece of a cable between two consecutive path elements.
struct CableSegment {
  GiNaC::ex length;     // tangent length sqrt(d^2 - (rho_a - rho_b)^2), m
  GiNaC::ex direction;  // world angle of the segment (continuous in q, no atan2 cut near
                        // the reference configuration), rad
  Vec start, end;       // world tangent points, m (for drawing)
};

// With lift-off (a wrap: when_touching in the path) every quantity is the sum over the
// candidate paths of its 0/1 condition times the candidate's value (cable_geometry.cpp).
struct CableGeometry {
  // one per pair of consecutive path elements; under lift-off the piece leaving element k
  // on the active path (a point where the cable has left pulley k)
  std::vector<CableSegment> segments;
  std::vector<GiNaC::ex> wraps;        // per path element: r * wrap angle (0 at the ends), m
  // per path element: wrap angle, rad (0 at attachments). A pulley the cable has left gets
  // the angle it would have if laid over it, <= 0: positive exactly while touching.
  std::vector<GiNaC::ex> wrap_angles;
  std::vector<double> reference_wrap;  // wrap angle at reference_q, rad (report/checks)
  GiNaC::ex length;                    // total length l(q), m
  bool lift_off = false;               // some wrap is when_touching
  GiNaC::ex states = 1;                // sum of the candidates' conditions: 1 (a check)
};

// A body's mass properties with the spec parameters folded (SymbolicModel::body_inertia).
struct BodyInertia {
  GiNaC::ex mass = 0;     // kg
  Vec com;                // centre of mass in the body frame, m (dim entries)
  GiNaC::matrix inertia;  // about the centre of mass, body axes: 1x1 (planar) or 3x3, kg m^2
  bool massless() const { return mass.is_zero() && inertia.is_zero_matrix(); }
};

struct SymbolicModel {
  const Mechanism* mech = nullptr;  // not owned; outlives the model
  std::vector<GiNaC::symbol> q;     // one per Mechanism::coords
  std::vector<GiNaC::symbol> qd;
  // kernel parameter vector: symbolic spec parameters (spec order), then F_<cable> of each
  // inextensible cable, then active_<cable> of each elastic cable
  std::vector<GiNaC::symbol> p;
  std::vector<std::string> p_names, p_units;
  std::vector<double> p_defaults;
  GiNaC::exmap fold;  // folded spec parameter -> number

  bool dynamics = false;           // derive emits the dynamics kernels (BuildOptions)
  bool nlp_derivatives = false;    // and their q, qd derivatives (BuildOptions)
  bool recursive_dynamics = true;  // DynamicsFormulation::Recursive
  // BuildOptions::kernels: the request derive computes the closure of (kernel_table.h)
  std::vector<std::string> kernels;

  // The spec numbers the derivation reads, folded here once (fold applied), so that derive
  // never substitutes into the Mechanism's expressions itself.
  std::vector<BodyInertia> body_inertia;   // per body; entry 0 (the ground) is massless
  Vec gravity;                             // world acceleration of gravity, m/s^2 (dim entries)
  std::vector<GiNaC::ex> pulley_radius;    // Mechanism::pulleys order, m
  std::vector<GiNaC::ex> support_x;        // the ground support [x_min, x_max], m; or empty
  std::vector<GiNaC::ex> loop_angle_offset;  // Mechanism::loops order, rad
  std::vector<GiNaC::ex> program;          // per coordinate: q(t) if prescribed, else 0

  std::vector<GiNaC::ex> body_angle;          // planar: world angle of each body frame, rad
  std::vector<GiNaC::matrix> joint_rotation;  // spatial: body frame in its parent's, 3x3
  std::vector<GiNaC::matrix> body_rotation;   // spatial: body frame in the world, 3x3
  std::vector<Vec> body_origin;               // world origin of each body frame, m
  std::vector<Vec> body_com;                  // world centre of mass of each body, m
  // angular velocity Jacobian of each body, omega = J qd: planar 1 x n (rad/s per unit
  // qd); spatial 3 x n with omega in the body's own frame (where its inertia is constant)
  std::vector<GiNaC::matrix> omega_jacobian;
  std::vector<Vec> point_world;            // Mechanism::points in the world, m
  std::vector<Vec> pulley_world;           // pulley centres in the world, m
  std::vector<CableGeometry> cables;       // Mechanism::cables order
  std::vector<GiNaC::ex> cable_tension;    // N: elastic active*K*(l-l_v); inextensible F_<cable>
  std::vector<GiNaC::symbol> cable_force;  // F_<cable> (inextensible) or active_<cable>
  Vec com;                                 // total centre of mass, world, m
  GiNaC::ex total_mass;
  GiNaC::ex potential;          // gravity + elastic cables + springs, J
  GiNaC::ex gravity_potential;  // the gravity part of potential, J
};

// Mechanism -> SymbolicModel. Throws UserError for specs the builder cannot model (e.g.
// cables or pulleys in a spatial model, a cable whose geometry is infeasible at the
// reference configuration).
SymbolicModel build_model(const Mechanism& mech, const BuildOptions& opt = {});

// The kernel parameters build_model makes (SymbolicModel::p_names, in that order) without
// building the model: the spec parameters that stay inputs under `mode`, F_<cable> or
// active_<cable> per cable, then t for prescribed motions.
std::vector<std::string> kernel_parameter_names(const Mechanism& mech,
                                                ParameterMode mode = ParameterMode::Spec);

// Position of a point given in `body`'s frame, expressed in `frame`'s frame, m (dim
// entries). Walks the tree through the common ancestor with relative joint transforms, so
// the expression only contains the coordinates between the two bodies (frame 0 = world).
Vec point_in_frame(const SymbolicModel& m, int body, const Vec& at, int frame);

}  // namespace sinew
