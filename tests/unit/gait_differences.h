// Central differences of everything a gait problem returns, for the tests that check its
// exact derivatives (test_biped_gait_derivatives.cpp, test_biped_toe_phase.cpp).
#pragma once

#include "examples/four_bar_biped/gait_problem.h"

namespace sinew::biped {

struct GaitDifferences {
  Vec grad;  // d criterion / dP
  Mat eq;    // d equality rows / dP
  Mat in;    // d inequality rows / dP
};

inline GaitDifferences gait_differences(const GaitProblem& prob, const Vec& P, double h = 1e-6) {
  const GaitEvaluation e0 = prob.evaluate(P, false);
  GaitDifferences d{Vec(P.size()), Mat(e0.eq.size(), P.size()), Mat(e0.in.size(), P.size())};
  for (int j = 0; j < P.size(); ++j) {
    Vec a = P, c = P;
    a[j] += h;
    c[j] -= h;
    const GaitEvaluation ea = prob.evaluate(a, false), ec = prob.evaluate(c, false);
    d.grad[j] = (ea.criterion - ec.criterion) / (2 * h);
    d.eq.col(j) = (ea.eq - ec.eq) / (2 * h);
    d.in.col(j) = (ea.in - ec.in) / (2 * h);
  }
  return d;
}

}  // namespace sinew::biped
