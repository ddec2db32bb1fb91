#include "compiler/codegen/lower.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <utility>

#include "compiler/codegen/cse.h"
#include "compiler/diagnostics.h"
#include "compiler/model/merge_powers.h"
#include "compiler/model/positive_step.h"

namespace sinew::codegen {
namespace {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_a;
using GiNaC::numeric;

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  // splitmix64 finaliser over the combination: cheap and well spread
  std::uint64_t z = h ^ (v + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2));
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

std::uint64_t hash_string(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a: same value on every platform
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

std::uint64_t hash_double(double d) {
  std::uint64_t bits;
  std::memcpy(&bits, &d, sizeof bits);
  return bits;
}

std::string str(const ex& e) {
  std::ostringstream s;
  s << e;
  return s.str();
}

struct InputRef {
  InputKind kind;
  int index;
};

// An expression e as s * C(e): C(e) is a canonical representative up to sign, h its key.
// GiNaC normalises the sign of a sum raised to an integer power by whichever term its
// hash order puts first ((a - b)^2 or (b - a)^2, (a - b)^-1 or -(b - a)^-1), and its hashes
// change from process to process (they are seeded with addresses). Keys and lowering go
// through C(e), so both forms lower to the same code.
struct Canon {
  std::uint64_t h;
  int s;  // +1 or -1
};

class Lowerer {
 public:
  Lowerer(const KernelSet& ks, Program& prog) : ks_(ks), prog_(prog), b_(prog) {
    add_inputs(ks.in.q, InputKind::Q);
    add_inputs(ks.in.qd, InputKind::Qd);
    add_inputs(ks.in.p, InputKind::P);
    for (const auto& [sym, def] : ks.temporaries) temporaries_.emplace(sym, merge_(def));
  }

  void set_kernel(const std::string& name) { kernel_ = name; }

  // the value of a kernel entry, its products merged first so that their shape does not
  // depend on GiNaC's address-seeded term order (merge_powers.h)
  int lower_entry(const ex& e) { return lower(merge_(e)); }

  // the value of e
  int lower(const ex& e) {
    int v = lower_c(e);
    return canon(e).s > 0 ? v : b_.neg(v);
  }

 private:
  void add_inputs(const std::vector<GiNaC::symbol>& syms, InputKind kind) {
    for (size_t i = 0; i < syms.size(); ++i)
      inputs_.emplace(syms[i], InputRef{kind, static_cast<int>(i)});
  }

  std::string where() const { return " in kernel '" + kernel_ + "' of model '" + ks_.model + "'"; }

  static bool is_exact_integer(const ex& e) {
    return is_a<numeric>(e) && ex_to<numeric>(e).is_integer();
  }

  static bool is_negative_number(const ex& e) {
    return is_a<numeric>(e) && ex_to<numeric>(e).is_real() && ex_to<numeric>(e).is_negative();
  }

  static std::uint64_t signed_key(const Canon& c) { return mix(c.h, c.s > 0 ? 1 : 2); }

  Canon canon(const ex& e) {
    auto it = canon_.find(e);
    if (it != canon_.end()) return it->second;
    Canon c{0, 1};
    if (is_a<GiNaC::symbol>(e) && temporaries_.count(e)) {
      c = canon(temporaries_.at(e));  // a temporary is its definition
    } else if (is_a<GiNaC::symbol>(e)) {
      auto in = inputs_.find(e);
      c.h = in != inputs_.end()
                ? mix(mix(1, static_cast<std::uint64_t>(in->second.kind)), in->second.index)
                : mix(2, hash_string(ex_to<GiNaC::symbol>(e).get_name()));
    } else if (is_a<numeric>(e)) {
      const numeric& n = ex_to<numeric>(e);
      if (is_negative_number(e)) c.s = -1;
      c.h = mix(mix(mix(3, hash_double(std::fabs(n.real().to_double()))),
                    hash_double(n.imag().to_double())),
                n.is_rational());
    } else if (is_a<GiNaC::add>(e)) {
      c = canon_sum(e);
    } else if (is_a<GiNaC::mul>(e)) {
      // |coefficient| * product of canonical factors; the signs multiply
      const std::uint64_t one = canon(GiNaC::ex(1)).h;
      std::uint64_t coeff = one;
      std::vector<std::uint64_t> keys;
      for (size_t i = 0; i < e.nops(); ++i) {
        Canon f = canon(e.op(i));
        c.s *= f.s;
        if (is_a<numeric>(e.op(i)))
          coeff = f.h;
        else
          keys.push_back(f.h);
      }
      std::sort(keys.begin(), keys.end());
      // -x and x share C = x, so a lone factor with |coefficient| 1 keeps its own key
      if (keys.size() == 1 && coeff == one) {
        c.h = keys[0];
      } else {
        c.h = mix(5, coeff);
        for (auto k : keys) c.h = mix(c.h, k);
      }
    } else if (is_a<GiNaC::power>(e)) {
      Canon base = canon(e.op(0)), expo = canon(e.op(1));
      if (is_exact_integer(e.op(1))) {
        // (s C)^n = s^n C^n
        if (ex_to<numeric>(e.op(1)).is_odd()) c.s = base.s;
        c.h = mix(mix(6, base.h), signed_key(expo));
      } else {
        c.h = mix(mix(7, signed_key(base)), signed_key(expo));
      }
    } else if (is_a<GiNaC::function>(e)) {
      c.h = mix(8, hash_string(ex_to<GiNaC::function>(e).get_name()));
      for (size_t i = 0; i < e.nops(); ++i) c.h = mix(c.h, signed_key(canon(e.op(i))));
    } else {
      // constants, and anything lowering will reject
      c.h = mix(9, hash_string(str(e)));
    }
    canon_.emplace(e, c);
    return c;
  }

  // C(sum): the sign that makes the term with the smallest key positive. Two terms can share
  // a key with opposite signs: x - x that GiNaC does not see, because one is a temporary
  // holding the other, or because the same factor is (a - b) in one product and (b - a) in
  // another (GiNaC normalises the sign of a sum factor only when its coefficients are exact,
  // and by its address-seeded term order). Such a pair reads the same whatever the sign of
  // the sum, so it must not choose the sign: that would leave the sign of the other terms,
  // and with it the key, to GiNaC's term order. The sign comes from the smallest key whose
  // terms do not cancel (their net count is not 0), and is + when all of them cancel. The
  // key is over all terms; a pair contributes the same two signed keys either way.
  Canon canon_sum(const ex& e) {
    std::vector<Canon> terms;
    for (size_t i = 0; i < e.nops(); ++i) terms.push_back(canon(e.op(i)));
    std::sort(terms.begin(), terms.end(), [](const Canon& x, const Canon& y) { return x.h < y.h; });
    Canon c{4, 1};
    for (size_t i = 0; i < terms.size();) {
      size_t j = i;
      int net = 0;
      for (; j < terms.size() && terms[j].h == terms[i].h; ++j) net += terms[j].s;
      if (net != 0) {
        c.s = net > 0 ? 1 : -1;
        break;
      }
      i = j;
    }
    std::vector<std::uint64_t> keys;
    for (Canon t : terms) keys.push_back(signed_key({t.h, t.s * c.s}));
    std::sort(keys.begin(), keys.end());
    for (auto k : keys) c.h = mix(c.h, k);
    return c;
  }

  // operands of a sum or product, by canonical key: independent of GiNaC's order
  std::vector<ex> sorted_ops(const ex& e) {
    std::vector<std::pair<std::uint64_t, ex>> keyed;
    for (size_t i = 0; i < e.nops(); ++i) keyed.emplace_back(canon(e.op(i)).h, e.op(i));
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<ex> ops;
    for (auto& [k, op] : keyed) ops.push_back(op);
    return ops;
  }

  double to_double(const numeric& n) {
    SINEW_ASSERT(n.is_real(), "complex constant " + str(n) + where());
    return n.to_double();
  }

  // the value of C(e)
  int lower_c(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    int v = lower_c_uncached(e);
    memo_.emplace(e, v);
    return v;
  }

  int lower_c_uncached(const ex& e) {
    if (is_a<numeric>(e)) return b_.constant(std::fabs(to_double(ex_to<numeric>(e))));
    if (is_a<GiNaC::constant>(e)) return b_.constant(to_double(ex_to<numeric>(e.evalf())));
    if (is_a<GiNaC::symbol>(e) && temporaries_.count(e)) return lower_c(temporaries_.at(e));
    if (is_a<GiNaC::symbol>(e)) {
      auto in = inputs_.find(e);
      SINEW_ASSERT(in != inputs_.end(), "symbol '" + ex_to<GiNaC::symbol>(e).get_name() +
                                            "' is not a kernel input (q, qd or p)" + where());
      return b_.input(in->second.kind, in->second.index);
    }
    if (is_a<GiNaC::add>(e)) return lower_add(e);
    if (is_a<GiNaC::mul>(e)) return lower_mul(e);
    if (is_a<GiNaC::power>(e)) return lower_power(e.op(0), e.op(1));
    if (is_a<GiNaC::function>(e)) return lower_function(e);
    SINEW_ASSERT(false, "unsupported expression '" + str(e) + "' (GiNaC class " +
                            ex_to<GiNaC::basic>(e).class_name() + ")" + where());
  }

  // C(sum) = positive canonical terms minus the others: no multiplications by -1
  int lower_add(const ex& e) {
    const int s = canon(e).s;
    std::vector<int> pos, neg;
    for (const ex& t : sorted_ops(e)) (s * canon(t).s > 0 ? pos : neg).push_back(lower_c(t));
    // x - x: two terms that lowered to the same value with opposite signs (GiNaC cannot
    // see it when one of them is a temporary holding the other) cancel
    for (auto n_it = neg.begin(); n_it != neg.end();) {
      auto p_it = std::find(pos.begin(), pos.end(), *n_it);
      if (p_it == pos.end()) {
        ++n_it;
        continue;
      }
      pos.erase(p_it);
      n_it = neg.erase(n_it);
    }
    if (pos.empty() && neg.empty()) return b_.constant(0.0);
    factor_common_values(pos, neg);
    factor_constants(pos, neg);
    // parameter-only terms first and summed on their own, so that their sum is one value
    // hoisting can move out of the call (hoist.h): p1 + (p2 + x) would keep two additions
    // per call, (p1 + p2) + x keeps one
    std::vector<int> pos_p, neg_p;
    split_parameter_only(pos, pos_p, true);
    split_parameter_only(neg, neg_p, true);
    int v = -1;
    if (!pos_p.empty()) v = sum(pos_p);
    if (!neg_p.empty()) {
      const int n_p = sum(neg_p);
      if (v >= 0)
        v = b_.sub(v, n_p);
      else
        neg.insert(neg.begin(), n_p);  // subtracted below, after a per-call term
    }
    size_t n = 0;
    for (int t : pos) v = v < 0 ? t : b_.add(v, t);
    if (v < 0) {
      v = b_.neg(neg[0]);  // only on a key collision: the first term is positive
      n = 1;
    }
    for (; n < neg.size(); ++n) v = b_.sub(v, neg[n]);
    return v;
  }

  // Terms key * rest of a sum that share their key become key * (the signed sum of their
  // rests). split(t, &key, &rest) says whether term t is such a product. Groups are taken in
  // term order, so the result does not depend on hashing.
  template <class Split>
  void factor_out(std::vector<int>& pos, std::vector<int>& neg, Split split) {
    std::vector<std::pair<int, std::vector<std::pair<int, bool>>>> groups;  // key -> (rest, +)
    for (int sign = 0; sign < 2; ++sign)
      for (int t : sign ? neg : pos) {
        int key = -1, rest = -1;
        if (!split(t, &key, &rest)) continue;
        auto g = std::find_if(groups.begin(), groups.end(),
                              [&](const auto& e) { return e.first == key; });
        if (g == groups.end()) {
          groups.push_back({key, {}});
          g = groups.end() - 1;
        }
        g->second.push_back({rest, sign == 0});
      }
    for (const auto& [key, members] : groups) {
      if (members.size() < 2) continue;
      // drop the members from pos and neg, then add key * (their signed sum)
      for (const auto& [rest, positive] : members) {
        std::vector<int>& from = positive ? pos : neg;
        for (auto it = from.begin(); it != from.end(); ++it) {
          int k2 = -1, r2 = -1;
          if (split(*it, &k2, &r2) && k2 == key && r2 == rest) {
            from.erase(it);
            break;
          }
        }
      }
      bool all_negative = true;
      for (const auto& [rest, positive] : members) all_negative = all_negative && !positive;
      int inner = -1;
      for (const auto& [rest, positive] : members)
        if (positive || all_negative) inner = inner < 0 ? rest : b_.add(inner, rest);
      if (!all_negative)
        for (const auto& [rest, positive] : members)
          if (!positive) inner = b_.sub(inner, rest);
      (all_negative ? neg : pos).push_back(b_.mul(key, inner));
    }
  }

  // x P + x Q - x R = x (P + Q - R) when P, Q, R read only parameters and constants: the
  // coefficient sum is one value that hoisting (hoist.h) moves out of the call, so the call
  // keeps one multiplication where it had three, and no addition. Recursive derivations
  // produce such sums wherever two composite quantities meet the same rotation entry.
  void factor_common_values(std::vector<int>& pos, std::vector<int>& neg) {
    factor_out(pos, neg, [&](int t, int* x, int* coeff) {
      const Instr& in = prog_.values[static_cast<size_t>(t)];
      if (in.op != Op::Mul) return false;
      const bool a_p = parameter_only(in.a, true), b_p = parameter_only(in.b, true);
      if (a_p == b_p) return false;
      *x = a_p ? in.b : in.a;
      *coeff = a_p ? in.a : in.b;
      return true;
    });
  }

  // c x + c y - c z = c (x + y - z): the terms of a sum that are one constant (not +-1)
  // times something share one multiplication. GiNaC distributes numbers over sums (2 (a +
  // b) is 2 a + 2 b), which this undoes where it costs multiplications.
  void factor_constants(std::vector<int>& pos, std::vector<int>& neg) {
    factor_out(pos, neg, [&](int t, int* c, int* x) {
      const Instr& in = prog_.values[static_cast<size_t>(t)];
      if (in.op != Op::Mul) return false;
      for (int side = 0; side < 2; ++side) {
        const int k = side ? in.b : in.a;
        const Instr& kv = prog_.values[static_cast<size_t>(k)];
        if (kv.op == Op::Const && kv.value != 1.0 && kv.value != -1.0) {
          *c = k;
          *x = side ? in.a : in.b;
          return true;
        }
      }
      return false;
    });
  }

  int sum(const std::vector<int>& terms) {
    int v = terms[0];
    for (size_t i = 1; i < terms.size(); ++i) v = b_.add(v, terms[i]);
    return v;
  }

  // whether value v reads a parameter and otherwise only constants (values are created in
  // dependency order, so the table is filled up to v on demand). Constants alone do not
  // count: moving them would only change which partial sums CSE can share.
  bool parameter_only(int v, bool constants = false) {
    const std::vector<Instr>& values = prog_.values;
    while (p_only_.size() < values.size()) {
      const Instr& in = values[p_only_.size()];
      // 0: reads q or qd; 1: constants only; 2: parameters and constants, at least one p
      char k;
      if (in.op == Op::Const) {
        k = 1;
      } else if (in.op == Op::Input) {
        k = in.input == InputKind::P ? 2 : 0;
      } else {
        const char a = in.a < 0 ? 1 : p_only_[static_cast<size_t>(in.a)];
        const char b = in.b < 0 ? 1 : p_only_[static_cast<size_t>(in.b)];
        k = a == 0 || b == 0 ? 0 : std::max(a, b);
      }
      p_only_.push_back(k);
    }
    return p_only_[static_cast<size_t>(v)] >= (constants ? 1 : 2);
  }

  // moves the parameter-only values of `values` (order kept) into `p_part`
  void split_parameter_only(std::vector<int>& values, std::vector<int>& p_part,
                            bool constants = false) {
    std::vector<int> rest;
    for (int v : values) (parameter_only(v, constants) ? p_part : rest).push_back(v);
    values = std::move(rest);
  }

  int product(const std::vector<int>& factors) {
    int v = factors[0];
    for (size_t i = 1; i < factors.size(); ++i) v = b_.mul(v, factors[i]);
    return v;
  }

  // no kernel input in e: a number, or an exact constant such as sqrt(3) or cos(1/5)
  bool is_constant(const ex& e) {
    if (is_a<numeric>(e) || is_a<GiNaC::constant>(e)) return true;
    if (is_a<GiNaC::symbol>(e)) return false;  // inputs; temporaries are never constant
    auto it = constant_.find(e);
    if (it != constant_.end()) return it->second;
    bool c = true;
    for (size_t i = 0; c && i < e.nops(); ++i) c = is_constant(e.op(i));
    constant_.emplace(e, c);
    return c;
  }

  double value_of(const ex& e) {
    const ex v = e.evalf();
    SINEW_ASSERT(is_a<numeric>(v), "constant '" + str(e) + "' has no numeric value" + where());
    return to_double(ex_to<numeric>(v));
  }

  // C(product) = coefficient * (numerator factors) / (denominator factors). Exact constant
  // factors (specs are exact: sqrt(3)/100 stays a radical) join the coefficient, so that
  // they cost no multiplication per call.
  int lower_mul(const ex& e) {
    double coeff = 1.0;
    std::vector<int> num, den;
    for (const ex& f : sorted_ops(e)) {
      if (is_a<numeric>(f))
        coeff *= std::fabs(to_double(ex_to<numeric>(f)));
      else if (is_constant(f))
        coeff *= canon(f).s * value_of(f);  // the value of C(f)
      else if (is_a<GiNaC::power>(f) && is_negative_number(f.op(1)))
        den.push_back(lower_power(f.op(0), -f.op(1)));
      else
        num.push_back(lower_c(f));
    }
    // the coefficient and the parameter-only factors multiply first, into one value that
    // hoisting can move out of the call: 2 * p1 * x is (2 * p1) * x. Without parameter
    // factors the coefficient comes last, so that x * y is shared with 2 * x * y.
    std::vector<int> num_p;
    split_parameter_only(num, num_p);
    const bool scaled = coeff != 1.0 && coeff != -1.0;
    int v = -1;
    if (!num_p.empty()) {
      v = product(num_p);
      if (scaled) v = b_.mul(b_.constant(coeff), v);
    }
    for (int f : num) v = v < 0 ? f : b_.mul(v, f);
    if (num_p.empty() && scaled) v = v < 0 ? b_.constant(coeff) : b_.mul(b_.constant(coeff), v);
    if (v < 0) v = b_.constant(1.0);
    if (coeff == -1.0) v = b_.neg(v);
    if (!den.empty()) v = b_.div(v, product(den));
    return v;
  }

  // x^n for integer n >= 1 by repeated squaring; hash-consing shares x*x between uses.
  int power_int(int x, long n) {
    int result = -1, sq = x;
    while (n > 0) {
      if (n & 1) result = result < 0 ? sq : b_.mul(result, sq);
      n >>= 1;
      if (n > 0) sq = b_.mul(sq, sq);
    }
    return result;
  }

  // C(base^expo); for an exact integer exponent that is C(base)^expo
  int lower_power(const ex& base, const ex& expo) {
    if (is_a<numeric>(expo) && ex_to<numeric>(expo).is_real()) {
      const numeric& n = ex_to<numeric>(expo);
      // exact rationals and floats that happen to be (half-)integers alike
      double twice = 2.0 * n.to_double();
      bool small = std::fabs(twice) < 1e9;
      bool half_integer = n.is_rational() ? (2 * n).is_integer() : twice == std::floor(twice);
      if (small && half_integer) {
        long m = std::lround(twice);  // expo = m / 2
        if (m == 0) return b_.constant(1.0);
        int x = n.is_integer() ? lower_c(base) : lower(base);
        long am = m < 0 ? -m : m;
        int v;
        if (am % 2 == 0) {
          v = power_int(x, am / 2);
        } else {
          int s = b_.call(Fn::Sqrt, x);
          v = am == 1 ? s : b_.mul(power_int(x, am / 2), s);
        }
        return m < 0 ? b_.div(b_.constant(1.0), v) : v;
      }
    }
    // operands in sequence: the order of a call's arguments is unspecified, and the order
    // in which values are made decides the operand order of commutative instructions
    const int b = lower(base);
    const int x = lower(expo);
    return b_.call(Fn::Pow, b, x);
  }

  int lower_function(const ex& e) {
    static const std::pair<unsigned, Fn> unary[] = {
        {GiNaC::sin_SERIAL::serial, Fn::Sin},   {GiNaC::cos_SERIAL::serial, Fn::Cos},
        {GiNaC::tan_SERIAL::serial, Fn::Tan},   {GiNaC::asin_SERIAL::serial, Fn::Asin},
        {GiNaC::acos_SERIAL::serial, Fn::Acos}, {GiNaC::atan_SERIAL::serial, Fn::Atan},
        {GiNaC::exp_SERIAL::serial, Fn::Exp},   {GiNaC::log_SERIAL::serial, Fn::Log},
        {GiNaC::abs_SERIAL::serial, Fn::Abs},   {positive_step_SERIAL::serial, Fn::Step}};
    const auto& f = ex_to<GiNaC::function>(e);
    unsigned serial = f.get_serial();
    if (serial == GiNaC::atan2_SERIAL::serial) {
      const int y = lower(e.op(0));  // in sequence, as in lower_power
      const int x = lower(e.op(1));
      return b_.call(Fn::Atan2, y, x);
    }
    for (const auto& [s, fn] : unary)
      if (s == serial) return b_.call(fn, lower(e.op(0)));
    SINEW_ASSERT(false, "unsupported function '" + f.get_name() + "' in '" + str(e) + "'" +
                            where() +
                            " (supported: sin cos tan asin acos atan atan2 exp log abs sqrt pow positive_step)");
  }

  const KernelSet& ks_;
  Program& prog_;
  Builder b_;
  std::string kernel_;
  GiNaC::exhashmap<InputRef> inputs_;
  GiNaC::exhashmap<ex> temporaries_;  // KernelSet::temporaries
  std::vector<char> p_only_;          // parameter_only: 0, 1 or 2 per value of prog_
  GiNaC::exhashmap<int> memo_;
  GiNaC::exhashmap<Canon> canon_;
  GiNaC::exhashmap<bool> constant_;
  PowerMerger merge_;
};

}  // namespace

Program lower(const KernelSet& ks, const std::vector<int>& kernels) {
  Program prog;
  Lowerer lw(ks, prog);
  for (int k : kernels) {
    SINEW_ASSERT(k >= 0 && k < static_cast<int>(ks.kernels.size()),
                 "lower: kernel index out of range");
    const Kernel& kernel = ks.kernels[k];
    lw.set_kernel(kernel.name);
    std::vector<int> entries;
    for (unsigned r = 0; r < kernel.value.rows(); ++r)
      for (unsigned c = 0; c < kernel.value.cols(); ++c)
        entries.push_back(lw.lower_entry(kernel.value(r, c)));
    prog.outputs.push_back(std::move(entries));
  }
  return prog;
}

}  // namespace sinew::codegen
