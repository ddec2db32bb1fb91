#include "compiler/model/merge_powers.h"

#include <vector>

namespace sinew {

using GiNaC::ex;
using GiNaC::ex_to;
using GiNaC::is_exactly_a;
using GiNaC::numeric;

namespace {

bool is_integer(const ex& e) { return is_exactly_a<numeric>(e) && ex_to<numeric>(e).is_integer(); }

// The product m with its factors rewritten as merge_powers.h says; m itself when nothing
// changes.
ex merge_factors(const ex& m) {
  struct Factor {
    ex base, expo;
    bool merged = false;  // absorbed by another factor
  };
  std::vector<Factor> fs;
  for (size_t i = 0; i < m.nops(); ++i) {
    const ex& f = m.op(i);
    if (is_exactly_a<GiNaC::power>(f))
      fs.push_back({f.op(0), f.op(1)});
    else
      fs.push_back({f, 1});
  }
  bool changed = false;
  int sign = 1;
  // a plain sum factor: GiNaC's sign for it under an integer power, read from x^-1, which
  // is -(-x)^-1 when GiNaC flips it (sums it would also rescale keep their form)
  for (Factor& f : fs) {
    if (!is_exactly_a<GiNaC::add>(f.base) || !f.expo.is_equal(1)) continue;
    const ex inv = GiNaC::pow(f.base, -1);
    if (is_exactly_a<GiNaC::mul>(inv) && inv.nops() == 2 && inv.op(1).is_equal(-1) &&
        is_exactly_a<GiNaC::power>(inv.op(0)) && inv.op(0).op(1).is_equal(-1)) {
      f.base = inv.op(0).op(0);
      sign = -sign;
      changed = true;
    }
  }
  // powers of one sum of either sign become one power: (-x)^n = (-1)^n x^n moves the sign
  // out of an integer power; a fractional one keeps its base
  for (size_t i = 0; i < fs.size(); ++i) {
    Factor& f = fs[i];
    if (f.merged || !is_exactly_a<GiNaC::add>(f.base) || !is_exactly_a<numeric>(f.expo)) continue;
    ex negated;
    for (size_t j = i + 1; j < fs.size() && !f.merged; ++j) {
      Factor& g = fs[j];
      if (g.merged || !is_exactly_a<numeric>(g.expo) || !is_exactly_a<GiNaC::add>(g.base))
        continue;
      if (g.base.is_equal(f.base)) {
        g.expo = g.expo + f.expo;
        f.merged = changed = true;
        continue;
      }
      if (negated.is_zero()) negated = -f.base;
      if (!g.base.is_equal(negated)) continue;
      // the integer one takes the other's base; f goes into g, whose index is later
      Factor* moved = is_integer(f.expo) ? &f : is_integer(g.expo) ? &g : nullptr;
      if (!moved) continue;  // sqrt(x) sqrt(-x): left alone
      if (ex_to<numeric>(moved->expo).is_odd()) sign = -sign;
      if (moved == &g) g.base = f.base;
      g.expo = g.expo + f.expo;
      f.merged = changed = true;
    }
  }
  if (!changed) return m;
  ex r = sign;
  for (const Factor& f : fs)
    if (!f.merged) r *= GiNaC::pow(f.base, f.expo);
  return r;
}

}  // namespace

ex PowerMerger::operator()(const ex& e) {
  if (e.nops() == 0) return e;  // symbols, numbers, constants
  auto it = memo_.find(e);
  if (it != memo_.end()) return it->second;
  ex r = e;
  if (is_exactly_a<GiNaC::add>(e) || is_exactly_a<GiNaC::mul>(e)) {
    // not e.map(): GiNaC rebuilds (and re-sorts) every sum and product it maps, changed or
    // not. A product's op(i) is a new power object at each call, hence is_equal.
    GiNaC::exvector ops;
    ops.reserve(e.nops());
    bool changed = false;
    for (size_t i = 0; i < e.nops(); ++i) {
      const ex o = e.op(i);
      ops.push_back((*this)(o));
      changed = changed || !ops.back().is_equal(o);
    }
    if (changed)
      r = is_exactly_a<GiNaC::add>(e) ? ex(GiNaC::add(ops)) : ex(GiNaC::mul(ops));
  } else {
    r = e.map(*this);  // powers, functions: the same object when no operand changed
  }
  if (is_exactly_a<GiNaC::mul>(r)) r = merge_factors(r);
  memo_.emplace(e, r);
  return r;
}

ex merge_powers(const ex& e) {
  PowerMerger m;
  return m(e);
}

}  // namespace sinew
