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

class Lowerer {
 public:
  Lowerer(const KernelSet& ks, Program& prog) : ks_(ks), b_(prog) {
    add_inputs(ks.in.q, InputKind::Q);
    add_inputs(ks.in.qd, InputKind::Qd);
    add_inputs(ks.in.p, InputKind::P);
  }

  void set_kernel(const std::string& name) { kernel_ = name; }

  int lower(const ex& e) {
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    int v = lower_uncached(e);
    memo_.emplace(e, v);
    return v;
  }

 private:
  void add_inputs(const std::vector<GiNaC::symbol>& syms, InputKind kind) {
    for (size_t i = 0; i < syms.size(); ++i)
      inputs_.emplace(syms[i], InputRef{kind, static_cast<int>(i)});
  }

  std::string where() const {
    return " in kernel '" + kernel_ + "' of model '" + ks_.model + "'";
  }

  // A key that orders operands independently of GiNaC's serial-based term order.
  std::uint64_t key(const ex& e) {
    auto it = keys_.find(e);
    if (it != keys_.end()) return it->second;
    std::uint64_t h;
    if (is_a<GiNaC::symbol>(e)) {
      auto in = inputs_.find(e);
      h = in != inputs_.end()
              ? mix(mix(1, static_cast<std::uint64_t>(in->second.kind)), in->second.index)
              : mix(2, hash_string(ex_to<GiNaC::symbol>(e).get_name()));
    } else if (is_a<numeric>(e)) {
      const numeric& n = ex_to<numeric>(e);
      h = mix(mix(mix(3, hash_double(n.real().to_double())), hash_double(n.imag().to_double())),
              n.is_rational());
    } else if (is_a<GiNaC::add>(e) || is_a<GiNaC::mul>(e)) {
      std::vector<std::uint64_t> ks;
      for (size_t i = 0; i < e.nops(); ++i) ks.push_back(key(e.op(i)));
      std::sort(ks.begin(), ks.end());
      h = is_a<GiNaC::add>(e) ? 4 : 5;
      for (auto k : ks) h = mix(h, k);
    } else if (is_a<GiNaC::function>(e)) {
      h = mix(6, hash_string(ex_to<GiNaC::function>(e).get_name()));
      for (size_t i = 0; i < e.nops(); ++i) h = mix(h, key(e.op(i)));
    } else {
      // power (ordered operands) and anything lowering will reject
      h = mix(7, hash_string(ex_to<GiNaC::basic>(e).class_name()));
      for (size_t i = 0; i < e.nops(); ++i) h = mix(h, key(e.op(i)));
    }
    keys_.emplace(e, h);
    return h;
  }

  std::vector<ex> sorted_ops(const ex& e) {
    std::vector<std::pair<std::uint64_t, ex>> keyed;
    for (size_t i = 0; i < e.nops(); ++i) keyed.emplace_back(key(e.op(i)), e.op(i));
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

  int lower_uncached(const ex& e) {
    if (is_a<numeric>(e)) return b_.constant(to_double(ex_to<numeric>(e)));
    if (is_a<GiNaC::constant>(e)) return b_.constant(to_double(ex_to<numeric>(e.evalf())));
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

  static bool negative_term(const ex& t) {
    if (is_a<numeric>(t)) return ex_to<numeric>(t).is_real() && ex_to<numeric>(t).is_negative();
    if (!is_a<GiNaC::mul>(t)) return false;
    for (size_t i = 0; i < t.nops(); ++i)
      if (is_a<numeric>(t.op(i)))
        return ex_to<numeric>(t.op(i)).is_real() && ex_to<numeric>(t.op(i)).is_negative();
    return false;
  }

  int lower_add(const ex& e) {
    std::vector<int> pos, neg;
    for (const ex& t : sorted_ops(e)) {
      if (negative_term(t))
        neg.push_back(lower(-t));
      else
        pos.push_back(lower(t));
    }
    int v;
    size_t n = 0;
    if (!pos.empty()) {
      v = pos[0];
      for (size_t i = 1; i < pos.size(); ++i) v = b_.add(v, pos[i]);
    } else {
      v = b_.neg(neg[0]);
      n = 1;
    }
    for (; n < neg.size(); ++n) v = b_.sub(v, neg[n]);
    return v;
  }

  int product(const std::vector<int>& factors) {
    int v = factors[0];
    for (size_t i = 1; i < factors.size(); ++i) v = b_.mul(v, factors[i]);
    return v;
  }

  // coefficient * (numerator factors) / (denominator factors)
  int lower_mul(const ex& e) {
    numeric coeff = 1;
    std::vector<int> num, den;
    for (const ex& f : sorted_ops(e)) {
      if (is_a<numeric>(f)) {
        coeff = coeff * ex_to<numeric>(f);
      } else if (is_a<GiNaC::power>(f) && is_a<numeric>(f.op(1)) &&
                 ex_to<numeric>(f.op(1)).is_real() && ex_to<numeric>(f.op(1)).is_negative()) {
        den.push_back(lower_power(f.op(0), -f.op(1)));
      } else {
        num.push_back(lower(f));
      }
    }
    double c = to_double(coeff);
    int v = -1;
    if (!num.empty()) v = product(num);
    if (c != 1.0 || v < 0) v = v < 0 ? b_.constant(c) : b_.mul(b_.constant(c), v);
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
        int x = lower(base);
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
    return b_.call(Fn::Pow, lower(base), lower(expo));
  }

  int lower_function(const ex& e) {
    static const std::pair<unsigned, Fn> unary[] = {
        {GiNaC::sin_SERIAL::serial, Fn::Sin},   {GiNaC::cos_SERIAL::serial, Fn::Cos},
        {GiNaC::tan_SERIAL::serial, Fn::Tan},   {GiNaC::asin_SERIAL::serial, Fn::Asin},
        {GiNaC::acos_SERIAL::serial, Fn::Acos}, {GiNaC::atan_SERIAL::serial, Fn::Atan},
        {GiNaC::exp_SERIAL::serial, Fn::Exp},   {GiNaC::log_SERIAL::serial, Fn::Log},
        {GiNaC::abs_SERIAL::serial, Fn::Abs}};
    const auto& f = ex_to<GiNaC::function>(e);
    unsigned serial = f.get_serial();
    if (serial == GiNaC::atan2_SERIAL::serial) return b_.call(Fn::Atan2, lower(e.op(0)), lower(e.op(1)));
    for (const auto& [s, fn] : unary)
      if (s == serial) return b_.call(fn, lower(e.op(0)));
    SINEW_ASSERT(false, "unsupported function '" + f.get_name() + "' in '" + str(e) + "'" +
                            where() +
                            " (supported: sin cos tan asin acos atan atan2 exp log abs sqrt pow)");
  }

  const KernelSet& ks_;
  Builder b_;
  std::string kernel_;
  GiNaC::exhashmap<InputRef> inputs_;
  GiNaC::exhashmap<int> memo_;
  GiNaC::exhashmap<std::uint64_t> keys_;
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
      for (unsigned c = 0; c < kernel.value.cols(); ++c) entries.push_back(lw.lower(kernel.value(r, c)));
    prog.outputs.push_back(std::move(entries));
  }
  return prog;
}

}  // namespace sinew::codegen
