// DynamicModel: a KernelModel seen through the kernels of its rigid-body dynamics, with the
// kernel ids resolved and the shapes checked once, at construction (like StaticModel).
//
//   M(q) qdd + h(q, qd) = tau + J^T lambda,   h = C(q, qd) qd + dU/dq
//
// Kernels (all evaluated as f(q, qd, p); n = nq, m loop rows, nc contact points, dim = 2
// in the plane): mass_matrix n x n and bias n x 1 are required; kinetic_energy 1x1,
// potential 1x1, gravity n x 1, coriolis_matrix n x n, actuation_matrix n x na are optional;
// the loop group constraints m x 1, constraint_jacobian m x n, constraint_bias m x 1
// (= Jdot qd) and the contact group contact_positions nc x dim, contact_jacobian
// (dim nc) x n (rows: contact 0 x, y, contact 1 x, y, ...), contact_bias (dim nc) x 1 come
// complete or not at all. Ground: the plane {last coordinate = 0}, normal +y (planar).
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

#include "runtime/kernel_model.h"

namespace sinew {

// What the kernels cannot carry; filled by the caller (JSON sidecar) or left default.
struct DynamicModelInfo {
  int contact_dim = 2;                       // 2: planar (x, y); 3: spatial (x, y, z)
  std::vector<std::string> contact_names;    // rows of contact_positions; empty: "contact 0"..
  std::vector<std::string> constraint_names; // rows of constraints; empty: "Phi[0]"..
};

// The DynamicModelInfo a generated model describes (KernelModel::description()): its
// dimension, contact names and loop-closure rows.
DynamicModelInfo dynamic_model_info(const KernelModel& model);


// The contact points held on the ground in a phase: indices into the rows of
// contact_positions, in the order their forces are reported. Flat foot = {heel, toe},
// heel / toe phases = {heel} / {toe}.
struct ContactSet {
  std::vector<int> active;
  bool contains(int contact) const;
};

// A contact's force (or impulse) from the ground on the mechanism, world frame.
struct ContactForce {
  int contact = -1;
  Eigen::VectorXd force;       // dim: N (forces) or N s (impulses)
  double normal = 0;           // force[dim - 1]: > 0 is compressive (the ground pushes up)
  Eigen::VectorXd tangential;  // force.head(dim - 1)
};

// The constraints of a phase stacked into one system: the loop rows first (all of them),
// then dim rows per active contact, in ContactSet order, then one row e_i per coordinate
// held on a joint stop (qd_i = 0, bias 0; the simulator's unilateral joint stops).
struct ConstraintStack {
  Eigen::MatrixXd J;     // k x n
  Eigen::VectorXd bias;  // k: Jdot qd, m/s^2 or rad/s^2
  int loop_rows = 0;
  std::vector<int> contacts;
  std::vector<int> coordinates;  // held coordinates, after the contact rows
  int coordinate_row(int k) const;  // row of coordinates[k]
  int rows() const { return static_cast<int>(J.rows()); }
};

class DynamicModel {
 public:
  // Throws std::runtime_error naming the kernel when mass_matrix or bias is missing, a
  // kernel's shape disagrees with nq / the others of its group, or a group is incomplete.
  explicit DynamicModel(const KernelModel& model, DynamicModelInfo info = {});

  const KernelModel& kernels() const { return model_; }
  int nq() const { return model_.nq(); }
  int np() const { return model_.np(); }
  int nloop_rows() const { return m_; }
  int ncontacts() const { return nc_; }
  int contact_dim() const { return info_.contact_dim; }
  int nactuators() const { return na_; }  // columns of actuation_matrix; 0 without it
  bool has_potential() const { return k_U_ >= 0; }
  bool has_actuation_matrix() const { return k_B_ >= 0; }
  bool has_coriolis_matrix() const { return k_C_ >= 0; }
  bool has_gravity() const { return k_G_ >= 0; }
  // The model's parameter defaults, the p to use unless overridden.
  Eigen::VectorXd default_params() const;
  const std::string& contact_name(int contact) const { return contact_names_.at(contact); }
  const std::string& constraint_name(int row) const { return constraint_names_.at(row); }
  // Contact index by name; throws std::invalid_argument listing the known contacts.
  int contact(const std::string& name) const;
  // Coordinate index by name; throws std::invalid_argument listing the coordinates.
  int coordinate(const std::string& name) const;

  // q: n (rad or m), qd: n, p: np. Units SI: kg, kg m^2, N, N m, J, m.
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::VectorXd bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                       const Eigen::VectorXd& p) const;
  // kinetic_energy kernel, or qd^T M qd / 2 without it.
  double kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd& p) const;
  // NaN when the model has no potential kernel.
  double potential(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  // These throw std::runtime_error when the model lacks the kernel.
  Eigen::VectorXd gravity(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::MatrixXd coriolis_matrix(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& p) const;
  Eigen::MatrixXd actuation_matrix(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  // Loop closures (empty, 0 x n and empty without loops).
  Eigen::VectorXd constraints(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::MatrixXd constraint_jacobian(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::VectorXd constraint_bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                  const Eigen::VectorXd& p) const;
  // Contact points: nc x dim positions (m), (dim nc) x n Jacobian, (dim nc) bias.
  Eigen::MatrixXd contact_positions(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::MatrixXd contact_jacobian(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::VectorXd contact_bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                               const Eigen::VectorXd& p) const;

  // Throws std::invalid_argument for an index out of range or listed twice.
  void check(const ContactSet& contacts) const;
  // Loops plus the active contacts plus the held coordinates (indices < nq, each once); qd
  // may be empty (bias left empty then).
  ConstraintStack stack(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                        const Eigen::VectorXd& p, const ContactSet& contacts,
                        const std::vector<int>& held_coordinates = {}) const;
  // Splits the multipliers of a stack into loop forces (m) and per-contact forces.
  void split(const ConstraintStack& stack, const Eigen::VectorXd& multipliers,
             Eigen::VectorXd& loop_forces, std::vector<ContactForce>& contact_forces) const;

 private:
  Eigen::MatrixXd eval(int kernel, const Eigen::VectorXd& q, const Eigen::VectorXd* qd,
                       const Eigen::VectorXd& p) const;

  const KernelModel& model_;
  DynamicModelInfo info_;
  std::vector<std::string> contact_names_, constraint_names_;
  int m_ = 0, nc_ = 0, na_ = 0;
  int k_M_, k_h_, k_T_, k_U_, k_G_, k_C_, k_B_, k_phi_ = -1, k_phi_J_ = -1, k_phi_b_ = -1,
      k_cp_ = -1, k_cJ_ = -1, k_cb_ = -1;
};

}  // namespace sinew
