// JSON forms of the analysis results (nlohmann::json), the shapes the examples and the
// command line write:
//   equilibrium: {"q", "tensions" {cable: N}, "com" [x, y], "com_over_support" (bool or
//                 null when unknown), "residual", "iterations", "converged", "valid",
//                 "message", "warnings", "slack_cables"; where they apply "outside_range"
//                 [text], "active_bounds" [{"coordinate", "side", "value", "reaction"}],
//                 "q_solver" (q before the angles were wrapped)}
//   stability:   {"minors", "order", "eigenvalues", "stable", "symmetric", "message"}
//   sweep:       {"quantity", "points": [equilibrium + "value" (+ "stable", "min_eigenvalue")],
//                 "limit_points", "branch_points": [{"value", "x", "after_point"}],
//                 "completed", "message"}
//   closest equilibrium: {"q", "forces" {cable: N}, "objective", "residual", "success",
//                 "message", "starts", "evaluations"}
// Non-finite numbers become null (JSON has no inf/nan).
#pragma once

#include <nlohmann/json.hpp>

#include "runtime/analysis/closest_equilibrium.h"
#include "runtime/analysis/continuation.h"
#include "runtime/analysis/equilibrium.h"
#include "runtime/analysis/stability.h"

namespace sinew {

nlohmann::json to_json(const EquilibriumResult& result);
nlohmann::json to_json(const StabilityResult& result);
nlohmann::json to_json(const ContinuationEvent& event);
nlohmann::json to_json(const SweepResult& result);
nlohmann::json to_json(const ClosestEquilibriumResult& result);

}  // namespace sinew
