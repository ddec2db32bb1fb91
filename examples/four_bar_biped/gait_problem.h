// The optimisation problem of one cyclic step (the paper's eqs 30-37) over the variables P of
// parametrisation.h, with its exact first derivatives:
//   minimise C_W = (1/d) int_0^T Gamma^T Gamma dt                                  (eq 31)
//   subject to the speed v = d / T fixed by construction (T = d / v: no penalty; eq 32 is
//   signed wrongly in the paper, docs/paper-errata.md), and
//   equalities: foot 1's toe on the ground at the toe impact, foot 2's heel at (d, 0) at the
//     heel impact;
//   inequalities (<= 0): ground reactions in the friction cone (eq 35, normal = y; the two
//     rows imply a positive normal force), for the flat foot also both normal forces >= 0
//     (the ZMP inside the foot, eqs 11 and 37), impulses in the cone (eq 36; at the flat
//     foot's toe impact both normal impulses >= 0, eq 17), the
//     take-off velocity of the leaving point upward, no penetration of the free foot points
//     (also between the nodes, with a clearance margin in the single support), the swing
//     heel coming down at touchdown, joint stops and the torque-velocity template
//     (gait_config.h). Rows that would be
//     combinations of others are left out (docs/four_bar_biped.md): they break the
//     constraint qualification of the interior point method.
// With GaitConfig::toe_phase the single support ends with the underactuated toe-rotation
// sub-phase (parametrisation.h ToeLayout, toe_phase.h) and its rows.
#pragma once

#include <string>
#include <vector>

#include "examples/four_bar_biped/biped_kernels.h"
#include "examples/four_bar_biped/gait_config.h"
#include "examples/four_bar_biped/phases.h"
#include "runtime/solvers/nlp.h"

namespace sinew::biped {

// One sample of the step, for the tables and figures.
struct GaitSample {
  double t = 0;
  int phase = 0;  // 0 double support, 1 flat foot, 2 toe phase
  Vec q, qd, qdd, u;
  Vec ground;     // fx, fy of foot 1 then foot 2 (sum over its held points), N
  double zmp = 0; // x of the centre of pressure of foot 1 relative to its ankle (flat foot), m
  double s = 0, sdot = 0, sddot = 0;  // the toe phase's path parameter (phase 2 only)
};

struct GaitImpact {
  double t = 0;
  std::string what;    // "toe impact of foot 1" ...
  Vec q, qd_minus, qd_plus;
  Vec impulse_foot1, impulse_foot2;  // x, y, N s
  double takeoff_velocity = 0;       // vertical velocity of the leaving point after, m/s
};

struct GaitEvaluation {
  double criterion = 0;           // C_W, N^2 m s (the paper's unit N^2 . m . s)
  double phase_criterion[3] = {0, 0, 0};  // (1/d) int over double support / flat foot / toe
  Vec grad;
  Vec eq, in;                     // values
  Mat Jeq, Jin;
  std::vector<std::string> eq_names, in_names;
  std::vector<GaitSample> samples;
  std::vector<GaitImpact> impacts;
  double T = 0, T_ds = 0, d = 0;
  double T_ff = 0, T_toe = 0;  // flat foot and toe phase (0 without it), s
  double foot_angle_end = 0;   // of the stance foot at the heel impact, rad (toe up > 0)
};

class GaitProblem {
 public:
  GaitProblem(const BipedKernels& biped, GaitConfig config);

  // Throws std::runtime_error where the configuration cannot be closed (Newton).
  GaitEvaluation evaluate(const Vec& P, bool derivatives, bool samples = false) const;
  // The problem for solve_nlp (objective, equalities, inequalities, bounds); probe_at: a P
  // that evaluates (the row counts are taken there), the heuristic start if empty.
  NlpProblem nlp(const Vec& probe_at = Vec()) const;
  // The number of variables: Layout::size, or ToeLayout::size with the toe phase.
  int size() const;
  // A start for the problem with the toe phase from a step without it (Layout): the last
  // toe_share of its single support becomes the toe phase, the end pose turned about toe 1
  // towards foot_angle (rad) as far as the swing leg reaches heel 2's place, the mid
  // positions halfway, the s-derivatives from the rates with sdot about 1 / T_toe (raised
  // where the walker would not reach s = 1).
  Vec with_toe_phase(const Vec& P, double toe_share = 0.3, double foot_angle = -0.3) const;
  // A start: a symmetric, kinematically consistent step of length d with the feet on the
  // ground where the phases need them (computed, not tuned).
  Vec heuristic_start(double d) const;
  const GaitConfig& config() const { return cfg_; }
  const BipedKernels& biped() const { return b_; }
  Vec lower() const;
  Vec upper() const;

 private:
  const BipedKernels& b_;
  GaitConfig cfg_;
  PhaseConstraints ds_, ss_, toe_;
  std::vector<ContactRow> impact1_held_, impact2_held_;
  Vec guess_ds_, guess_ss_;  // dependent coordinates where Newton starts
};

}  // namespace sinew::biped
