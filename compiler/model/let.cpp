#include "compiler/model/let.h"

#include <string>

#include "compiler/model/differentiate.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::is_a;

Let::Let(KernelSet& ks) : ks_(ks) {
  for (size_t i = 0; i < ks.temporaries.size(); ++i) {
    index_.emplace(ks.temporaries[i].first, i);
    by_value_.emplace(ks.temporaries[i].second, ks.temporaries[i].first);
  }
}

namespace {

bool has_symbol(const ex& e) {
  if (is_a<GiNaC::symbol>(e)) return true;
  for (size_t i = 0; i < e.nops(); ++i)
    if (has_symbol(e.op(i))) return true;
  return false;
}

bool trivial(const ex& e) {
  if (is_a<GiNaC::numeric>(e) || is_a<GiNaC::symbol>(e) || is_a<GiNaC::constant>(e)) return true;
  if (is_a<GiNaC::mul>(e) && e.nops() == 2 && is_a<GiNaC::numeric>(e.op(1)) &&
      is_a<GiNaC::symbol>(e.op(0)))
    return true;
  if (is_a<GiNaC::function>(e) && e.nops() == 1 && is_a<GiNaC::symbol>(e.op(0))) return true;
  return !has_symbol(e);
}

}  // namespace

ex Let::operator()(const ex& e) {
  if (trivial(e)) return e;
  // One temporary per value: two temporaries with equal (or opposite) definitions would
  // hide x - x = 0 from GiNaC, and their relative sign in a sum would follow GiNaC's
  // address-seeded term order, which would make the output differ between runs.
  auto same = by_value_.find(e);
  if (same != by_value_.end()) return same->second;
  auto opposite = by_value_.find(-e);
  if (opposite != by_value_.end()) return -opposite->second;
  const GiNaC::symbol t("_let" + std::to_string(ks_.temporaries.size()));
  index_.emplace(t, ks_.temporaries.size());
  ks_.temporaries.emplace_back(t, e);
  by_value_.emplace(e, t);
  return t;
}

Vec Let::operator()(const Vec& v) {
  Vec out;
  for (const ex& e : v) out.push_back((*this)(e));
  return out;
}

GiNaC::matrix Let::operator()(const GiNaC::matrix& m) {
  GiNaC::matrix out(m.rows(), m.cols());
  for (unsigned r = 0; r < m.rows(); ++r)
    for (unsigned c = 0; c < m.cols(); ++c) out(r, c) = (*this)(m(r, c));
  return out;
}

bool Let::is_temporary(const ex& e) const { return is_a<GiNaC::symbol>(e) && index_.count(e); }

void Let::temporaries_in(const ex& e, std::vector<ex>& out) const {
  if (is_temporary(e)) {
    for (const ex& seen : out)
      if (seen.is_equal(e)) return;
    out.push_back(e);
    return;
  }
  for (size_t i = 0; i < e.nops(); ++i) temporaries_in(e.op(i), out);
}

ex Let::diff(const ex& e, const GiNaC::symbol& x) {
  // the explicit dependence (temporaries are symbols other than x: GiNaC gives 0 for them)
  ex d = differentiate(e, x);
  std::vector<ex> temps;
  temporaries_in(e, temps);
  for (const ex& t : temps) {
    const ex dt = derivative_of_temporary(t, x);
    if (!dt.is_zero()) d += differentiate(e, GiNaC::ex_to<GiNaC::symbol>(t)) * dt;
  }
  return d;
}

ex Let::derivative_of_temporary(const ex& t, const GiNaC::symbol& x) {
  const size_t i = index_.at(t);
  const unsigned id = wrt_.emplace(x, static_cast<unsigned>(wrt_.size())).first->second;
  auto it = derivative_.find({i, id});
  if (it != derivative_.end()) return it->second;
  // a copy: diff may append temporaries and reallocate ks_.temporaries
  const ex def = ks_.temporaries[i].second;
  const ex d = (*this)(diff(def, x));
  derivative_.emplace(std::make_pair(i, id), d);
  return d;
}

}  // namespace sinew
