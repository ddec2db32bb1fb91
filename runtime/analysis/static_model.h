// StaticModel: a KernelModel seen through the kernels of a planar static model (potential,
// cable lengths and their derivatives, static residual, centre of mass), plus the meta the
// kernels cannot carry (cable names and kinds, the support interval). Kernel ids and the
// parameter slots of cable forces / active flags are resolved once, at construction.
//
// Kernel parameter vector p = [spec parameters..., F_<cable> for each inextensible cable,
// active_<cable> for each elastic cable] (see docs/solvers.md).
#pragma once

#include <Eigen/Dense>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "runtime/kernel_model.h"

namespace sinew {

// Cables in spec order (the order of the rows of cable_lengths), the support interval and
// where each cable's force or switch sits in p. static_model_info(model) reads them from the
// model's ABI description; hand-written models fill them in.
struct StaticModelInfo {
  std::vector<std::string> cable_names;
  std::vector<bool> inextensible;                // else elastic
  std::vector<bool> tension_only;                // a slack cable pushes nothing
  // [x_min, x_max] of the ground support at the parameter defaults, m (the analyses read it
  // through StaticModel::support(p), which evaluates the model's support_interval kernel)
  std::optional<std::array<double, 2>> support_x;
  // index in p of F_<cable> (inextensible) or active_<cable> (elastic); empty: found by
  // those names (hand-written models)
  std::vector<int> cable_params;
  // The joints' ranges (the spec's `range:`), nq each, rad or m, -inf / +inf where a
  // coordinate has none; empty: no ranges. The NLPs over q take them as bounds. The ABI does
  // not carry them: add_joint_ranges (compiler/open_model.h) fills them from the spec.
  Eigen::VectorXd q_lower, q_upper;
};

// The StaticModelInfo a generated model describes (KernelModel::description()).
StaticModelInfo static_model_info(const KernelModel& model);

class StaticModel {
 public:
  // Throws std::runtime_error when a required kernel or a cable parameter (F_<cable>,
  // active_<cable>) is missing, or when kernel shapes disagree with nq and the cable count.
  StaticModel(const KernelModel& model, StaticModelInfo info);

  const KernelModel& kernels() const { return model_; }
  const StaticModelInfo& info() const { return info_; }
  int nq() const { return model_.nq(); }
  int np() const { return model_.np(); }
  int ncables() const { return static_cast<int>(info_.cable_names.size()); }
  // Cable indices (spec order) of the inextensible cables, in spec order.
  const std::vector<int>& inextensible_cables() const { return inext_; }
  // Index in p of F_<cable> (inextensible cable) or active_<cable> (elastic cable).
  int cable_param(int cable) const { return param_[cable]; }
  // Cable index by name; throws std::invalid_argument listing the known cables.
  int cable(const std::string& name) const;
  // Parameter index by name; throws std::invalid_argument listing the known parameters.
  int param(const std::string& name) const;
  bool has_residual_dp() const { return k_residual_dp_ >= 0; }
  // The ground support [x_min, x_max] at p (np), m: the support_interval kernel (a function
  // of the parameters) when the model has one, else info().support_x; empty: no support.
  std::optional<std::array<double, 2>> support(const Eigen::VectorXd& p) const;

  // All take q (nq) and p (np). Units: q in rad or m, lengths in m, forces in N.
  double potential(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;           // J
  Eigen::VectorXd potential_gradient(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::MatrixXd potential_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::VectorXd cable_lengths(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;  // nc
  Eigen::MatrixXd cable_length_jacobian(const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& p) const;  // nc x nq
  // (nc*nq) x nq: block i (rows i*nq ..) is the Hessian of l_i.
  Eigen::MatrixXd cable_length_hessian(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::VectorXd cable_tensions(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;  // nc
  Eigen::Vector2d com(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;  // m
  Eigen::VectorXd static_residual(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  Eigen::MatrixXd static_residual_jacobian(const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& p) const;  // nq x nq
  // nq x np; throws std::runtime_error when the model has no static_residual_dp kernel.
  Eigen::MatrixXd static_residual_dp(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;
  // d l / d p_j (nc): the model's cable_length_dp kernel (nc x np) when it has one, else a
  // central difference of cable_lengths (relative step 1e-6, error ~1e-10 of the lengths).
  Eigen::VectorXd cable_lengths_dparam(const Eigen::VectorXd& q, const Eigen::VectorXd& p,
                                       int j) const;

  // The same kernels for the solvers' inner loops, written into the caller's workspace:
  // q (nq) and p (np) as arrays, out sized as the kernel (matrices row-major, as the
  // kernels write them). They check nothing and allocate nothing. A model without cables
  // leaves out untouched in the cable kernels.
  void potential_gradient(const double* q, const double* p, double* out) const;  // nq
  void potential_hessian(const double* q, const double* p, double* out) const;   // nq x nq
  void cable_lengths(const double* q, const double* p, double* out) const;       // nc
  void cable_length_jacobian(const double* q, const double* p, double* out) const;  // nc x nq
  void static_residual(const double* q, const double* p, double* out) const;     // nq
  void static_residual_jacobian(const double* q, const double* p, double* out) const;  // nq x nq

 private:
  Eigen::MatrixXd eval(int kernel, const Eigen::VectorXd& q, const Eigen::VectorXd& p) const;

  const KernelModel& model_;
  StaticModelInfo info_;
  std::vector<int> inext_, param_;
  int k_U_, k_grad_, k_hess_, k_len_ = -1, k_len_jac_ = -1, k_len_hess_ = -1, k_tension_ = -1,
      k_com_, k_residual_, k_residual_jac_, k_residual_dp_, k_len_dp_, k_support_ = -1;
};

}  // namespace sinew
