// Checks a KernelSet is consistent before code generation (sizes of names, defaults and
// units; C identifiers; unique kernel names). A KernelSet comes from derive, not from the
// user, so a violation is an internal error (SINEW_ASSERT) naming the model and the field.
#pragma once

#include <string>

#include "compiler/model/kernel_set.h"

namespace sinew::codegen {

bool is_c_identifier(const std::string& s);
void validate(const KernelSet& ks);

}  // namespace sinew::codegen
