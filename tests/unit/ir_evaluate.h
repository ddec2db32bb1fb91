// Evaluates a Function of the code generation IR (compiler/codegen/ir.h) directly, value by
// value in doubles: a reference for passes that rewrite the IR, independent of the emitters.
#pragma once

#include <cmath>
#include <vector>

#include "compiler/codegen/ir.h"

namespace sinew::codegen {

inline double ir_call(Fn fn, double a, double b) {
  switch (fn) {
    case Fn::Sin: return std::sin(a);
    case Fn::Cos: return std::cos(a);
    case Fn::Tan: return std::tan(a);
    case Fn::Asin: return std::asin(a);
    case Fn::Acos: return std::acos(a);
    case Fn::Atan: return std::atan(a);
    case Fn::Atan2: return std::atan2(a, b);
    case Fn::Exp: return std::exp(a);
    case Fn::Log: return std::log(a);
    case Fn::Abs: return std::fabs(a);
    case Fn::Sqrt: return std::sqrt(a);
    case Fn::Pow: return std::pow(a, b);
    case Fn::Step: return a > 0 ? 1.0 : 0.0;
  }
  return NAN;
}

// every output entry of f (outputs in order, each row-major) at (q, qd, p)
inline std::vector<double> ir_outputs(const Function& f, const std::vector<double>& q,
                           const std::vector<double>& qd, const std::vector<double>& p) {
  std::vector<double> v(f.code.size());
  for (size_t i = 0; i < f.code.size(); ++i) {
    const Instr& in = f.code[i];
    const double a = in.a >= 0 ? v[static_cast<size_t>(in.a)] : 0;
    const double b = in.b >= 0 ? v[static_cast<size_t>(in.b)] : 0;
    switch (in.op) {
      case Op::Const: v[i] = in.value; break;
      case Op::Input:
        v[i] = in.input == InputKind::Q ? q[in.index] : in.input == InputKind::Qd ? qd[in.index]
                                                                                 : p[in.index];
        break;
      case Op::Add: v[i] = a + b; break;
      case Op::Sub: v[i] = a - b; break;
      case Op::Mul: v[i] = a * b; break;
      case Op::Div: v[i] = a / b; break;
      case Op::Neg: v[i] = -a; break;
      case Op::Call: v[i] = ir_call(in.fn, a, b); break;
    }
  }
  std::vector<double> out;
  for (const auto& entries : f.outputs)
    for (int e : entries) out.push_back(v[static_cast<size_t>(e)]);
  return out;
}

}  // namespace sinew::codegen
