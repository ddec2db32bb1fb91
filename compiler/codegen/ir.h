// The straight-line IR that code generation lowers KernelSets into (CasADi-style flat
// instruction list). A value is an index into a vector of Instr; operands always refer to
// earlier values, so every vector of Instr is in a valid evaluation order.
//
// Two containers:
//  - Program: what lowering builds (compiler/codegen/lower.h). Values in creation order,
//    hash-consed, may contain dead values; outputs per kernel.
//  - Function: what the emitters print (compiler/codegen/schedule.h). Only live values,
//    in emission order (depth-first, kernel order, row-major entries), with sections for
//    evaluate_all.
// Leaves (Const, Input) are printed inline; every other value gets a temporary t0, t1, ...
#pragma once

#include <map>
#include <string>
#include <vector>

namespace sinew::codegen {

enum class Op { Const, Input, Add, Sub, Mul, Div, Neg, Call };
// Step: 1.0 for an argument > 0, else 0.0 (selects a cable's active path; emitted as a
// comparison, not a call).
enum class Fn { Sin, Cos, Tan, Asin, Acos, Atan, Atan2, Exp, Log, Abs, Sqrt, Pow, Step };
enum class InputKind { Q, Qd, P };

struct Instr {
  Op op = Op::Const;
  int a = -1, b = -1;              // operands (value indices); b only for binary ops / 2-arg calls
  double value = 0.0;              // Const
  InputKind input = InputKind::Q;  // Input
  int index = 0;                   // Input: q[index], qd[index] or p[index]
  Fn fn = Fn::Sin;                 // Call
  // sin/cos of the same argument, computed together: the index of the other one, else -1.
  int partner = -1;

  bool leaf() const { return op == Op::Const || op == Op::Input; }
};

// A lowered kernel set (or a single kernel): values plus, per kernel, its row-major
// entries as value indices.
struct Program {
  std::vector<Instr> values;
  std::vector<std::vector<int>> outputs;
};

// Straight-line code ready to print. code[i] only refers to code[j] with j < i.
// sections: for evaluate_all, code[0, sections[0]) is shared by several kernels and
// code[sections[k], sections[k+1]) (last: code.size()) is needed by kernel k alone, so it
// can be skipped when that kernel's output is not requested. A single-kernel Function has
// sections == {0}.
struct Function {
  std::vector<Instr> code;
  std::vector<std::vector<int>> outputs;
  std::vector<int> sections;

  // [begin, end) of kernel k's exclusive code.
  int section_end(int k) const {
    return k + 1 < static_cast<int>(sections.size()) ? sections[k + 1]
                                                     : static_cast<int>(code.size());
  }
};

// C name of a math function as emitted (without "std::"): "sin", "atan2", "fabs", "pow", ...
const char* fn_name(Fn fn);
int fn_arity(Fn fn);

// Operation counts of straight-line code. Subtractions and negations count as additions;
// a paired sin/cos counts once, as "sincos".
struct OpCounts {
  int add = 0, mul = 0, div = 0;
  std::map<std::string, int> calls;  // C function name -> count
  int total() const;
};
OpCounts count_ops(const Function& f);

// A double literal that reads back to the same value and is a double in C++:
// 17 significant digits (%.17g), always with a decimal point or an exponent.
// Non-finite values are an internal error (folding never produces them).
std::string format_double(double v);

}  // namespace sinew::codegen
