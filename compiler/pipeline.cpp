#include "compiler/pipeline.h"

#include "compiler/codegen/interpret.h"
#include "compiler/codegen/jit.h"
#include "compiler/model/derive.h"

namespace sinew {

CompiledSpec compile_spec(const std::string& path, const CompileOptions& opt) {
  CompiledSpec out;
  out.mech = std::make_unique<Mechanism>(load_mechanism(path, opt.load));
  const SymbolicModel model = build_model(*out.mech, opt.build);
  out.kernels = derive_kernels(model);
  return out;
}

std::shared_ptr<KernelModel> make_model(const CompiledSpec& spec, Backend backend,
                                        bool verbose) {
  if (backend == Backend::Interpreted) return std::make_shared<InterpretedModel>(spec.kernels);
  JitOptions jo;
  jo.verbose = verbose;
  return jit_compile(spec.kernels, jo);
}

}  // namespace sinew
