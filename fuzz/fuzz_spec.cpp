// libFuzzer harness for the spec front end (docs/fuzzing.md): the input bytes are a spec's
// YAML text. It is parsed and resolved (parse_mechanism: compiler/spec + compiler/mechanism),
// summarised as `sinew check` does, and, for models up to kMaxBuild coordinates, built
// (build_model: kinematics, cable geometry and energy at the reference configuration, the
// builder's own checks). Kernels are not derived (too slow per input; see docs/limits.md).
//
// A rejection must be a sinew::UserError with a location in the input (line >= 1): any other
// exception type, a UserError without a line, a crash, a sanitizer report, a leak or a
// timeout is a finding. Inputs over kMaxInput bytes are skipped (run with -max_len=65536).
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <typeinfo>

#include "compiler/mechanism/resolve.h"
#include "compiler/model/symbolic_model.h"

namespace {

constexpr size_t kMaxInput = 64 * 1024;
constexpr size_t kMaxBuild = 12;  // coordinates; building is symbolic and grows with the tree
const char* const kFile = "fuzz.yaml";

[[noreturn]] void finding(const std::string& what, const std::string& text) {
  std::fprintf(stderr, "fuzz_spec: FINDING: %s\n--- input (%zu bytes) ---\n%s\n---\n",
               what.c_str(), text.size(), text.size() < 4096 ? text.c_str() : "(long)");
  std::abort();
}

void check_user_error(const sinew::UserError& e, const std::string& text) {
  if (e.loc().file != kFile) finding("UserError names another file: " + std::string(e.what()), text);
  if (e.loc().line < 1 || e.loc().col < 1)
    finding("UserError without a location: " + std::string(e.what()), text);
  if (e.hint().empty()) finding("UserError without a hint: " + std::string(e.what()), text);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > kMaxInput) return -1;  // not added to the corpus
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const sinew::Mechanism mech = sinew::parse_mechanism(text, kFile);
    const std::string summary = sinew::summarize(mech);
    if (summary.empty()) finding("empty summary", text);
    if (mech.coords.size() <= kMaxBuild && mech.bodies.size() <= 2 * kMaxBuild) {
      const sinew::SymbolicModel model = sinew::build_model(mech);
      if (model.q.size() != mech.coords.size()) finding("build lost coordinates", text);
    }
  } catch (const sinew::UserError& e) {
    check_user_error(e, text);
  } catch (const std::exception& e) {
    finding(std::string("exception ") + typeid(e).name() + ": " + e.what(), text);
  } catch (...) {
    finding("non-standard exception", text);
  }
  return 0;
}
