// DeriveContext: the state of one derivation (derive.cpp). It holds the intermediates that
// several kernels share (gradients, Hessians, the recursive tree, M, h, the Lagrangian
// route, ...), each computed on first use and then kept, so a request computes only what
// the kernels it asks for need. Every intermediate has a name in the intermediate table
// (kernel_table.h); the context refuses to compute one that is outside the closure of the
// request (an internal error: a kernel entry that does not declare what it needs), and
// records the ones it computed, in order (computed(); the tests read it).
// Nothing here outlives derive_kernels: KernelSet and SymbolicModel carry no derive state.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "compiler/model/kernel_set.h"
#include "compiler/model/let.h"
#include "compiler/model/recursive_dynamics.h"
#include "compiler/model/symbolic_model.h"

namespace sinew {

// Lagrangian route (derive_dynamics.cpp): per body what the kinetic energy needs.
struct BodyMotion {
  size_t id = 0;  // body id
  GiNaC::ex mass;
  GiNaC::matrix inertia;  // about the CoM, body frame (planar 1x1)
  GiNaC::matrix jv;       // d x n, world CoM velocity Jacobian
  GiNaC::matrix jw;       // 1 x n (planar) or 3 x n (body frame)
  Vec v, w;               // jv qd, jw qd
};

// T, M and h from the body Jacobians; plain expressions (no temporaries), so they can be
// differentiated further (NLP derivatives, prescribed coordinates)
struct Lagrangian {
  GiNaC::ex kinetic_energy;
  GiNaC::matrix mass_matrix;
  std::vector<GiNaC::ex> bias;
};

// Linear motors (derive_motors.cpp)
struct MotorGeometry {
  std::vector<std::string> names;
  std::vector<GiNaC::ex> length;
  GiNaC::matrix jacobian;  // dL/dq
  GiNaC::matrix ends;      // world positions of from and to
};

// A family of position rows f(q) with J = df/dq and the bias d/dt(J) qd (loops, contacts;
// derive_constraints.cpp)
struct ConstraintRows {
  std::vector<GiNaC::ex> f;
  std::vector<std::string> rows;
  GiNaC::matrix jacobian;
  std::vector<GiNaC::ex> bias;
  GiNaC::matrix positions;         // contacts only: one row per contact point
  std::vector<std::string> names;  // contacts only: the contact names
};

// Momentum of the whole model (derive_dynamics.cpp)
struct Momentum {
  std::vector<GiNaC::ex> com_velocity, angular_momentum, centroidal_angular_momentum;
};

// The reduced (rheonomic) quantities of prescribed coordinates (derive_prescribed.cpp)
struct Reduced {
  std::vector<unsigned> rows, free, prescribed;
  std::vector<std::string> row_names, free_names, prescribed_names;
  GiNaC::matrix motion;     // per prescribed coordinate: e, e', e''
  GiNaC::exmap on_program;  // q_P -> e, qd_P -> e'
  GiNaC::matrix mass_matrix, bias;
};

class DeriveContext {
 public:
  // allowed: the intermediates the request may compute (the closure, kernel_table.h);
  // out: the KernelSet being built (the recursive derivations append its temporaries)
  DeriveContext(const SymbolicModel& m, KernelSet& out, std::set<std::string> allowed);

  const SymbolicModel& m;
  const Mechanism& mech;
  const KernelInputs& in() const { return out_.in; }

  // statics
  const std::vector<GiNaC::ex>& potential_gradient();
  const GiNaC::matrix& potential_hessian();
  const std::vector<std::vector<GiNaC::ex>>& cable_length_gradients();
  const std::vector<GiNaC::matrix>& cable_length_hessians();
  const std::vector<GiNaC::ex>& static_residual();  // dU/dq + sum F_i dl_i/dq
  const GiNaC::matrix& com_jacobian();
  // recursive dynamics (recursive_dynamics.h)
  const std::vector<TreeBody>& rigid_body_tree();
  const CompositeTree& composite_inertias();
  const GiNaC::matrix& crba();
  const std::vector<GiNaC::ex>& recursive_gravity();
  const RneaResult& rnea();
  const GiNaC::matrix& recursive_coriolis();
  // the Lagrangian route (derive_dynamics.cpp)
  const std::vector<BodyMotion>& body_motions();
  const Lagrangian& lagrangian();
  const GiNaC::matrix& christoffel_coriolis();
  const Momentum& momentum();
  // motors, loops, contacts, prescribed coordinates
  const MotorGeometry& motors();
  const ConstraintRows& loops();
  const ConstraintRows& contacts();
  const Reduced& reduced();

  // the intermediates computed so far, in the order they were first asked for
  const std::vector<std::string>& computed() const { return computed_; }

 private:
  // value of slot, computing it (as intermediate `name`) the first time
  template <class T, class F>
  const T& once(std::optional<T>& slot, const char* name, F&& compute);

  KernelSet& out_;
  std::set<std::string> allowed_;
  std::vector<std::string> computed_;
  std::optional<Let> let_;
  Let& let();

  std::optional<std::vector<GiNaC::ex>> grad_u_, residual_;
  std::optional<GiNaC::matrix> hess_u_, com_jac_;
  std::optional<std::vector<std::vector<GiNaC::ex>>> grad_l_;
  std::optional<std::vector<GiNaC::matrix>> hess_l_;
  std::optional<std::vector<TreeBody>> tree_;
  std::optional<CompositeTree> composite_;
  std::optional<GiNaC::matrix> crba_, rec_coriolis_, christoffel_;
  std::optional<std::vector<GiNaC::ex>> rec_gravity_;
  std::optional<RneaResult> rnea_;
  std::optional<std::vector<BodyMotion>> bodies_;
  std::optional<Lagrangian> lagrangian_;
  std::optional<Momentum> momentum_;
  std::optional<MotorGeometry> motors_;
  std::optional<ConstraintRows> loops_, contacts_;
  std::optional<Reduced> reduced_;
};

// The intermediates' derivations outside the recursive ones (their files say what they hold)
std::vector<BodyMotion> body_motions(const SymbolicModel& m);
Lagrangian lagrangian_dynamics(const SymbolicModel& m, const std::vector<BodyMotion>& bodies);
GiNaC::matrix christoffel_coriolis(const SymbolicModel& m, const GiNaC::matrix& mass_matrix);
Momentum momentum(const SymbolicModel& m, const std::vector<BodyMotion>& bodies,
                  const GiNaC::matrix& com_jacobian);
MotorGeometry motor_geometry(const SymbolicModel& m);
ConstraintRows loop_constraints(const SymbolicModel& m);
ConstraintRows contact_points(const SymbolicModel& m);
Reduced reduced_dynamics(const SymbolicModel& m, const std::vector<std::string>& q_names,
                         const GiNaC::matrix& mass_matrix, const std::vector<GiNaC::ex>& bias);

}  // namespace sinew
