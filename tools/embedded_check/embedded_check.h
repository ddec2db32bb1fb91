// The embedded-readiness checker of generated kernels: parses a C++ source with libclang
// (Debian's libclang-14-dev) and proves, on its syntax tree, the promises of docs/codegen.md
// ("Kernels"): no heap allocation, no exceptions, no recursion, no mutable globals, no calls
// outside <cmath> and the functions defined in the same file, no loop without a constant
// bound. It also counts the floating-point operations of each function it finds, by the
// rules of the compiler's own count (compiler/codegen/ir.cpp count_ops), so the two can be
// compared (compare_with_sidecar). docs/embedded_check.md says what each rule looks at.
//
// This header has no libclang type in it: only the program and the targets that run the
// check link libclang (CMakeLists.txt, sinew_embedded_check).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace sinew::embedded {

// One broken rule at one place. rule: heap, exceptions, recursion, global, call, loop, parse.
struct Violation {
  std::string file;
  unsigned line = 0, column = 0;
  std::string rule, message;
  std::string str() const;  // "file:line:col: error: [rule] message"
};

// Floating-point operations of one function, counted as the compiler counts them: + - and
// unary minus on doubles are add (a minus directly on a literal is a negative constant and
// counts nothing), * mul, / div; a call counts under its C name (sin, sqrt, ...), a sin and
// a cos of the same argument in one function count once as sincos, `c ? 1.0 : 0.0` on a
// comparison with 0.0 is the step function (calls "step"). Integer arithmetic (loop
// counters, indices) counts nothing.
struct FlopCount {
  int add = 0, mul = 0, div = 0;
  std::map<std::string, int> calls;
  int total() const;
  bool operator==(const FlopCount& o) const {
    return add == o.add && mul == o.mul && div == o.div && calls == o.calls;
  }
};

struct FileReport {
  std::string file;
  std::vector<Violation> violations;
  std::map<std::string, FlopCount> functions;  // every function defined in the file
  bool ok() const { return violations.empty(); }
};

// Parses `path` as C++17 (extra_args: more compiler arguments, e.g. -I DIR; the folder of
// the file is always on the include path) and checks every rule. The rules are applied to
// what is written in the file itself; included headers are only read for the types.
FileReport check_file(const std::string& path, const std::vector<std::string>& extra_args = {});

// Compares the counts of a generated <model>.cpp with its sidecar <model>.json: each kernel
// function <model>_<kernel> with kernels[].ops, <model>_evaluate_all with evaluate_all.ops,
// <model>_prepare with evaluate_all.ops_prepare and <model>_evaluate_all_prepared with
// evaluate_all.ops_per_call. Returns one line per disagreement (and per function missing on
// either side); empty when they agree.
std::vector<std::string> compare_with_sidecar(const FileReport& report, const std::string& model,
                                              const std::string& json_path);

// The model files DIR/<model>/<model>.{cpp,h}, checked, and the .cpp's counts compared with
// DIR/<model>/<model>.json: every problem as one line ("file:line:col: ..." for a broken
// rule). Empty when the model is embedded-ready and the counts agree.
std::vector<std::string> check_model_dir(const std::string& dir, const std::string& model);

}  // namespace sinew::embedded
