#include "runtime/analysis/result_json.h"

#include <cmath>

namespace sinew {

namespace {

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

nlohmann::json array(const Eigen::VectorXd& v) {
  nlohmann::json a = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(number(v[i]));
  return a;
}

}  // namespace

nlohmann::json to_json(const EquilibriumResult& r) {
  nlohmann::json tensions = nlohmann::json::object();
  for (const auto& t : r.tensions) tensions[t.name] = number(t.tension);
  nlohmann::json j;
  j["q"] = array(r.q);
  j["tensions"] = tensions;
  j["com"] = {number(r.com.x()), number(r.com.y())};
  j["com_over_support"] = r.com_over_support ? nlohmann::json(*r.com_over_support) : nlohmann::json();
  j["residual"] = number(r.residual);
  j["iterations"] = r.iterations;
  j["converged"] = r.converged;
  j["valid"] = r.valid;
  j["message"] = r.message;
  j["warnings"] = r.warnings;
  j["slack_cables"] = r.slack_cables;
  // only where ranges or wrapping played a part, so other documents keep their shape
  if (!r.outside_range.empty()) j["outside_range"] = r.outside_range;
  if (!r.active_bounds.empty()) {
    nlohmann::json b = nlohmann::json::array();
    for (const ActiveBound& a : r.active_bounds)
      b.push_back({{"coordinate", a.coordinate},
                   {"side", a.side},
                   {"value", number(a.value)},
                   {"reaction", number(a.reaction)}});
    j["active_bounds"] = b;
  }
  if (r.q_solver.size() > 0) j["q_solver"] = array(r.q_solver);
  return j;
}

nlohmann::json to_json(const StabilityResult& r) {
  nlohmann::json minors = nlohmann::json::array();
  for (double m : r.minors) minors.push_back(number(m));
  return {{"minors", minors},           {"order", r.order},   {"eigenvalues", array(r.eigenvalues)},
          {"stable", r.stable},         {"symmetric", r.symmetric}, {"message", r.message}};
}

nlohmann::json to_json(const ContinuationEvent& e) {
  return {{"value", number(e.lambda)}, {"x", array(e.x)}, {"after_point", e.after_point}};
}

nlohmann::json to_json(const SweepResult& r) {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& pt : r.points) {
    nlohmann::json j = to_json(pt.equilibrium);
    j["value"] = number(pt.value);
    if (pt.stability) {
      j["stable"] = pt.stability->stable;
      j["min_eigenvalue"] = number(pt.stability->min_eigenvalue);
    }
    points.push_back(std::move(j));
  }
  nlohmann::json limits = nlohmann::json::array(), branches = nlohmann::json::array();
  for (const auto& e : r.limit_points) limits.push_back(to_json(e));
  for (const auto& e : r.branch_points) branches.push_back(to_json(e));
  return {{"quantity", r.quantity}, {"points", points},       {"limit_points", limits},
          {"branch_points", branches}, {"completed", r.completed}, {"message", r.message}};
}

nlohmann::json to_json(const ClosestEquilibriumResult& r) {
  nlohmann::json forces = nlohmann::json::object();
  for (size_t i = 0; i < r.generators.size(); ++i)
    forces[r.generators[i]] = number(r.forces[static_cast<int>(i)]);
  return {{"q", array(r.q)},           {"forces", forces},        {"objective", number(r.objective)},
          {"residual", number(r.residual)}, {"success", r.success}, {"message", r.message},
          {"starts", r.starts},        {"evaluations", r.evaluations}};
}

}  // namespace sinew
