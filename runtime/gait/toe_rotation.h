// The underactuated phase of a planar walker rotating about one pinned contact point (a
// stance toe), reduced to one scalar path parameter s (Aoustin & Hamon 2013, eqs 18-29;
// docs/dynamics_runtime.md, "Gait phases").
//
// The independent coordinates q_i (as many as the degrees of freedom left with the loops
// closed and the pivot pinned) follow a path q_i = p(s) given by a callback with dp/ds and
// d2p/ds2. The other coordinates are solved from the loops and the pin (assemble), their
// s-derivatives from the velocity and acceleration constraints:
//   J dq/ds = 0,   J d2q/ds2 + b(q, dq/ds) = 0,   J = [dPhi/dq; pivot rows of contact_jacobian],
// b the stacked constraint_bias / contact_bias evaluated with qd = dq/ds. Then, from the
// generated kernels only (angular_momentum_jacobian, angular_momentum_bias, com,
// com_jacobian, com_bias, total_mass, gravity):
//   sigma = J_P(q) qd,  J_P = angular_momentum_jacobian - m P x com_jacobian   (P the pivot)
//   I(s)   = J_P(q(s)) dq/ds                      sigma = I(s) sdot            (eq 22)
//   dI/ds  = J_P d2q/ds2 + bias_P(q, dq/ds),  bias_P = angular_momentum_bias - m P x com_bias
//   sigmadot = (G - P) x (m g_vec)   (= -m g x_G with x_G measured from P, eq 23); m g_vec
//            = -(J_G J_G^T)^-1 J_G gravity(q) (the gravity kernel, any direction, any g)
//   V(s)   = -int_0^s I(xi) sigmadot(xi) dxi                                   (eq 27)
//   sdot   = sqrt(I(0)^2 sdot0^2 - 2 V(s)) / I(s)                              (eq 28)
//   sddot  = (sigmadot(s) - dI/ds sdot^2) / I(s)                               (eq 29)
//   duration = int_0^1 ds / sdot(s)
// and along the path the full state q, qd = dq/ds sdot, qdd = d2q/ds2 sdot^2 + dq/ds sddot
// for inverse dynamics (torques, the pivot's reaction) by the caller.
// Valid while the pivot holds (its normal force > 0 and the reaction in the friction cone:
// the caller checks them with the inverse dynamics) and I(s) keeps its sign.
// Planar models only (contact_dim 2); the ground normal is +y.
#pragma once

#include <Eigen/Dense>

#include <functional>
#include <string>
#include <vector>

#include "runtime/dynamics/assembly.h"
#include "runtime/dynamics/dynamic_model.h"

namespace sinew {

// The path of the independent coordinates at s: value, d/ds, d2/ds2, each of size
// independent.size(), in the order of ToeRotation's `independent`.
struct PathPoint {
  Eigen::VectorXd q, dq, ddq;
};
// Fills `out` (sized by the callee) at s in [0, 1].
using PathFunction = std::function<void(double s, PathPoint& out)>;

// The angular momentum about a fixed world point P of a planar model, as the kernels give it.
struct PivotMomentum {
  Eigen::RowVectorXd jacobian;  // 1 x n: sigma = jacobian qd, kg m^2 (per unit qd)
  double sigma = 0;             // jacobian qd, kg m^2/s (0 when qd is empty)
  double bias = 0;              // d(jacobian)/dt qd at P fixed, kg m^2/s^2 (0: qd empty)
  double gravity_moment = 0;    // (G - P) x (m g_vec): sigmadot without other forces, N m
  double mass = 0;              // total mass, kg
  Eigen::Vector2d com;          // world centre of mass, m
};
// Throws std::runtime_error naming the missing kernel (generated models have them all).
PivotMomentum pivot_momentum(const DynamicModel& model, const Eigen::VectorXd& q,
                             const Eigen::VectorXd& qd, const Eigen::VectorXd& p,
                             const Eigen::Vector2d& pivot);

// One point of the reduced phase at s.
struct ToePoint {
  double s = 0;
  Eigen::VectorXd q, dq_ds, d2q_ds2;  // n: all coordinates (independent ones = the path)
  double I = 0;                       // sigma / sdot, kg m^2
  double dI_ds = 0;                   // kg m^2
  double gravity_moment = 0;          // sigmadot, N m (-m g x_G, x_G from the pivot)
  double com_x = 0;                   // x_G - x_pivot, m
  double sdot = 0, sddot = 0;         // 1/s, 1/s^2 (ToePhase samples; 0 from ToeRotation::at)
  double t = 0;                       // time since the phase start, s (ToePhase samples)
  double V = 0;                       // eq 27, kg^2 m^4 / s^2 (ToePhase samples)
  Eigen::VectorXd qd, qdd;            // n: dq_ds sdot, d2q_ds2 sdot^2 + dq_ds sddot (samples)
  AssemblyResult assembly;            // of the dependent coordinates at s
};

struct ToePhaseOptions {
  int steps = 40;                     // RK4 steps in s over [0, 1] (3 path points per step)
  AssemblyOptions assembly;           // of the dependent coordinates (warm-started along s)
  double min_sdot_squared = 1e-12;    // I^2 sdot^2 below this: the walker stops (falls back)
};

struct ToePhase {
  std::vector<ToePoint> samples;      // at s = k / steps, k = 0..steps (q, qd, qdd filled)
  double duration = 0;                // int_0^1 ds / sdot, s (NaN when !ok)
  double sigma0 = 0, sigma1 = 0;      // I sdot at s = 0 and s = 1, kg m^2/s
  bool ok = false;                    // assembled everywhere, I kept its sign, sdot > 0
  // "toe phase: 0.412 s, sdot 1.31 -> 0.87 1/s, 41 samples" or why it failed: "assembly
  // failed at s = 0.35: closure unreachable ...", "I(s) changes sign at s = 0.6 (...)",
  // "sdot^2 < 0 at s = 0.8: the walker does not reach s = 1 (I(0) sdot0 too small ...)"
  std::string message;
};

class ToeRotation {
 public:
  // independent: coordinate indices the path prescribes, as many as the degrees of freedom
  // with the loops closed and the pivot pinned (std::invalid_argument otherwise or for an
  // index out of range); pivot_contact: the contact point pinned at `pivot` (world x, y).
  // The model must outlive this object; p is copied.
  ToeRotation(const DynamicModel& model, const Eigen::VectorXd& p, std::vector<int> independent,
              int pivot_contact, const Eigen::Vector2d& pivot);

  // The path point at s: assembles the dependent coordinates starting from q_guess (n; its
  // independent entries are ignored) and computes dq/ds, d2q/ds2, I, dI/ds, sigmadot.
  // sdot, sddot, t, V, qd, qdd are left 0 / empty. Check result.assembly.converged.
  ToePoint at(double s, const PathFunction& path, const Eigen::VectorXd& q_guess,
              const AssemblyOptions& assembly = {}) const;

  // The whole phase from s = 0 with sdot(0) = sdot0 > 0: V by RK4 in s together with the
  // time t(s) = int ds / sdot; sdot from eq 28 and sddot from eq 29 at every sample.
  ToePhase integrate(const PathFunction& path, double sdot0, const Eigen::VectorXd& q_guess,
                     const ToePhaseOptions& options = {}) const;

  // sdot(0) giving the phase a duration: the sdot0 with integrate(...).duration == duration,
  // by Illinois regula falsi on 1/sdot0 (the duration decreases with sdot0 and diverges where
  // the walker stalls short of s = 1). NaN when no sdot0 gives that duration.
  // (For gaits where the toe phase's time is fixed rather than its initial velocity.)
  double sdot0_for_duration(const PathFunction& path, double duration,
                            const Eigen::VectorXd& q_guess,
                            const ToePhaseOptions& options = {}) const;

  const std::vector<int>& independent() const { return independent_; }
  const std::vector<int>& dependent() const { return dependent_; }
  int pivot_contact() const { return pivot_contact_; }
  const Eigen::Vector2d& pivot() const { return pivot_; }

 private:
  const DynamicModel& model_;
  Eigen::VectorXd p_;
  std::vector<int> independent_, dependent_;
  int pivot_contact_;
  Eigen::Vector2d pivot_;
};

}  // namespace sinew
