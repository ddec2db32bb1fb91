#include "runtime/kernel_model.h"

#include <dlfcn.h>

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

const ModelDescription& KernelModel::description() const {
  static const ModelDescription none;
  return none;
}

namespace {

std::vector<std::string> strings(const char* const* v, int n) {
  std::vector<std::string> out;
  for (int i = 0; v && i < n; ++i) out.emplace_back(v[i]);
  return out;
}

std::vector<int> ints(const int* v, int n) { return v ? std::vector<int>(v, v + n) : std::vector<int>(); }

}  // namespace

// Read before anything else of the table: a table of another layout cannot be trusted
// beyond its first field.
std::string read_description_error(const sinew_model_info& info) {
  return "model table has ABI version " + std::to_string(info.abi_version) +
         ", this runtime reads " + std::to_string(SINEW_ABI_VERSION) +
         ": regenerate the model with this sinew (sinew compile)";
}

ModelDescription read_description(const sinew_model_info& info) {
  if (info.abi_version != SINEW_ABI_VERSION) throw std::runtime_error(read_description_error(info));
  ModelDescription d;
  d.abi_version = info.abi_version;
  d.spec_hash = info.spec_hash ? info.spec_hash : "";
  d.compiler_version = info.compiler_version ? info.compiler_version : "";
  d.dim = info.dim;
  d.q_units = strings(info.q_units, info.nq);
  d.p_units = strings(info.p_units, info.np);
  d.cable_names = strings(info.cable_names, info.ncables);
  d.cable_kinds = ints(info.cable_kinds, info.ncables);
  d.cable_tension_only = ints(info.cable_tension_only, info.ncables);
  d.cable_params = ints(info.cable_params, info.ncables);
  d.motor_names = strings(info.motor_names, info.nmotors);
  d.contact_names = strings(info.contact_names, info.ncontacts);
  d.loop_row_names = strings(info.loop_row_names, info.nloop_rows);
  d.actuator_names = strings(info.actuator_names, info.nactuators);
  d.has_support = info.has_support != 0;
  d.support_x[0] = info.support_x[0];
  d.support_x[1] = info.support_x[1];
  d.npc = info.npc;
  for (int k = 0; k < info.nkernels; ++k) {
    const sinew_kernel_info& ki = info.kernels[k];
    KernelDescription kd;
    kd.name = ki.name;
    kd.doc = ki.doc ? ki.doc : "";
    kd.unit = ki.unit ? ki.unit : "";
    kd.rows = ki.rows;
    kd.cols = ki.cols;
    kd.row_names = strings(ki.row_names, ki.rows);
    kd.col_names = strings(ki.col_names, ki.cols);
    kd.reads = ki.reads;
    d.kernels.push_back(std::move(kd));
  }
  return d;
}

FunctionTableModel::FunctionTableModel(const sinew_model_info* info, std::string backend,
                                       std::shared_ptr<void> keep_alive)
    : info_(info), backend_(std::move(backend)), keep_alive_(std::move(keep_alive)),
      name_(info->name), desc_(read_description(*info)) {
  for (int i = 0; i < info->nq; ++i) q_names_.emplace_back(info->q_names[i]);
  for (int i = 0; i < info->np; ++i) {
    p_names_.emplace_back(info->p_names[i]);
    p_defaults_.push_back(info->p_defaults[i]);
  }
  for (int k = 0; k < info->nkernels; ++k) kernel_names_.emplace_back(info->kernels[k].name);
}

std::shared_ptr<KernelModel> open_model(const sinew_model_info* linked, std::string backend) {
  if (!linked) throw std::runtime_error("open_model: no model table (null)");
  return std::make_shared<FunctionTableModel>(linked, std::move(backend));
}

std::shared_ptr<KernelModel> open_model_library(const std::string& so_path, std::string model,
                                                const std::string& spec_hash,
                                                std::string backend) {
  if (model.empty()) {
    model = so_path.substr(so_path.find_last_of('/') + 1);
    if (model.rfind("lib", 0) == 0) model = model.substr(3);
    const size_t dot = model.find(".so");
    if (dot != std::string::npos) model = model.substr(0, dot);
  }
  void* handle = dlopen(so_path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error("cannot load " + so_path + ": " + dlerror());
  std::shared_ptr<void> library(handle, [](void* h) { dlclose(h); });
  const std::string symbol = model + "_model_info";
  using InfoFn = const sinew_model_info* (*)();
  auto info_fn = reinterpret_cast<InfoFn>(dlsym(handle, symbol.c_str()));
  if (!info_fn) throw std::runtime_error(so_path + " has no symbol " + symbol);
  const sinew_model_info* info = info_fn();
  if (info->abi_version != SINEW_ABI_VERSION)
    throw std::runtime_error(so_path + ": " + read_description_error(*info));
  if (!spec_hash.empty() && spec_hash != info->spec_hash)
    throw std::runtime_error(so_path + " holds model '" + model + "' of another spec (spec hash " +
                             info->spec_hash + ", expected " + spec_hash +
                             "): recompile it from the spec");
  if (backend.empty()) backend = "generated (" + so_path + ")";
  return std::make_shared<FunctionTableModel>(info, std::move(backend), std::move(library));
}

}  // namespace sinew
