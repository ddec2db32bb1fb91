// C++ emission: the generated header and source of a model, unformatted. The entry points
// that also format them and write the files, emit_model and write_model, are in
// compiler/codegen/codegen.h (included here). Layout and calling convention: docs/codegen.md.
#pragma once

#include <string>

#include "compiler/codegen/codegen.h"
#include "compiler/codegen/pipeline.h"
#include "compiler/model/kernel_set.h"

namespace sinew::codegen {

// <model>.h: comment block (model, source, calling convention, units, names of q and p with
// defaults, every kernel with shape, row/col names and doc), the SINEW_ABI_V2 block,
// <model>_nq/_np/_npc and the extern "C" declarations. ks must pass validate();
// lm = lower_model(ks) (for the size of the prepared parameter values, hoist.h).
std::string emit_header(const KernelSet& ks, const LoweredModel& lm);

// <model>.cpp: one straight-line function per kernel, <model>_evaluate_all, its split into
// <model>_prepare (parameter-only values, hoist.h) and <model>_evaluate_all_prepared, and
// the static const model table returned by <model>_model_info(). lm = lower_model(ks).
std::string emit_source(const KernelSet& ks, const LoweredModel& lm,
                        const EmitOptions& options = {});

}  // namespace sinew::codegen
