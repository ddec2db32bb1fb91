// Formatting of generated C++ through clang-format, with an explicit style so the result
// never depends on a .clang-format file in the working directory.
#pragma once

#include <string>

namespace sinew::codegen {

// The style passed to clang-format.
inline constexpr const char* kClangFormatStyle = "{BasedOnStyle: Google, ColumnLimit: 100}";

// Full path of `clang-format` or else `clang-format-14` on PATH; empty when neither is found.
const std::string& find_clang_format();

// text formatted with kClangFormatStyle; filename (e.g. "quail_leg.cpp") tells clang-format the
// language and which include is the file's own header. When clang-format is missing or fails,
// returns text unchanged and prints one warning to stderr (once per process).
std::string clang_format(const std::string& text, const std::string& filename);

}  // namespace sinew::codegen
