#include "compiler/codegen/cse.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

#include "compiler/diagnostics.h"

namespace sinew::codegen {

int Builder::intern(const Instr& in) {
  std::uint64_t bits = 0;
  if (in.op == Op::Const) std::memcpy(&bits, &in.value, sizeof bits);
  Key key{static_cast<int>(in.op),
          in.a,
          in.b,
          bits,
          in.op == Op::Input ? static_cast<int>(in.input) : 0,
          in.op == Op::Input ? in.index : 0,
          in.op == Op::Call ? static_cast<int>(in.fn) : 0};
  auto it = table_.find(key);
  if (it != table_.end()) return it->second;
  int v = static_cast<int>(prog_.values.size());
  prog_.values.push_back(in);
  table_.emplace(key, v);
  return v;
}

bool Builder::before(int a, int b) const {
  auto rank = [&](int v) {
    const Instr& in = at(v);
    if (in.op == Op::Const) return std::make_tuple(0, 0, 0, v);
    if (in.op == Op::Input) return std::make_tuple(1, static_cast<int>(in.input), in.index, 0);
    return std::make_tuple(2, 0, 0, v);
  };
  return rank(a) < rank(b);
}

int Builder::folded(double v) { return std::isfinite(v) ? constant(v) : -1; }

int Builder::constant(double v) {
  Instr in;
  in.op = Op::Const;
  in.value = v == 0.0 ? 0.0 : v;  // one zero: -0.0 and 0.0 print and share alike
  return intern(in);
}

int Builder::input(InputKind kind, int index) {
  Instr in;
  in.op = Op::Input;
  in.input = kind;
  in.index = index;
  return intern(in);
}

static Instr binary(Op op, int a, int b) {
  Instr in;
  in.op = op;
  in.a = a;
  in.b = b;
  return in;
}

int Builder::add(int a, int b) {
  if (is_const(a) && is_const(b)) {
    int f = folded(cval(a) + cval(b));
    if (f >= 0) return f;
  }
  if (is_const(a, 0.0)) return b;
  if (is_const(b, 0.0)) return a;
  if (is_const(b) && cval(b) < 0) return sub(a, constant(-cval(b)));
  if (is_const(a) && cval(a) < 0) return sub(b, constant(-cval(a)));
  if (at(b).op == Op::Neg) return sub(a, at(b).a);
  if (at(a).op == Op::Neg) return sub(b, at(a).a);
  if (before(b, a)) std::swap(a, b);
  return intern(binary(Op::Add, a, b));
}

int Builder::sub(int a, int b) {
  if (is_const(a) && is_const(b)) {
    int f = folded(cval(a) - cval(b));
    if (f >= 0) return f;
  }
  if (is_const(b, 0.0)) return a;
  if (is_const(a, 0.0)) return neg(b);
  if (is_const(b) && cval(b) < 0) return add(a, constant(-cval(b)));
  if (at(b).op == Op::Neg) return add(a, at(b).a);
  if (at(a).op == Op::Neg) return neg(add(at(a).a, b));  // -x - y = -(x + y)
  return intern(binary(Op::Sub, a, b));
}

int Builder::mul(int a, int b) {
  if (is_const(a) && is_const(b)) {
    int f = folded(cval(a) * cval(b));
    if (f >= 0) return f;
  }
  if (is_const(a, 0.0) || is_const(b, 0.0)) return constant(0.0);
  if (is_const(a, 1.0)) return b;
  if (is_const(b, 1.0)) return a;
  if (is_const(a, -1.0)) return neg(b);
  if (is_const(b, -1.0)) return neg(a);
  // signs move out of products, where sums and differences can absorb them
  if (at(a).op == Op::Neg && at(b).op == Op::Neg) return mul(at(a).a, at(b).a);
  if (at(a).op == Op::Neg) return neg(mul(at(a).a, b));
  if (at(b).op == Op::Neg) return neg(mul(a, at(b).a));
  if (before(b, a)) std::swap(a, b);
  return intern(binary(Op::Mul, a, b));
}

int Builder::div(int a, int b) {
  if (is_const(a) && is_const(b)) {
    int f = folded(cval(a) / cval(b));
    if (f >= 0) return f;
  }
  if (is_const(b, 1.0)) return a;
  if (is_const(b, -1.0)) return neg(a);
  if (is_const(a, 0.0) && !is_const(b, 0.0)) return constant(0.0);
  if (at(a).op == Op::Neg && at(b).op == Op::Neg) return div(at(a).a, at(b).a);
  if (at(a).op == Op::Neg) return neg(div(at(a).a, b));
  if (at(b).op == Op::Neg) return neg(div(a, at(b).a));
  return intern(binary(Op::Div, a, b));
}

int Builder::neg(int a) {
  if (is_const(a)) return constant(-cval(a));
  if (at(a).op == Op::Neg) return at(a).a;
  if (at(a).op == Op::Sub) return sub(at(a).b, at(a).a);  // -(x - y) = y - x
  Instr in;
  in.op = Op::Neg;
  in.a = a;
  return intern(in);
}

static double evaluate(Fn fn, double x, double y) {
  switch (fn) {
    case Fn::Sin:
      return std::sin(x);
    case Fn::Cos:
      return std::cos(x);
    case Fn::Tan:
      return std::tan(x);
    case Fn::Asin:
      return std::asin(x);
    case Fn::Acos:
      return std::acos(x);
    case Fn::Atan:
      return std::atan(x);
    case Fn::Atan2:
      return std::atan2(x, y);
    case Fn::Exp:
      return std::exp(x);
    case Fn::Log:
      return std::log(x);
    case Fn::Abs:
      return std::fabs(x);
    case Fn::Sqrt:
      return std::sqrt(x);
    case Fn::Pow:
      return std::pow(x, y);
    case Fn::Step:
      return x > 0 ? 1.0 : 0.0;
  }
  SINEW_ASSERT(false, "evaluate: unknown Fn");
}

int Builder::call(Fn fn, int a, int b) {
  SINEW_ASSERT((fn_arity(fn) == 2) == (b >= 0),
               std::string("Builder::call: wrong number of arguments for ") + fn_name(fn));
  if (is_const(a) && (b < 0 || is_const(b))) {
    int f = folded(evaluate(fn, cval(a), b < 0 ? 0.0 : cval(b)));
    if (f >= 0) return f;
  }
  Instr in;
  in.op = Op::Call;
  in.fn = fn;
  in.a = a;
  in.b = b;
  return intern(in);
}

int Builder::copy(const Instr& in, const std::vector<int>& nv) {
  switch (in.op) {
    case Op::Const:
      return constant(in.value);
    case Op::Input:
      return input(in.input, in.index);
    case Op::Add:
      return add(nv[in.a], nv[in.b]);
    case Op::Sub:
      return sub(nv[in.a], nv[in.b]);
    case Op::Mul:
      return mul(nv[in.a], nv[in.b]);
    case Op::Div:
      return div(nv[in.a], nv[in.b]);
    case Op::Neg:
      return neg(nv[in.a]);
    case Op::Call:
      return call(in.fn, nv[in.a], in.b >= 0 ? nv[in.b] : -1);
  }
  return -1;  // unreachable: every Op is handled above
}

}  // namespace sinew::codegen
