#include "examples/four_bar_biped/stored_steps.h"

namespace sinew::biped {

// Local optima at 2.2 km/h (friction 0.7, the choices of gait_config.h, among them the swing
// foot's clearance between the nodes and the touchdown speed of its heel), IPOPT's
// Solve_Succeeded with the central-difference Hessian, the best of three starts each:
// four-bar C_W 789.02 N^2 m s (from a step solved with a 0.3 mm clearance margin; from the
// heuristic start and from the optimum without the clearance and touchdown rows, 525.42, both
// reach 926.69), revolute 631.19 (from a step solved from the heuristic start with a 1 mm
// clearance margin; from the heuristic start and from the earlier optimum, 422.53, both reach
// 637.89). Constraint violation below 2e-8 for both.
Eigen::VectorXd stored_step(const std::string& knee) {
  if (knee == "four_bar")
    return (Eigen::VectorXd(24) <<
        0.44973484239048289, 0.13068951390550337, 0.19879224781151023, -0.0084031958707847937,
        -0.18012929461025834, -0.13374088616507168, -0.24187742912896876, -2.4555975135288941,
        0.3966038594298269, -1.4156151090741187, -0.60848750468409196, -1.3964719878606384,
        0.032362674601425716, -0.15816772759499739, 0.35282428551425582, 0.47386756827406556,
        -0.031023956905088905, -0.052075393512600432, -1.5556650080067371, -0.58260010287930653,
        1.7965984468778673, -2.4432962580571567, 1.4806012596257858, -8.2018995738967799).finished();
  if (knee == "revolute")
    return (Eigen::VectorXd(24) <<
        0.39296742747317509, 0.039999990030512231, 0.35934601619643802, -0.0021529676748359722,
        -0.24289643603885555, 0.0074340968429489063, -0.27364901075110848, -3.4423485348213503,
        1.077776325460247, -2.9194096651112598, -1.9499563779232494, -2.0523442284174798,
        0.076608967316725327, -0.21233464407586333, 0.30074187112009027, 0.4702481275428817,
        -0.045358429137062957, -0.078593146461039112, -2.0927154424803889, -0.63948205011840775,
        1.6810513296678617, -3.0272146731997114, 2.4905864024934301, -7.5062008253422743).finished();
  return {};
}

}  // namespace sinew::biped
