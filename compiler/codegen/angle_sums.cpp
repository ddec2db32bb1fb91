#include "compiler/codegen/angle_sums.h"

#include <cmath>
#include <map>
#include <optional>
#include <utility>

#include "compiler/codegen/cse.h"

namespace sinew::codegen {
namespace {

// An integer combination of coordinates: q index -> coefficient (no zero entries).
using Angle = std::map<int, int>;

Angle scaled(const Angle& a, int k) {
  Angle r;
  if (k != 0)
    for (const auto& [i, c] : a) r[i] = k * c;
  return r;
}

Angle combined(const Angle& a, const Angle& b, int sign) {
  Angle r = a;
  for (const auto& [i, c] : b)
    if ((r[i] += sign * c) == 0) r.erase(i);
  return r;
}

// sign * fn(angle), angle non-empty with a positive first coefficient (cos(-a) = cos a,
// sin(-a) = -sin a), so each function of each combination has one form
struct Trig {
  Fn fn = Fn::Sin;
  Angle angle;
  int sign = 1;
};

// A sum of terms coef * fn(angle) in canonical angles; the empty angle holds the constant
// (cos 0 = 1; sin 0 terms vanish).
class TermSum {
 public:
  void add(Fn fn, Angle angle, double coef) {
    if (angle.empty()) {
      if (fn == Fn::Cos) put({Fn::Cos, {}}, coef);
      return;
    }
    if (angle.begin()->second < 0) {
      angle = scaled(angle, -1);
      if (fn == Fn::Sin) coef = -coef;
    }
    put({fn, std::move(angle)}, coef);
  }

  // the one term of coefficient +-1, when that is all there is
  std::optional<Trig> single() const {
    if (terms_.size() != 1) return std::nullopt;
    const auto& [key, coef] = *terms_.begin();
    if (key.second.empty() || std::fabs(coef) != 1.0) return std::nullopt;
    return Trig{key.first, key.second, coef > 0 ? 1 : -1};
  }

 private:
  using Key = std::pair<Fn, Angle>;
  void put(Key key, double coef) {
    // halves of +-1 add up exactly, so a cancelled term is exactly zero
    if ((terms_[key] += coef) == 0.0) terms_.erase(key);
  }
  std::map<Key, double> terms_;
};

// (x * y) as terms by the product-to-sum identities, scaled by sign
void add_product(TermSum& s, const Trig& x, const Trig& y, int sign) {
  const double h = 0.5 * sign * x.sign * y.sign;
  const Angle plus = combined(x.angle, y.angle, 1), minus = combined(x.angle, y.angle, -1);
  if (x.fn == Fn::Cos && y.fn == Fn::Cos) {
    s.add(Fn::Cos, minus, h), s.add(Fn::Cos, plus, h);
  } else if (x.fn == Fn::Sin && y.fn == Fn::Sin) {
    s.add(Fn::Cos, minus, h), s.add(Fn::Cos, plus, -h);
  } else if (x.fn == Fn::Sin) {  // sin A cos B
    s.add(Fn::Sin, plus, h), s.add(Fn::Sin, minus, h);
  } else {  // cos A sin B
    s.add(Fn::Sin, plus, h), s.add(Fn::Sin, minus, -h);
  }
}

class Recogniser {
 public:
  explicit Recogniser(const Program& p) : p_(p), angle_(p.values.size()), trig_(p.values.size()) {}

  // Called in value order: operands are done before their users.
  void visit(int v) {
    const Instr& in = p_.values[v];
    angle_[v] = angle_of(in);
    trig_[v] = trig_of(in);
  }
  const std::optional<Trig>& trig(int v) const { return trig_[v]; }
  // +-sin/cos of a combination, computed from other values (not itself a call)
  bool composed(int v) const { return trig_[v] && p_.values[v].op != Op::Call; }

 private:
  std::optional<Angle> angle_of(const Instr& in) const {
    switch (in.op) {
      case Op::Input:
        if (in.input == InputKind::Q) return Angle{{in.index, 1}};
        return std::nullopt;
      case Op::Const:
        if (in.value == 0.0) return Angle{};
        return std::nullopt;
      case Op::Add:
      case Op::Sub:
        if (angle_[in.a] && angle_[in.b])
          return combined(*angle_[in.a], *angle_[in.b], in.op == Op::Add ? 1 : -1);
        return std::nullopt;
      case Op::Neg:
        if (angle_[in.a]) return scaled(*angle_[in.a], -1);
        return std::nullopt;
      case Op::Mul: {
        // integer * combination
        const Instr& a = p_.values[in.a];
        if (a.op == Op::Const && a.value == std::round(a.value) && std::fabs(a.value) < 1e6 &&
            angle_[in.b])
          return scaled(*angle_[in.b], static_cast<int>(a.value));
        return std::nullopt;
      }
      default:
        return std::nullopt;
    }
  }

  std::optional<Trig> trig_of(const Instr& in) const {
    if (in.op == Op::Call && (in.fn == Fn::Sin || in.fn == Fn::Cos)) {
      if (!angle_[in.a] || angle_[in.a]->empty()) return std::nullopt;
      TermSum s;
      s.add(in.fn, *angle_[in.a], 1.0);
      return s.single();
    }
    if (in.op == Op::Neg && trig_[in.a]) {
      Trig t = *trig_[in.a];
      t.sign = -t.sign;
      return t;
    }
    if (in.op != Op::Add && in.op != Op::Sub) return std::nullopt;
    const Instr& x = p_.values[in.a];
    const Instr& y = p_.values[in.b];
    if (x.op != Op::Mul || y.op != Op::Mul) return std::nullopt;
    if (!trig_[x.a] || !trig_[x.b] || !trig_[y.a] || !trig_[y.b]) return std::nullopt;
    TermSum s;
    add_product(s, *trig_[x.a], *trig_[x.b], 1);
    add_product(s, *trig_[y.a], *trig_[y.b], in.op == Op::Add ? 1 : -1);
    return s.single();
  }

  const Program& p_;
  std::vector<std::optional<Angle>> angle_;
  std::vector<std::optional<Trig>> trig_;
};

// the combination as a sum of coordinates, in index order (prefix sums share their values)
int build_angle(Builder& b, const Angle& a) {
  int v = -1;
  for (const auto& [i, c] : a) {
    const int q = b.input(InputKind::Q, i);
    const int k = std::abs(c);
    const int term = k == 1 ? q : b.mul(b.constant(k), q);
    v = v < 0 ? (c > 0 ? term : b.neg(term)) : (c > 0 ? b.add(v, term) : b.sub(v, term));
  }
  return v;
}

}  // namespace

Program direct_angle_sums(const Program& prog, int* replaced) {
  Program out;
  Builder b(out);
  Recogniser rec(prog);
  std::vector<int> nv(prog.values.size(), -1);  // old value -> new value
  int count = 0;
  for (size_t i = 0; i < prog.values.size(); ++i) {
    const int v = static_cast<int>(i);
    rec.visit(v);
    const Instr& in = prog.values[i];
    if (rec.composed(v)) {
      const Trig& t = *rec.trig(v);
      const int call = b.call(t.fn, build_angle(b, t.angle));
      nv[i] = t.sign > 0 ? call : b.neg(call);
      ++count;
      continue;
    }
    nv[i] = b.copy(in, nv);
  }
  for (const auto& entries : prog.outputs) {
    out.outputs.emplace_back();
    for (int e : entries) out.outputs.back().push_back(nv[e]);
  }
  if (replaced) *replaced = count;
  return out;
}

}  // namespace sinew::codegen
