// A synthetic motion set D for the linear-motor design tests: one smooth cycle of 1 s,
// sampled every dt (weight dt), hip 0.2 sin wt, knee knee0 + 0.4 cos wt, ankle
// ankle0 + 0.3 sin(wt + 1) (rad), with torque peaks of 90, 60 and 45 N m.
#pragma once

#include <cmath>
#include <vector>

#include "examples/linear_motor/design.h"

namespace sinew::linear_motor::testing {

inline std::vector<DesignSample> synthetic_cycle(double dt, double knee0 = -0.5,
                                                 double ankle0 = 0.0) {
  std::vector<DesignSample> d;
  const double w = 2 * M_PI;
  const int n = static_cast<int>(std::lround(1.0 / dt));
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    DesignSample s;
    s.q = Eigen::Vector3d(0.2 * std::sin(w * t), knee0 + 0.4 * std::cos(w * t),
                          ankle0 + 0.3 * std::sin(w * t + 1));
    s.qd = Eigen::Vector3d(0.2 * w * std::cos(w * t), -0.4 * w * std::sin(w * t),
                           0.3 * w * std::cos(w * t + 1));
    s.tau = Eigen::Vector3d(90 * std::pow(std::sin(w * t / 2), 4), -60 * std::sin(w * t),
                            45 * std::cos(w * t));
    s.weight = dt;
    d.push_back(s);
  }
  return d;
}

}  // namespace sinew::linear_motor::testing
