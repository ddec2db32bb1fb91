// The C ABI block that every generated header carries (a copy of the block between
// `#ifndef SINEW_ABI_V2` and its `#endif` in runtime/sinew_abi.h), so a generated model
// compiles on its own. Embedded here rather than read from the source tree, so code
// generation works from an installed binary; tests/unit/test_codegen_emit.cpp checks the
// copy equals runtime/sinew_abi.h byte for byte.
#pragma once

#include <string>

namespace sinew::codegen {

// From "#ifndef SINEW_ABI_V2" through "#endif /* SINEW_ABI_V2 */", with a final newline.
const std::string& abi_block();

}  // namespace sinew::codegen
