// The MEX gateway's text (compiler/codegen/emit_mex.h). Building and calling it needs Octave
// (tests/octave/mex.cmake, the CMake option SINEW_OCTAVE); here: the text names the model
// everywhere and nothing else, and is the same for the same model.
#include <gtest/gtest.h>

#include <string>

#include "compiler/codegen/emit_mex.h"

TEST(EmitMex, NamesTheModelAndItsFiles) {
  const std::string text = sinew::emit_mex_gateway("my_leg", "specs/my_leg.yaml");
  EXPECT_EQ(text, sinew::emit_mex_gateway("my_leg", "specs/my_leg.yaml"));
  EXPECT_EQ(text.find('@'), std::string::npos) << "a placeholder is left";
  for (const char* s : {"#include \"my_leg.h\"", "my_leg_model_info()", "void mexFunction(",
                        "mkoctfile --mex -o my_leg my_leg_mex.cpp my_leg.cpp",
                        "from specs/my_leg.yaml"})
    EXPECT_NE(text.find(s), std::string::npos) << s;
}
