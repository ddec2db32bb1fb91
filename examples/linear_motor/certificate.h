// What can be said about the optimum of an architecture's attachment design
// (examples/linear_motor/design.h), beyond the paper's lower bound (section 6: each joint's
// peak torque over the largest lever arm, 0.1 m, and the number of motors on the joint):
//  - per motor, a certified bound: where a motor is the only one of an architecture on a
//    joint, its force there is exactly tau_j / B_ji, so no design needs less than
//    min over the motor's attachment box of max over D of |tau_j| / |B_ji|. Computed by
//    interval branch and bound on the lever arm's planar geometry (single_motor_bound);
//    per pair, the same where that motor shares its other joint with one motor (pair_bound);
//  - the best design by two independent global methods, each polished by SLSQP: NLopt's
//    DIRECT-L with an evaluation budget (deterministic) and a scrambled-Halton screen
//    (fixed seed) whose best points are the starts. Their agreement is evidence that the
//    best basin was found, not a proof.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "examples/linear_motor/design.h"

namespace sinew::linear_motor {

// |B_ji| = |dL_i/dq_j| of motor i about a joint j it spans, from the planar geometry of
// specs/human_leg_motors.yaml: the distance from the joint centre O_j to the motor's line,
// |cross(B - O_j, O_j - A)| / |B - A|. x: the motor's design parameters, in
// LegDesigner::motor_params order.
double lever_arm(int motor, int joint, const Eigen::Vector3d& q, const double* x);
// cross(B - O_j, O_j - A): the signed lever arm dL_i/dq_j times the motor's length L_i (B is
// distal to every joint the motor spans, so the sign convention is the kernels' at each)
double moment(int motor, int joint, const Eigen::Vector3d& q, const double* x);
// An upper bound of that lever arm over the box lo <= x <= hi: interval arithmetic with the
// exact ranges of cos and sin over an interval, capped by |O_j - A| and |O_j - B| (a distance
// to a line is at most the distance to any of its points), widened by 1e-12 m for rounding.
double lever_arm_bound(int motor, int joint, const Eigen::Vector3d& q, const double* lo,
                       const double* hi);

struct MotorBound {
  int motor = 0, joint = 0;
  double lower = 0;       // certified: no attachment in the box needs less (N)
  double upper = 0;       // the best attachment found needs this on all of D (N)
  std::vector<double> x;  // that attachment (motor_params order)
  long boxes = 0;         // boxes bounded
  bool closed = false;    // (upper - lower) / upper reached tol within max_boxes
  double seconds = 0;
};
// min over the motor's attachment box of max over the designer's samples of
// |tau_j| / |B_ji|: the box is LegDesigner::region (both singularity-free branches of a
// mono-articular motor; the bi-articular angles over one period, [-pi, pi]).
MotorBound single_motor_bound(const LegDesigner& d, int motor, int joint, double tol,
                              long max_boxes);

// A motor alone on joint `alone` that shares joint `shared` with one motor `other` (M_kh of
// architecture 5: alone on the hip, the knee with M_ak): its force is tau_alone / B_alone and
// the other motor must give the rest of the shared joint's torque, tau_shared - B_shared F,
// with at most its largest lever arm at that instant over its whole box. So no design of the
// pair needs less than min over the motor's box of max over D of
//   max(|tau_alone| / |B_alone|, |tau_shared - tau_alone B_shared / B_alone| / max B_other).
// (B_shared / B_alone = moment ratio: the motor's length cancels.) Same branch and bound.
MotorBound pair_bound(const LegDesigner& d, int motor, int alone, int shared, int other,
                      double tol, long max_boxes);

struct GlobalRun {
  std::string method;        // "DIRECT-L" or "Halton"
  long budget = 0;           // criterion evaluations allowed to the global stage
  long evaluations = 0;      // used
  double global_cost = 0;    // best mu C1 + C2 of the global stage (before the polish)
  int polish_starts = 0;     // its best points, each an SLSQP start
  long local_evaluations = 0;  // SLSQP evaluations (the multistart's and the polish's)
  DesignResult result;       // after the polish, evaluated on the judge's samples
  double seconds = 0;
};
// The global stage evaluates mu C1 + C2 on judge's samples (all of D) over the box of all
// the architecture's branches (a mono-articular angle ranges over both singularity-free
// intervals laid end to end; bi-articular angles over [-pi, pi]). DIRECT-L minimises its
// logarithm (points above 5 mu times the paper's bound cut short), budget evaluations, and
// polishes its polish_starts best points. polish refines (LegDesigner::refine, SLSQP); the
// result is judged on all of D.
GlobalRun direct_search(const LegDesigner& judge, const LegDesigner& polish,
                        const Architecture& arch, long budget, int polish_starts);
// The scrambled-Halton screen (points) keeps its short_starts best points, runs SLSQP of at
// most short_evaluations from each (a multistart, on parallel threads), and polishes the
// polish_starts best of those.
GlobalRun halton_search(const LegDesigner& judge, const LegDesigner& polish,
                        const Architecture& arch, long points, int short_starts,
                        int short_evaluations, int polish_starts);

}  // namespace sinew::linear_motor

namespace sinew::linear_motor {

struct CertificateOptions {
  double bound_tol = 0.005;     // relative gap at which a lone-motor branch and bound stops
  long bound_boxes = 1000000;   // boxes per lone-motor bound (then it reports its gap)
  double search_gap = 0.01;     // global searches where C1 is more above its bound than this
  long direct_budget = 3000;    // DIRECT-L evaluations
  long halton_points = 50000;   // Halton screen
  int halton_starts = 60;       // SLSQP multistart from its best points
  int polish_starts = 10;       // DIRECT-L's best points polished
};

// The JSON key `certificate`: per architecture its bounds (the paper's and the lone-motor
// ones), the global searches where results[i] (the optimiser's, judged on full) stays more
// than search_gap above the best bound, and the best design of them all (by mu C1 + C2).
// fast: the optimiser's designer (the polish).
nlohmann::json certify(const LegDesigner& fast, const LegDesigner& full,
                       const std::vector<DesignResult>& results,
                       const CertificateOptions& options = {});

// D changed one way at a time, architecture 5 optimised on each (as the reproduction does,
// with its screen) and judged on that D: which feature of D makes the gap to the bound.
nlohmann::json counter_examples(const KernelModel& kernels, const std::vector<Motion>& motions);

}  // namespace sinew::linear_motor
