#include "runtime/kernel_model.h"

#include <stdexcept>

namespace sinew {

std::string join_names(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

int KernelModel::find(const std::string& kernel) const {
  for (int k = 0; k < nkernels(); ++k)
    if (kernel_name(k) == kernel) return k;
  return -1;
}

int KernelModel::find_param(const std::string& n) const {
  const auto& names = p_names();
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return static_cast<int>(i);
  return -1;
}

int KernelModel::require(const std::string& kernel) const {
  int k = find(kernel);
  if (k >= 0) return k;
  std::vector<std::string> known;
  for (int i = 0; i < nkernels(); ++i) known.push_back(kernel_name(i));
  throw std::runtime_error("model '" + name() + "' has no kernel '" + kernel +
                           "' (known: " + join_names(known) + ")");
}

FunctionTableModel::FunctionTableModel(const sinew_model_info* info, std::string backend,
                                       std::shared_ptr<void> keep_alive)
    : info_(info), backend_(std::move(backend)), keep_alive_(std::move(keep_alive)),
      name_(info->name) {
  for (int i = 0; i < info->nq; ++i) q_names_.emplace_back(info->q_names[i]);
  for (int i = 0; i < info->np; ++i) {
    p_names_.emplace_back(info->p_names[i]);
    p_defaults_.push_back(info->p_defaults[i]);
  }
  for (int k = 0; k < info->nkernels; ++k) kernel_names_.emplace_back(info->kernels[k].name);
}

}  // namespace sinew
