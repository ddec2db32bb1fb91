#include "generated/registry.h"

// One line per committed generated model; keep in spec-name order.
static const sinew_model_info* const kModels[] = {
    nullptr,  // placeholder so the array is never empty
};

namespace sinew {

const sinew_model_info* linked_model(const std::string& name) {
  for (const sinew_model_info* m : kModels)
    if (m && name == m->name) return m;
  return nullptr;
}

std::vector<std::string> linked_model_names() {
  std::vector<std::string> names;
  for (const sinew_model_info* m : kModels)
    if (m) names.emplace_back(m->name);
  return names;
}

}  // namespace sinew
