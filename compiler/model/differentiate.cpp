#include "compiler/model/differentiate.h"
#include "compiler/model/merge_powers.h"
#include "compiler/model/positive_step.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::is_a;

namespace {

class Differentiator {
 public:
  explicit Differentiator(const GiNaC::symbol& x) : x_(x) {}

  ex d(const ex& e) {
    if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::constant>(e)) return 0;
    if (is_a<GiNaC::symbol>(e)) return e.is_equal(x_) ? 1 : 0;
    auto it = memo_.find(e);
    if (it != memo_.end()) return it->second;
    const ex r = uncached(e);
    memo_.emplace(e, r);
    return r;
  }

 private:
  ex uncached(const ex& e) {
    if (is_a<GiNaC::add>(e)) {
      ex s = 0;
      for (size_t i = 0; i < e.nops(); ++i) s += d(e.op(i));
      return s;
    }
    if (is_a<GiNaC::mul>(e)) {
      // product rule; the numeric coefficient is one of the factors with derivative 0
      ex s = 0;
      for (size_t i = 0; i < e.nops(); ++i) {
        const ex di = d(e.op(i));
        if (di.is_zero()) continue;
        ex rest = 1;
        for (size_t j = 0; j < e.nops(); ++j)
          if (j != i) rest *= e.op(j);
        s += rest * di;
      }
      return s;
    }
    if (is_a<GiNaC::power>(e)) {
      const ex& b = e.op(0);
      const ex& p = e.op(1);
      const ex db = d(b);
      if (is_a<GiNaC::numeric>(p)) return db.is_zero() ? ex(0) : p * GiNaC::pow(b, p - 1) * db;
      const ex dp = d(p);
      return e * (dp * GiNaC::log(b) + p * db / b);
    }
    if (is_a<GiNaC::function>(e)) return function(e);
    return e.diff(x_);
  }

  ex function(const ex& e) {
    const unsigned serial = GiNaC::ex_to<GiNaC::function>(e).get_serial();
    if (serial == GiNaC::atan2_SERIAL::serial) {
      const ex &y = e.op(0), &x = e.op(1);
      const ex dy = d(y), dx = d(x);
      if (dy.is_zero() && dx.is_zero()) return 0;
      return (x * dy - y * dx) / (x * x + y * y);
    }
    if (e.nops() != 1) return e.diff(x_);
    // selects a cable's active path: constant between switches (positive_step.h)
    if (serial == positive_step_SERIAL::serial) return 0;
    const ex& a = e.op(0);
    const ex da = d(a);
    if (da.is_zero()) return 0;
    if (serial == GiNaC::sin_SERIAL::serial) return GiNaC::cos(a) * da;
    if (serial == GiNaC::cos_SERIAL::serial) return -GiNaC::sin(a) * da;
    if (serial == GiNaC::tan_SERIAL::serial) return (1 + GiNaC::pow(e, 2)) * da;
    if (serial == GiNaC::exp_SERIAL::serial) return e * da;
    if (serial == GiNaC::log_SERIAL::serial) return da / a;
    if (serial == GiNaC::asin_SERIAL::serial) return da / GiNaC::sqrt(1 - a * a);
    if (serial == GiNaC::acos_SERIAL::serial) return -da / GiNaC::sqrt(1 - a * a);
    if (serial == GiNaC::atan_SERIAL::serial) return da / (1 + a * a);
    return e.diff(x_);  // abs and anything else: GiNaC's rules
  }

  const GiNaC::symbol& x_;
  GiNaC::exhashmap<ex> memo_;
};

}  // namespace

// on merged products, into merged products: a product whose powers GiNaC left unmerged in
// this run would have a derivative of another shape than in a run where it merged them
// (merge_powers.h)
ex differentiate(const ex& e, const GiNaC::symbol& x) {
  PowerMerger merge;
  return merge(Differentiator(x).d(merge(e)));
}

}  // namespace sinew
