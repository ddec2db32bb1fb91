// The kernels of one of the two bipeds (specs/four_bar_biped.yaml, specs/revolute_knee_biped.yaml)
// as the gait optimisation needs them: the dynamics and contact kernels and their q and qd
// derivatives (`sinew compile --nlp-derivatives`), JIT-compiled from the spec (the committed
// generated/ kernels do not carry the derivative kernels), plus the layout of the legs.
//
// Everything the optimisation differentiates goes through these kernels and the chain rule:
// no finite differences of the problem.
#pragma once

#include <Eigen/Dense>

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runtime/kernel_model.h"

namespace sinew::biped {

using Mat = Eigen::MatrixXd;
using Vec = Eigen::VectorXd;

// One leg: its actuated coordinates (hip, knee motor, ankle), the coordinates its knee loop
// closes (empty for a revolute knee) and its contact points.
struct Leg {
  int hip = -1, knee = -1, ankle = -1;  // knee: alpha_i (four-bar) or knee_i (revolute)
  std::vector<int> passive;              // tibia_i, bar_i (four-bar) or none
  std::vector<int> chain;                // coordinates summed into the foot's absolute angle
  int heel = -1, toe = -1;               // contact indices
};

// A held contact row: (contact index, axis 0 = x, 1 = y).
using ContactRow = std::pair<int, int>;

// Loops (all rows) and some contact rows, evaluated at one state with their derivatives.
// k rows; J_dq has row i*n + c, column m = d J_ic / d q_m (the kernels' layout).
struct Stack {
  Vec phi;        // k: loop residuals, then contact positions (targets not subtracted)
  Mat J;          // k x n
  Mat J_dq;       // k n x n
  Vec bias;       // k: Jdot qd
  Mat bias_dq, bias_dqd;  // k x n
  int rows() const { return static_cast<int>(J.rows()); }
};

class BipedKernels {
 public:
  // spec: path of the biped spec. Throws std::runtime_error when a kernel is missing.
  explicit BipedKernels(const std::string& spec);

  const std::string& name() const { return model_->name(); }
  int n() const { return model_->nq(); }
  int nloop() const { return nloop_; }
  bool four_bar() const { return nloop_ > 0; }
  const Leg& leg(int i) const { return legs_[i]; }
  int coordinate(const std::string& name) const;
  const std::vector<std::string>& q_names() const { return model_->q_names(); }
  // the six actuated coordinates in the order of the torques Gamma: hip_1, knee_1, ankle_1,
  // hip_2, knee_2, ankle_2
  const std::vector<int>& actuated() const { return actuated_; }
  const Mat& B() const { return B_; }  // n x 6, constant (relative joint actuation)
  double total_mass() const { return mass_; }
  double foot_length() const { return foot_length_; }  // toe - heel, m

  Mat mass_matrix(const Vec& q) const;
  Mat mass_matrix_dq(const Vec& q) const;           // n n x n
  Vec bias(const Vec& q, const Vec& qd) const;
  Mat bias_dq(const Vec& q, const Vec& qd) const;   // n x n
  Mat bias_dqd(const Vec& q, const Vec& qd) const;  // n x n
  Mat contact_positions(const Vec& q) const;        // nc x 2
  Mat contact_jacobian(const Vec& q) const;         // 2 nc x n
  Mat com(const Vec& q) const;                      // 2 x 1
  // Loops and the given contact rows. qd may be empty: bias terms left empty.
  Stack stack(const Vec& q, const Vec& qd, const std::vector<ContactRow>& rows,
              bool derivatives) const;
  // the foot's absolute angle (positive: toe up), rad
  double foot_angle(int leg, const Vec& q) const;
  const KernelModel& kernels() const { return *model_; }

 private:
  Mat eval(int k, const Vec& q, const Vec* qd) const;

  std::shared_ptr<KernelModel> model_;
  Leg legs_[2];
  std::vector<int> actuated_;
  Mat B_;
  int nloop_ = 0;
  double mass_ = 0, foot_length_ = 0;
  int kM_, kMdq_, kh_, khdq_, khdqd_, kcp_, kcJ_, kcJdq_, kcb_, kcbdq_, kcbdqd_, kcom_;
  int kphi_ = -1, kJ_ = -1, kJdq_ = -1, kb_ = -1, kbdq_ = -1, kbdqd_ = -1;
};

// d(J v)/dq, k x n, from J_dq (k n x n)
Mat dJv_dq(const Mat& J_dq, int k, int n, const Vec& v);
// d(J^T l)/dq, n x n
Mat dJtl_dq(const Mat& J_dq, int k, int n, const Vec& l);
// d(M a)/dq, n x n, from M_dq (n n x n)
inline Mat dMa_dq(const Mat& M_dq, int n, const Vec& a) { return dJv_dq(M_dq, n, n, a); }

}  // namespace sinew::biped
