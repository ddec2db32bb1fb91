// The hash that ties a generated model to the spec it came from (sinew_model_info::spec_hash):
// FNV-1a 64 of the spec file's bytes, as 16 lower-case hex digits. Computed by the compiler
// when it reads a spec and by the runtime when it checks that a linked or cached model is
// that spec's (sinew::open_model). Any byte changed gives another hash.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace sinew {

inline std::uint64_t fnv1a64(const std::string& text,
                             std::uint64_t h = 1469598103934665603ULL) {
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ULL;
  return h;
}

inline std::string hex64(std::uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

inline std::string spec_hash(const std::string& spec_text) { return hex64(fnv1a64(spec_text)); }

}  // namespace sinew
