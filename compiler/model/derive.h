// derive: SymbolicModel -> KernelSet (the named outputs of a model). Which kernels there
// are, their shapes, docs and derivations: the kernel table (kernel_table.cpp); shapes and
// conventions in words: docs/dynamics.md.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "compiler/model/kernel_set.h"
#include "compiler/model/symbolic_model.h"

namespace sinew {

// Derives the kernels of BuildOptions::kernels (SymbolicModel::kernels; empty: every kernel
// the model has), each from the closure of what it needs (kernel_table.h), in table order.
// UserError for a requested name the model has no kernel of.
// on_kernel (may be empty) is called with each kernel's name as soon as its value is derived,
// in table order: the only progress there is inside this one call. intermediates (may be
// null) receives the shared intermediates the derivation computed, in order (tests).
KernelSet derive_kernels(const SymbolicModel& m,
                         const std::function<void(const std::string&)>& on_kernel = {},
                         std::vector<std::string>* intermediates = nullptr);

}  // namespace sinew
