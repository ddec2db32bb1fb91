// The sinew program started as a user starts it, for the CLI tests: `sinew <args>` run in the
// source tree through the shell, stdout and stderr captured separately, with a private
// scratch and JIT-cache directory (XDG_CACHE_HOME) made once per test process and removed
// at its end.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sinew::testing {

// The scratch directory of this test process (made and XDG_CACHE_HOME set on first use).
inline const std::filesystem::path& cli_scratch() {
  struct Scratch {
    std::filesystem::path dir;
    Scratch() {
      std::string tmpl = (std::filesystem::temp_directory_path() / "sinew-cli-XXXXXX").string();
      if (mkdtemp(tmpl.data()) == nullptr) std::abort();
      dir = tmpl;
      setenv("XDG_CACHE_HOME", (dir / "cache").c_str(), 1);
    }
    ~Scratch() {
      std::error_code ec;
      std::filesystem::remove_all(dir, ec);
    }
  };
  static const Scratch scratch;
  return scratch.dir;
}

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::string quote(const std::string& s) { return "'" + s + "'"; }

struct Outcome {
  int status = -1;
  std::string out, err;
  bool err_has(const std::string& text) const { return err.find(text) != std::string::npos; }
};

// `sinew <args>` in the source tree, stdout and stderr captured separately.
inline Outcome run_sinew(const std::string& args) {
  const std::filesystem::path& tmp = cli_scratch();
  const std::filesystem::path out = tmp / "stdout.txt", err = tmp / "stderr.txt";
  const std::string cmd = "cd " + quote(SINEW_SOURCE_DIR) + " && " + quote(SINEW_SINEW_EXE) + " " +
                          args + " >" + quote(out.string()) + " 2>" + quote(err.string());
  const int raw = std::system(cmd.c_str());
  Outcome r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

}  // namespace sinew::testing
