// The paper's analytic heuristic (sections 4.2-4.3 and 5.2-5.3 of Chevallereau, Wenger,
// Aoustin et al. 2021) evaluated on the paper's own stated inputs, not on our D: the angles
// of its Table 2 follow from eq 21 and the stated d_A, d_B, q_jmax and singularity-free
// branches whatever D is, and the bi-articular case study of sec 5.3 can be checked against
// the exact ratio of eq 25. The results go to the `heuristic` key of the reproduction's JSON
// and back the entries of docs/paper-errata.md.
#pragma once

#include <nlohmann/json.hpp>

namespace sinew::linear_motor {

// Eq 21 with the corrected eq 19: q_AB = s acos(min(d_A/d_B, d_B/d_A)) - q_max, rad, where
// s = +1 on the branch 10 deg < q_AB + q < 170 deg and -1 on 190 deg < q_AB + q < 350 deg.
double eq21_qab(double dA, double dB, double q_max, int branch);

// Eq 25: r_ak = J_a,ak / J_k,ak of a bi-articular ankle-knee motor, exact (eqs 22-23); angles
// in rad, lengths in m (l: the tibia).
double eq25_ratio(double dA, double dB, double l, double qA, double qB, double qa, double qk);
// Eq 29 as printed: -(d_A/d_B) sin(q_a - q_A) / sin(q_k + q_B).
double eq29_printed(double dA, double dB, double qA, double qB, double qa, double qk);
// Eq 23 (J_k,ak) and eq 28 (its printed d_A = 0 limit), m.
double eq23_lever(double dA, double dB, double l, double qA, double qB, double qa, double qk);
double eq28_printed(double dB, double l, double qB, double qk);

// Table 2's angles from eq 21, the hip's q_max that its -21.6 deg implies, and the sec 5.3
// case study's ratio three ways; see docs/paper-errata.md.
nlohmann::json paper_heuristic_json();

}  // namespace sinew::linear_motor
