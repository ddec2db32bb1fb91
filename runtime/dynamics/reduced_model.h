// ReducedModel: the reduced (rheonomic) equations of a model with prescribed coordinates
// (docs/spec.md "Prescribed coordinates", docs/dynamics.md), as a vector field of the free
// coordinates. With R the unactuated coordinates (rows), F the free ones, P the prescribed:
//
//   reduced_mass_matrix(q, p) qdd_F + reduced_bias(q, qd, p) = 0,   t = p[np-1]
//
// so qdd_F = -M_RF^-1 b and, for the variational equations, its derivatives in q_F, qd_F
// from reduced_mass_matrix_dq, reduced_bias_dq and reduced_bias_dqd. The prescribed slots of
// q and qd are filled from prescribed_motion so that every other kernel can be evaluated on
// the same state.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <vector>

#include "runtime/analysis/periodic_orbit.h"
#include "runtime/kernel_model.h"

namespace sinew {

class ReducedModel {
 public:
  // free: indices of the free coordinates in q (in coordinate order), prescribed: the
  // others. Throws std::runtime_error when a reduced kernel is missing or has another shape.
  ReducedModel(const KernelModel& k, std::vector<int> free, std::vector<int> prescribed);

  int nf() const { return static_cast<int>(free_.size()); }
  int time_param() const { return k_.np() - 1; }
  const KernelModel& kernels() const { return k_; }

  // q, qd of all coordinates at time t (p[np-1] is set to t in `p`)
  void full_state(double t, const Eigen::VectorXd& qf, const Eigen::VectorXd& qdf,
                  Eigen::VectorXd& p, Eigen::VectorXd& q, Eigen::VectorXd& qd) const;

  // qdd_F at (t, q_F, qd_F); with dq, dqd not null also d qdd_F / d q_F and / d qd_F.
  // False when M_RF is singular there.
  bool acceleration(double t, const Eigen::VectorXd& qf, const Eigen::VectorXd& qdf,
                    Eigen::VectorXd p, Eigen::VectorXd& qdd, Eigen::MatrixXd* dq = nullptr,
                    Eigen::MatrixXd* dqd = nullptr) const;

  // x = (q_F, qd_F) -> x' = (qd_F, qdd_F) with its Jacobian, p(t) from `params` (so that
  // the caller can switch parameters between parts of a period, e.g. the support foot).
  // params(t, p) sets every entry of p (np() of them; p arrives with unspecified values).
  // The field's evaluation allocates nothing after its first call on a thread.
  VectorField field(std::function<void(double t, Eigen::VectorXd& p)> params,
                    std::vector<double> breaks = {}) const;

  // centre of mass acceleration (world, m/s^2) at qdd_F: the resultant of the ground forces
  // is the total mass times (this - gravity)
  Eigen::VectorXd com_acceleration(double t, const Eigen::VectorXd& qf,
                                   const Eigen::VectorXd& qdf, const Eigen::VectorXd& qddf,
                                   Eigen::VectorXd p) const;
  // rate of the angular momentum about the world origin (world frame, N m) at qddf, the
  // prescribed coordinates moving by their program: the moment of the external forces
  // about the origin. Throws std::runtime_error when the model has no
  // angular_momentum_jacobian / angular_momentum_bias kernels.
  Eigen::VectorXd angular_momentum_rate(double t, const Eigen::VectorXd& qf,
                                        const Eigen::VectorXd& qdf,
                                        const Eigen::VectorXd& qddf, Eigen::VectorXd p) const;

 private:
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  RowMat eval(int id, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
              const Eigen::VectorXd& p) const;
  struct Scratch;  // reduced_model.cpp
  static Scratch& scratch();  // this thread's
  // qdd_F (and with `derivatives` d qdd_F / d (q_F, qd_F)) into s from s.p, time t
  bool solve(double t, const double* qf, const double* qdf, bool derivatives,
             Scratch& s) const;
  const KernelModel& k_;
  std::vector<int> free_, prescribed_;
  int motion_, mass_, bias_, bias_dq_, bias_dqd_, mass_dq_, com_jac_, com_bias_;
};

}  // namespace sinew
