// sinew_regenerate OUT_DIR SPEC...: writes the kernels of each spec into OUT_DIR/<model>/, as
// `sinew compile SPEC -o OUT_DIR` does, from a program that links the compiler only. `sinew`
// links the committed generated/ models, so after a change of the ABI layout it cannot be
// built until generated/ is regenerated; this tool breaks that cycle:
//   cmake --build build --target sinew_regenerate
//   build/sinew_regenerate generated specs/*.yaml
#include <exception>
#include <iostream>
#include <string>

#include "compiler/codegen/codegen.h"
#include "compiler/pipeline.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: sinew_regenerate OUT_DIR SPEC...\n";
    return 2;
  }
  try {
    for (int i = 2; i < argc; ++i) {
      const sinew::CompiledSpec c = sinew::compile_spec(argv[i]);
      sinew::write_model(c.kernels, argv[1]);
      std::cout << "wrote " << argv[1] << "/" << c.kernels.model << "\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "sinew_regenerate: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
