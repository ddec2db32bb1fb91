// What a generated model says about itself (runtime/sinew_abi.h's sinew_model_info, in C++
// types): where it came from, the names and units of its inputs, its cables, motors,
// contacts, loop rows and actuators, the support interval and every kernel's shape, names,
// unit and inputs. The compiler fills the model-wide part while deriving
// (KernelSet::desc, compiler/model/derive.cpp) and emits it; the runtime reads it back from
// the ABI (KernelModel::description()), so no analysis needs the spec's Mechanism.
#pragma once

#include <string>
#include <vector>

namespace sinew {

struct KernelDescription {
  std::string name, doc, unit;  // unit: of every entry, "" where entries differ
  int rows = 0, cols = 0;
  std::vector<std::string> row_names, col_names;  // empty when not named
  int reads = 0;                                  // SINEW_READS_* flags
};

struct ModelDescription {
  std::string spec_hash;         // FNV-1a 64 of the spec (runtime/spec_hash.h); "" unknown
  std::string compiler_version;  // of the sinew that generated the model ("" unknown)
  int abi_version = 0;           // SINEW_ABI_VERSION of the model (0: not from the ABI)
  int dim = 2;                   // 2: planar, 3: spatial
  std::vector<std::string> q_units, p_units;
  std::vector<std::string> cable_names;
  std::vector<int> cable_kinds;         // SINEW_CABLE_INEXTENSIBLE / SINEW_CABLE_ELASTIC
  std::vector<int> cable_tension_only;  // 1: a slack cable pushes nothing
  std::vector<int> cable_params;        // index in p of F_<cable> / active_<cable>, or -1
  std::vector<std::string> motor_names, contact_names, loop_row_names, actuator_names;
  bool has_support = false;
  double support_x[2] = {0, 0};  // planar ground support [x_min, x_max] at the defaults, m
  int npc = 0;                   // size of prepare's pc
  // the runtime's copy of the kernel table; the compiler keeps its kernels in KernelSet
  std::vector<KernelDescription> kernels;
};

}  // namespace sinew
