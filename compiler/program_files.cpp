#include "compiler/program_files.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

// The program must not know where its source tree is: only the tests and benchmarks are
// given SINEW_SOURCE_DIR (tests/CMakeLists.txt, bench/CMakeLists.txt).
#ifdef SINEW_SOURCE_DIR
#error "SINEW_SOURCE_DIR reached the program's code: it finds its files through data_dir()"
#endif

namespace sinew {

namespace fs = std::filesystem;

std::string data_dir() {
  const char* env = std::getenv("SINEW_DATA_DIR");
  if (env && *env) return env;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw std::runtime_error("cannot find the program's files: /proc/self/exe: " + ec.message() +
                             " (set SINEW_DATA_DIR to their directory)");
  std::string tried;
  for (const fs::path& dir : {exe.parent_path() / "share" / "sinew",
                              exe.parent_path().parent_path() / "share" / "sinew"}) {
    if (fs::is_directory(dir / "specs", ec)) return dir.string();
    tried += (tried.empty() ? "" : ", ") + dir.string();
  }
  throw std::runtime_error(
      "cannot find the program's files (specs/, examples/plot_figures.py) "
      "next to " +
      exe.string() + ": looked in " + tried +
      " (install with cmake --install, or set SINEW_DATA_DIR)");
}

std::string data_file(const std::string& relative) {
  const std::string path = data_dir() + "/" + relative;
  std::error_code ec;
  if (!fs::exists(path, ec))
    throw std::runtime_error("the program's file " + path + " is missing (reinstall sinew)");
  return path;
}

}  // namespace sinew
