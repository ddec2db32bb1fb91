// Let: names intermediate values of a derivation as KernelSet::temporaries, and
// differentiates through them.
//
// A recursive algorithm (CRBA, RNEA) builds each quantity from its parent's or children's.
// Written as one GiNaC expression, body n's composite inertia would contain body n-1's
// several times, and so on down the chain: a DAG that GiNaC's subs, diff and printing walk
// as a tree, exponentially in the depth. With every non-trivial intermediate named, each
// expression is a few operations on symbols, and everything downstream is linear.
//
// diff(e, x) is forward-mode differentiation over the let-list: d e/dx = de/dx|explicit +
// sum over the temporaries u in e of de/du * du/dx, with du/dx itself a (memoised)
// temporary. That is how the Coriolis matrix C = 1/2 dh/dqd is obtained from the recursive h
// without expanding anything.
#pragma once

#include <ginac/ginac.h>

#include <map>
#include <utility>
#include <vector>

#include "compiler/mechanism/mechanism.h"
#include "compiler/model/kernel_set.h"

namespace sinew {

class Let {
 public:
  // Appends to ks.temporaries; ks must outlive the Let.
  explicit Let(KernelSet& ks);

  // e itself when it is trivial (a number, a symbol, a constant multiple of one, a
  // function of a symbol, or free of symbols); the temporary (or minus the temporary)
  // already holding e (or -e); else a new temporary holding e.
  GiNaC::ex operator()(const GiNaC::ex& e);
  Vec operator()(const Vec& v);
  GiNaC::matrix operator()(const GiNaC::matrix& m);

  // d e / d x through the temporaries (x: an input symbol, not a temporary).
  GiNaC::ex diff(const GiNaC::ex& e, const GiNaC::symbol& x);

 private:
  bool is_temporary(const GiNaC::ex& e) const;
  void temporaries_in(const GiNaC::ex& e, std::vector<GiNaC::ex>& out) const;
  GiNaC::ex derivative_of_temporary(const GiNaC::ex& t, const GiNaC::symbol& x);

  KernelSet& ks_;
  GiNaC::exhashmap<size_t> index_;        // temporary -> position in ks.temporaries
  GiNaC::exhashmap<GiNaC::ex> by_value_;  // definition -> its temporary
  GiNaC::exhashmap<unsigned> wrt_;        // x -> small id
  std::map<std::pair<size_t, unsigned>, GiNaC::ex> derivative_;  // (temporary, x id)
};

}  // namespace sinew
