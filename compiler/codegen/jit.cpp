#include "compiler/codegen/jit.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>

#include "compiler/codegen/codegen.h"
#include "compiler/codegen/pipeline.h"
#include "runtime/spec_hash.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

std::string default_cache_dir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg && *xdg) return std::string(xdg) + "/sinew";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::string(home) + "/.cache/sinew";
  return "/tmp/sinew-cache";
}

std::string compiler_of(const JitOptions& opts) {
  if (!opts.compiler.empty()) return opts.compiler;
#ifdef SINEW_CXX_COMPILER
  return SINEW_CXX_COMPILER;
#else
  return "c++";
#endif
}

std::string hex_hash(const std::string& text) { return hex64(fnv1a64(text)); }

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// Runs cmd, returns its exit status and combined output.
int run(const std::string& cmd, std::string& output) {
  FILE* pipe = popen((cmd + " 2>&1").c_str(), "r");
  if (!pipe) return -1;
  char buf[4096];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) output.append(buf, n);
  return pclose(pipe);
}

std::vector<std::string> flags_of(const JitOptions& opts) {
  std::vector<std::string> flags = {"-O2",   "-std=c++17", "-shared", "-fPIC",
                                    "-Wall", "-Wextra",    "-Werror"};
  flags.insert(flags.end(), opts.extra_flags.begin(), opts.extra_flags.end());
  return flags;
}

// What of opts changes the shared object: the compiler, its flags and libraries, the emit
// options.
std::string options_key(const JitOptions& opts) {
  std::string key = compiler_of(opts);
  for (const auto& f : flags_of(opts)) key += '\0' + f;
  for (const auto& l : opts.libs) key += "\0lib " + l;
  key += opts.emit.vector_trig ? "\0vector_trig" : "";
  return key;
}

fs::path cache_root(const JitOptions& opts) {
  return opts.cache_dir.empty() ? default_cache_dir() : opts.cache_dir;
}

// cache_root/by-spec/<hash of spec_key and opts>: a one-line file naming the shared object
// (relative to cache_root, so that the cache directory can move)
fs::path record_of(const std::string& spec_key, const JitOptions& opts) {
  return cache_root(opts) / "by-spec" / hex_hash(spec_key + '\0' + options_key(opts));
}

}  // namespace

std::shared_ptr<KernelModel> jit_cached(const std::string& spec_key, const std::string& model,
                                        const std::string& spec_hash, const JitOptions& opts) {
  if (spec_key.empty()) return nullptr;
  std::ifstream in(record_of(spec_key, opts));
  std::string rel;
  if (!std::getline(in, rel) || rel.empty()) return nullptr;
  const fs::path so = cache_root(opts) / rel;
  std::error_code ec;
  if (!fs::exists(so, ec)) return nullptr;
  try {
    auto m = open_model_library(so.string(), model, spec_hash, "generated (jit: " + so.string() + ")");
    if (opts.verbose) std::cerr << "compiling " << model << " kernels (cached: yes, spec unchanged)\n";
    return m;
  } catch (const std::runtime_error&) {
    return nullptr;  // another model or spec under this record: derive and record again
  }
}

std::shared_ptr<KernelModel> jit_compile(const KernelSet& ks, const JitOptions& opts,
                                         const std::string& spec_key) {
  const codegen::LowerOptions lower = codegen::LowerOptions::for_vector_trig(opts.emit.vector_trig);
  GeneratedFiles files = emit_model(ks, codegen::lower_model(ks, {}, lower), opts.emit);
  const std::string cxx = compiler_of(opts);
  const std::vector<std::string> flags = flags_of(opts);
  std::string key = files.header + '\0' + files.source + '\0' + cxx;
  for (const auto& f : flags) key += '\0' + f;
  for (const auto& l : opts.libs) key += "\0lib " + l;

  const std::string dir_name = hex_hash(key);
  const fs::path dir = cache_root(opts) / dir_name;
  const fs::path so = dir / ("lib" + ks.model + ".so");
  const bool cached = fs::exists(so);
  if (opts.verbose)
    std::cerr << "compiling " << ks.model << " kernels (cached: " << (cached ? "yes" : "no")
              << ")\n";
  if (!cached) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("jit: cannot create " + dir.string() + ": " + ec.message());
    codegen::write_if_changed((dir / (ks.model + ".h")).string(), files.header);
    const fs::path src = dir / (ks.model + ".cpp");
    codegen::write_if_changed(src.string(), files.source);
    // compile to a private name and rename: a concurrent process never loads half a library
    const fs::path tmp = dir / ("lib" + ks.model + ".so.tmp." + std::to_string(getpid()));
    std::string cmd = shell_quote(cxx);
    for (const auto& f : flags) cmd += " " + shell_quote(f);
    cmd += " -o " + shell_quote(tmp.string()) + " " + shell_quote(src.string());
    for (const auto& l : opts.libs) cmd += " " + shell_quote(l);
    std::string output;
    if (run(cmd, output) != 0) {
      fs::remove(tmp, ec);
      throw std::runtime_error("jit: compiling model '" + ks.model + "' failed:\n" + cmd + "\n" +
                               output);
    }
    fs::rename(tmp, so, ec);
    if (ec) throw std::runtime_error("jit: cannot move " + tmp.string() + ": " + ec.message());
  }

  // the cache key hashes the source, which carries the spec hash: a model of another
  // spec here means the cache directory was tampered with
  std::shared_ptr<KernelModel> model;
  try {
    model = open_model_library(so.string(), ks.model, ks.desc.spec_hash,
                               "generated (jit: " + so.string() + ")");
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("jit: ") + e.what() + " (cache directory " +
                             dir.string() + ")");
  }
  if (!spec_key.empty()) {  // best effort: without the record the next open derives again
    const fs::path record = record_of(spec_key, opts);
    std::error_code ec;
    fs::create_directories(record.parent_path(), ec);
    const fs::path tmp = record.string() + ".tmp." + std::to_string(getpid());
    std::ofstream(tmp) << dir_name << "/lib" << ks.model << ".so\n";
    fs::rename(tmp, record, ec);
    if (ec) fs::remove(tmp, ec);
  }
  return model;
}

}  // namespace sinew
