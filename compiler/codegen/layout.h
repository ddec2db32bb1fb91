// Layout of emitted C++: indentation by braces and lines of at most 100 columns, so the
// generated files read well without running a formatter.
//
// Why not clang-format: starting it costs ~0.1 s a file (it loads LLVM), more than deriving
// and lowering a 9-link chain together, and it is one more program a user must have. The
// emitters produce a small set of line shapes (comments, declarations with a parameter
// list or an initializer list, one-operation statements, stores with a trailing comment),
// and these are laid out here:
//   - a line opening a block ("{" at the end) indents what follows by 2, a line starting
//     with "}" closes it; text between "// clang-format off" and "// clang-format on" is
//     left as it is (the ABI block, which must match runtime/sinew_abi.h byte for byte);
//   - a long comment is word-wrapped, continuation lines keep the comment's indentation;
//   - a long code line is broken after ", " and continued under the first "(" or "{"
//     (or, when that leaves no room, 4 columns in);
//   - a long store with a trailing comment puts the comment on its own line above.
#pragma once

#include <string>

namespace sinew::codegen {

inline constexpr int kColumnLimit = 100;

std::string layout(const std::string& text);

}  // namespace sinew::codegen
