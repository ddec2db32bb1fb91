#include "compiler/open_model.h"

#include <cmath>
#include <iostream>

#include "compiler/codegen/interpret.h"
#include "compiler/diagnostics.h"
#include "compiler/codegen/jit.h"
#include "compiler/model/derive.h"

namespace sinew {

std::shared_ptr<KernelModel> open_model(const std::string& spec_path, const OpenOptions& opt) {
  return open_model(load_mechanism(spec_path, opt.compile.load), opt);
}

std::shared_ptr<KernelModel> open_model(const Mechanism& mech, const OpenOptions& opt) {
  // overrides and non-default build options change the kernels: only a compile has them.
  // A choice of kernels (BuildOptions::kernels) does not: the linked model has them all.
  const BuildOptions& b = opt.compile.build;
  const bool as_linked = opt.linked && opt.compile.load.set.empty() &&
                         b.parameters == ParameterMode::Spec && b.dynamics == DynamicsMode::Auto &&
                         !b.nlp_derivatives && b.formulation == DynamicsFormulation::Recursive;
  if (const sinew_model_info* linked = as_linked ? opt.linked(mech.name) : nullptr) {
    const char* have = linked->abi_version == SINEW_ABI_VERSION ? linked->spec_hash : "";
    if (mech.spec_hash == have) return open_model(linked);
    const std::string what = "the kernels of model '" + mech.name +
                             "' linked into this program were generated from another version "
                             "of " + mech.file + " (spec hash " + have + ", the spec's " +
                             mech.spec_hash + ")";
    if (opt.stale == OpenOptions::Stale::Refuse)
      throw UserError(SourceLoc{mech.file, 0, 0}, "model '" + mech.name + "'", what,
                      "regenerate them: sinew compile " + mech.file +
                      " -o generated, and rebuild");
    (opt.messages ? *opt.messages : std::cerr)
        << "sinew: " << what << "; compiling the spec instead (regenerate generated/ to "
        << "use the linked kernels again)\n";
  }
  const KernelSet ks = derive_kernels(build_model(mech, opt.compile.build));
  if (opt.backend == Backend::Interpreted) return std::make_shared<InterpretedModel>(ks);
  JitOptions jo;
  jo.verbose = opt.verbose;
  jo.cache_dir = opt.cache_dir;
  return jit_compile(ks, jo);
}

StaticModelInfo add_joint_ranges(StaticModelInfo info, const Mechanism& mech) {
  bool ranged = false;
  for (const Coordinate& c : mech.coords) ranged = ranged || c.has_range;
  if (!ranged) return info;
  const auto n = static_cast<Eigen::Index>(mech.coords.size());
  info.q_lower = Eigen::VectorXd::Constant(n, -HUGE_VAL);
  info.q_upper = Eigen::VectorXd::Constant(n, HUGE_VAL);
  for (Eigen::Index i = 0; i < n; ++i)
    if (mech.coords[i].has_range) {
      info.q_lower[i] = mech.coords[i].range_lo;
      info.q_upper[i] = mech.coords[i].range_hi;
    }
  return info;
}

}  // namespace sinew
