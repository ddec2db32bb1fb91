#include "compiler/codegen/emit_json.h"

#include "compiler/codegen/codegen.h"
#include "compiler/codegen/hoist.h"
#include "runtime/sinew_abi.h"

namespace sinew::codegen {

nlohmann::json ops_json(const OpCounts& c) {
  nlohmann::json calls = nlohmann::json::object();
  for (const auto& [name, n] : c.calls) calls[name] = n;
  return {{"add", c.add}, {"mul", c.mul}, {"div", c.div}, {"calls", calls}, {"total", c.total()}};
}

std::string emit_json(const KernelSet& ks, const LoweredModel& lm) {
  using nlohmann::json;
  json kernels = json::array();
  for (size_t k = 0; k < ks.kernels.size(); ++k) {
    const Kernel& kn = ks.kernels[k];
    kernels.push_back(
        {{"name", kn.name},
         {"rows", kn.rows()},
         {"cols", kn.cols()},
         {"doc", kn.doc},
         {"unit", kn.unit},
         {"row_names", kn.row_names},
         {"col_names", kn.col_names},
         {"uses_qd", kn.uses_qd},
         {"ops", ops_json(count_ops(lm.kernels[k]))},
         {"ops_per_call", ops_json(count_ops(lm.kernels[k], hoist(lm.kernels[k]), false))},
         {"ops_prepare", ops_json(count_ops(lm.kernels[k], hoist(lm.kernels[k]), true))}});
  }
  json meta = json::object();
  for (const auto& [key, values] : ks.meta) meta[key] = values;
  json j = {{"model", ks.model},
            {"source", ks.source},
            {"spec_hash", ks.desc.spec_hash},
            {"nq", ks.in.q.size()},
            {"np", ks.in.p.size()},
            {"q_names", ks.in.q_names},
            {"q_units", ks.in.q_units},
            {"p_names", ks.in.p_names},
            {"p_units", ks.in.p_units},
            {"p_defaults", ks.in.p_defaults},
            {"kernels", kernels},
            {"evaluate_all",
             {{"ops", ops_json(count_ops(lm.all))},
              {"ops_per_call", ops_json(count_ops(lm.all, hoist(lm.all), false))},
              {"ops_prepare", ops_json(count_ops(lm.all, hoist(lm.all), true))},
              {"npc", hoist(lm.all).slots}}},
            {"meta", meta},
            {"sinew_version", kSinewVersion},
            {"abi_version", SINEW_ABI_VERSION}};
  return j.dump(2) + "\n";
}

}  // namespace sinew::codegen
