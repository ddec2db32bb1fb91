// A spec opened for an analysis: its kernels (sinew::open_model: the committed generated code
// linked into this program when it is that spec's, otherwise JIT-compiled), the static view
// on them (its names from the kernels' ABI description) and the mechanism, kept for
// drawing (pose_json: the body tree and the cable paths).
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

// path: a spec file. prefer_linked: use the generated kernels linked into this program when
// a model of that name is linked and generated from this very spec text (spec hash); a
// linked model of another version of the spec is recompiled, with a message.
LoadedModel load_model(const std::string& path, bool prefer_linked = true);

// A drawing of the mechanism at (q, p) in the format of docs/figures.md ("poses" entries):
// bones between joints and named points, joints, pulleys, cable pieces, CoM, support.
nlohmann::json pose_json(const LoadedModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& p,
                         const std::string& label, const std::string& style = "main");

}  // namespace sinew
