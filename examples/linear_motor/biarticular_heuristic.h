// The paper's bi-articular heuristic (sections 5.2-5.3, Figs 11-16, Table 3's heuristic rows)
// run on our D for its case study, architecture 3 (Ma, Mak, Mh):
//   1. M_ak as a mono-articular knee motor with A at the ankle centre (eq 23 with d_A = 0, the
//      corrected eq 28): d_B = r_B, q_B the angle that needs the smallest knee force over D
//      (the paper's "graphical" placement, done as a scan);
//   2. the ratio r_ak ~ +-r_A/r_B whose |Gamma_a - r Gamma_k| over D has the smaller maximum
//      (Fig. 14); d_A = r_A and q_A from eq 30 (sign corrected) so that the approximate ratio
//      takes that value at the ankle's torque peak;
//   3. the mono-articular M_a designed as in sec 4.3 for Gamma_am = Gamma_a - r_ak Gamma_k with
//      the exact r_ak (eq 25): the paper's d_Ba = 0.11 m and q_ABa from eq 21; M_h is the sec
//      4.3 hip (d_Bh = 0.13 m, eq 21 at the hip's torque peak); each on the singularity-free
//      branch that needs the smaller force over D.
// The design is then evaluated with the complete model (eq 8) over all of D.
#pragma once

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <string>

#include "examples/linear_motor/design.h"

namespace sinew::linear_motor {

struct BiarticularHeuristic {
  // step 1 (Fig. 13)
  double dB = 0, qB = 0;  // m, rad (the kernel's convention, which is the paper's eq 41)
  double knee_force = 0;  // max over D of |Gamma_k| / |J_k,ak(d_A = 0)|, N
  // step 2 (Figs 14-15)
  double max_minus = 0, max_plus = 0, max_alone = 0;  // max over D of |Ga - Gk|, |Ga + Gk|, |Ga|
  double ratio = 0;       // the chosen r~ at the ankle's peak: +1 or -1 (r_A / r_B = 1)
  double qa_peak = 0;     // q_a at the largest |Gamma_a| over D, rad
  double sign_knee = 0;   // sgn sin(q_k + q_B) over D (constant: no singularity)
  double dA = 0, qA = 0;  // m, rad
  // step 3 (Fig. 16)
  double dBa = 0, qABa = 0, qa_peak_am = 0;   // the ankle motor; q_a at the peak of |Gamma_am|
  double dBh = 0, qABh = 0;                   // the hip motor (sec 4.3)
  double qh_peak = 0, hip_lever_at_peak = 0;  // q_h at the hip's largest |torque|, |J_hh| there
  Eigen::VectorXd p;                          // kernel parameters of the design
  DesignResult result;  // architecture 3 at p, on the designer's samples (all of D)
  // empty, or which step found no singularity-free choice (then the fields after it are unset)
  std::string failure;
};

// Runs the three steps on designer's samples (all of D); a step that finds no
// singularity-free choice ends it with `failure` set (never throws for that).
BiarticularHeuristic biarticular_heuristic(const LegDesigner& designer);

// The JSON key heuristic.table3: the design, its per-motor C1 and C2 and the paper's values
// (only {"architecture", "failure"} after a failure).
nlohmann::json biarticular_heuristic_json(const BiarticularHeuristic& h);

// Figs 5 (|J_jj| against q_AB + q for d_A = 0.1 m and several d_B: closed form, eqs 16-17),
// 12 (|J_k,ak| against q_k + q_B for several q_a - q_A: eq 23), 13-16 (the three steps on D).
nlohmann::json biarticular_heuristic_figures(const BiarticularHeuristic& h,
                                             const LegDesigner& designer);

}  // namespace sinew::linear_motor
