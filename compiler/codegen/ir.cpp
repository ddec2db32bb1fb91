#include "compiler/codegen/ir.h"

#include <cmath>
#include <cstdio>

#include "compiler/diagnostics.h"

namespace sinew::codegen {

const char* fn_name(Fn fn) {
  switch (fn) {
    case Fn::Sin:
      return "sin";
    case Fn::Cos:
      return "cos";
    case Fn::Tan:
      return "tan";
    case Fn::Asin:
      return "asin";
    case Fn::Acos:
      return "acos";
    case Fn::Atan:
      return "atan";
    case Fn::Atan2:
      return "atan2";
    case Fn::Exp:
      return "exp";
    case Fn::Log:
      return "log";
    case Fn::Abs:
      return "fabs";
    case Fn::Sqrt:
      return "sqrt";
    case Fn::Pow:
      return "pow";
    case Fn::Step:
      return "step";
  }
  SINEW_ASSERT(false, "fn_name: unknown Fn");
}

int fn_arity(Fn fn) { return fn == Fn::Atan2 || fn == Fn::Pow ? 2 : 1; }

int OpCounts::total() const {
  int n = add + mul + div;
  for (const auto& [name, count] : calls) n += count;
  return n;
}

OpCounts count_ops(const Function& f) {
  OpCounts c;
  for (size_t i = 0; i < f.code.size(); ++i) {
    const Instr& in = f.code[i];
    switch (in.op) {
      case Op::Const:
      case Op::Input:
        break;
      case Op::Add:
      case Op::Sub:
      case Op::Neg:
        ++c.add;
        break;
      case Op::Mul:
        ++c.mul;
        break;
      case Op::Div:
        ++c.div;
        break;
      case Op::Call:
        // a pair is counted at its first member only
        if (in.partner < 0)
          ++c.calls[fn_name(in.fn)];
        else if (in.partner > static_cast<int>(i))
          ++c.calls["sincos"];
        break;
    }
  }
  return c;
}

std::string format_double(double v) {
  SINEW_ASSERT(std::isfinite(v), "format_double: non-finite constant");
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  std::string s = buf;
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

}  // namespace sinew::codegen
