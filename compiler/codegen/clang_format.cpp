#include "compiler/codegen/clang_format.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace sinew::codegen {
namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

void warn_once(const std::string& why) {
  static bool warned = false;  // one warning per process is enough
  if (warned) return;
  warned = true;
  std::cerr << "sinew: warning: " << why << "; generated code is left unformatted\n";
}

}  // namespace

const std::string& find_clang_format() {
  static const std::string path = [] {
    const char* env = std::getenv("PATH");
    std::string dirs = env ? env : "";
    for (const char* name : {"clang-format", "clang-format-14"}) {
      std::stringstream ss(dirs);
      std::string dir;
      while (std::getline(ss, dir, ':')) {
        if (dir.empty()) continue;
        std::string candidate = dir + "/" + name;
        if (access(candidate.c_str(), X_OK) == 0) return candidate;
      }
    }
    return std::string();
  }();
  return path;
}

std::string clang_format(const std::string& text, const std::string& filename) {
  const std::string& exe = find_clang_format();
  if (exe.empty()) {
    warn_once("clang-format not found on PATH");
    return text;
  }
  const char* tmpdir = std::getenv("TMPDIR");
  std::string tmpl = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/sinew-fmt-XXXXXX";
  int fd = mkstemp(tmpl.data());
  if (fd < 0) {
    warn_once("cannot create a temporary file for clang-format");
    return text;
  }
  close(fd);
  { std::ofstream(tmpl, std::ios::binary) << text; }
  // the style is explicit, so no .clang-format lookup happens
  std::string cmd = shell_quote(exe) + " --style=" + shell_quote(kClangFormatStyle) +
                    " --assume-filename=" + shell_quote(filename) + " < " + shell_quote(tmpl) +
                    " 2>/dev/null";
  std::string out;
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe) {
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  }
  int rc = pipe ? pclose(pipe) : -1;
  std::remove(tmpl.c_str());
  if (rc != 0) {
    warn_once("clang-format (" + exe + ") failed");
    return text;
  }
  return out;
}

}  // namespace sinew::codegen
