// sinew compile SPEC -o DIR: derive the kernels and write DIR/<model>/<model>.{h,cpp,json}.
#include <chrono>
#include <iostream>
#include <memory>

#include "compiler/cli/commands.h"
#include "compiler/codegen/emit_cpp.h"
#include "compiler/pipeline.h"

namespace sinew::cli {

Command add_compile(CLI::App& app) {
  struct Opts {
    std::string spec, out = "generated", params = "spec", dynamics = "auto";
  };
  auto o = std::make_shared<Opts>();
  CLI::App* sub = app.add_subcommand("compile", "generate the C++ kernels of a spec");
  sub->add_option("spec", o->spec, "spec file (YAML)")->required();
  sub->add_option("-o,--out", o->out, "output directory (files go to DIR/<model>/)");
  sub->add_option("--parameters", o->params,
                  "spec: as declared; symbolic: all spec parameters are kernel inputs; "
                  "folded: all fold to numbers")
      ->check(CLI::IsMember({"spec", "symbolic", "folded"}));
  sub->add_option("--dynamics", o->dynamics,
                  "auto: dynamics kernels (mass_matrix, bias, ...) when the spec has loops, "
                  "contacts, actuators, floating joints or is spatial; on; off")
      ->check(CLI::IsMember({"auto", "on", "off"}));
  return {sub, [o] {
            const auto t0 = std::chrono::steady_clock::now();
            CompileOptions opt;
            opt.build.parameters = o->params == "symbolic" ? ParameterMode::Symbolic
                                   : o->params == "folded" ? ParameterMode::Folded
                                                           : ParameterMode::Spec;
            opt.build.dynamics = o->dynamics == "on"    ? DynamicsMode::On
                                 : o->dynamics == "off" ? DynamicsMode::Off
                                                        : DynamicsMode::Auto;
            const CompiledSpec c = compile_spec(o->spec, opt);
            write_model(c.kernels, o->out);
            const double s =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::cerr << "sinew: wrote " << o->out << "/" << c.kernels.model << "/ ("
                      << c.kernels.kernels.size() << " kernels, " << s << " s)\n";
            return 0;
          }};
}

}  // namespace sinew::cli
