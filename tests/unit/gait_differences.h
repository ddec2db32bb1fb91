// Central differences of everything a gait problem returns, for the tests that check its
// exact derivatives (test_biped_gait_derivatives.cpp, test_biped_toe_phase.cpp).
#pragma once

#include <algorithm>
#include <random>
#include <stdexcept>

#include "examples/four_bar_biped/gait_problem.h"
#include "examples/four_bar_biped/parametrisation.h"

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

// P0 with entry i moved by scale(i) times a uniform draw in [-1, 1], drawn again (up to 20
// times) until the problem evaluates there: a draw can leave the legs' reach (an optimal
// step has a stretched leg). The double support is kept at its minimum or longer.
template <class Scale>
Vec evaluable_draw(const GaitProblem& prob, const Vec& P0, double min_double_support,
                   Scale scale, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  Vec P;
  for (int draw = 0; draw < 20; ++draw) {
    P = P0;
    for (int i = 0; i < P.size(); ++i) P[i] += scale(i) * u(rng);
    P[Layout::T_ds] = std::max(P[Layout::T_ds], min_double_support);
    try {
      prob.evaluate(P, false);
      break;
    } catch (const std::runtime_error&) {
    }
  }
  return P;
}

}  // namespace sinew::biped
