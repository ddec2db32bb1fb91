// The JSON sidecar of a generated model: sizes, names, defaults, every kernel with its
// shape, names, doc and operation counts, the operation counts of evaluate_all, the
// KernelSet's meta data and the sinew version. Keys are sorted (nlohmann::json objects),
// 2-space indent, final newline: the text is deterministic.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "compiler/codegen/ir.h"
#include "compiler/codegen/pipeline.h"
#include "compiler/model/kernel_set.h"

namespace sinew::codegen {

// {"add", "mul", "div", "calls": {name: count}, "total"}
nlohmann::json ops_json(const OpCounts& c);

// lm = lower_model(ks)
std::string emit_json(const KernelSet& ks, const LoweredModel& lm);

}  // namespace sinew::codegen
