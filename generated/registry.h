// The generated models linked into this build (one per spec in specs/ with a committed
// generated/<model>/ directory). Regenerate with: sinew compile specs/<spec>.yaml -o generated
#pragma once

#include <string>
#include <vector>

#include "runtime/sinew_abi.h"

namespace sinew {
// null when no linked model has that name
const sinew_model_info* linked_model(const std::string& name);
std::vector<std::string> linked_model_names();
}  // namespace sinew
