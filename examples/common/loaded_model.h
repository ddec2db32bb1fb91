// A spec opened for an analysis: its mechanism (names, cables, drawing topology), its
// kernels (the committed generated code linked into this program when the model is one of
// specs/, otherwise generated and JIT-compiled on the spot) and the static view on them.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "compiler/mechanism/mechanism.h"
#include "runtime/analysis/static_model.h"
#include "runtime/dynamics/dynamic_model.h"
#include "runtime/kernel_model.h"

namespace sinew {

struct LoadedModel {
  std::unique_ptr<Mechanism> mech;
  std::shared_ptr<KernelModel> kernels;
  std::unique_ptr<StaticModel> statics;  // planar models only (null for spatial ones)

  Eigen::VectorXd defaults() const;  // the kernel parameter defaults
  // p with the named entries set; throws std::invalid_argument on an unknown name
  Eigen::VectorXd with(Eigen::VectorXd p, const std::string& name, double value) const;
  // index of a kernel parameter; throws std::invalid_argument naming the known ones
  int param(const std::string& name) const;
};

// Cable names and kinds, tension-only flags and the support interval of a mechanism.
StaticModelInfo static_model_info(const Mechanism& mech);

// Contact and loop-row names of a mechanism, in the order of its kernels' rows
// (compiler/model/derive_constraints.cpp), for DynamicModel's messages and lookups.
DynamicModelInfo dynamic_model_info(const Mechanism& mech);

// path: a spec file. prefer_linked: use the generated kernels linked into this program when
// a model of that name is linked (they are checked to match the spec by the test suite).
LoadedModel load_model(const std::string& path, bool prefer_linked = true);

// A drawing of the mechanism at (q, p) in the format of docs/figures.md ("poses" entries):
// bones between joints and named points, joints, pulleys, cable pieces, CoM, support.
nlohmann::json pose_json(const LoadedModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& p,
                         const std::string& label, const std::string& style = "main");

}  // namespace sinew
