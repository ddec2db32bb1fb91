#include "compiler/codegen/reassociate.h"

#include <algorithm>
#include <cstddef>

#include "compiler/codegen/cse.h"

namespace sinew::codegen {
namespace {

// Ready time of each value of a Program, extended as a Builder appends values.
class Latency {
 public:
  explicit Latency(const std::vector<Instr>& values) : values_(values) {}

  int ready(int v) {
    extend();
    return ready_[v];
  }

 private:
  void extend() {
    for (size_t i = ready_.size(); i < values_.size(); ++i) {
      const Instr& in = values_[i];
      bool p_only = in.op == Op::Const || (in.op == Op::Input && in.input == InputKind::P);
      int t = 0;
      if (!in.leaf()) {
        p_only = p_only_[in.a] && (in.b < 0 || p_only_[in.b]);
        t = std::max(ready_[in.a], in.b >= 0 ? ready_[in.b] : 0) +
            (in.op == Op::Call ? kCallLatency : 1);
      }
      p_only_.push_back(p_only);
      ready_.push_back(p_only ? 0 : t);
    }
  }

  const std::vector<Instr>& values_;
  std::vector<int> ready_;
  std::vector<bool> p_only_;
};

// Live uses of each value: operands of live values and output entries.
std::vector<int> live_uses(const Program& prog) {
  const size_t n = prog.values.size();
  std::vector<bool> live(n, false);
  std::vector<int> uses(n, 0);
  for (const auto& entries : prog.outputs)
    for (int e : entries) live[e] = true, ++uses[e];
  for (size_t i = n; i-- > 0;) {
    if (!live[i] || prog.values[i].leaf()) continue;
    for (int o : {prog.values[i].a, prog.values[i].b})
      if (o >= 0) live[o] = true, ++uses[o];
  }
  return uses;
}

bool additive(Op op) { return op == Op::Add || op == Op::Sub || op == Op::Neg; }

// A term of a cluster: value v of the new program, with a sign (products: always +1).
struct Term {
  int v;
  int sign;
  int ready;
  int seq;  // order of creation: the tie-break that keeps the output deterministic
};

class Regrouper {
 public:
  Regrouper(const Program& prog, Program& out)
      : prog_(prog), out_(out), uses_(live_uses(prog)), b_(out), lat_(out.values),
        nv_(prog.values.size(), -1) {}

  // out (the constructor's) with every cluster regrouped; returns how many had 3+ terms
  int run() {
    // a value is inside a cluster when its one use is an operation of the same kind; those
    // are not built on their own, only as terms of the cluster's root
    std::vector<int> user(prog_.values.size(), -1);
    for (size_t i = 0; i < prog_.values.size(); ++i) {
      const Instr& in = prog_.values[i];
      if (in.leaf() || uses_[i] == 0) continue;
      for (int o : {in.a, in.b})
        if (o >= 0) user[o] = static_cast<int>(i);
    }
    inner_.assign(prog_.values.size(), false);
    for (size_t i = 0; i < prog_.values.size(); ++i) {
      if (uses_[i] != 1 || user[i] < 0) continue;
      const Op op = prog_.values[i].op, up = prog_.values[user[i]].op;
      inner_[i] = (additive(op) && additive(up)) || (op == Op::Mul && up == Op::Mul);
    }
    for (size_t i = 0; i < prog_.values.size(); ++i) {
      if (uses_[i] == 0 || inner_[i]) continue;
      const Instr& in = prog_.values[i];
      if (additive(in.op) || in.op == Op::Mul) {
        std::vector<Term> terms;
        expand(static_cast<int>(i), 1, terms);
        if (terms.size() >= 3) ++count_;
        nv_[i] = in.op == Op::Mul ? product(terms) : sum(terms);
      } else {
        nv_[i] = b_.copy(in, nv_);
      }
    }
    for (const auto& entries : prog_.outputs) {
      out_.outputs.emplace_back();
      for (int e : entries) out_.outputs.back().push_back(nv_[e]);
    }
    return count_;
  }

 private:
  // the terms of the cluster rooted at v (a sum, a difference, a negation or a product),
  // each already built in the new program
  void expand(int v, int sign, std::vector<Term>& terms) {
    const Instr& in = prog_.values[v];
    auto term = [&](int o, int s) {
      if (inner_[o]) {
        expand(o, s, terms);
      } else {
        const int nv = nv_[o];
        terms.push_back({nv, s, lat_.ready(nv), seq_++});
      }
    };
    if (in.op == Op::Neg) {
      term(in.a, -sign);
    } else {
      term(in.a, sign);
      term(in.b, in.op == Op::Sub ? -sign : sign);
    }
  }

  // the two terms ready first, removed from terms
  std::pair<Term, Term> two_first(std::vector<Term>& terms) {
    auto first = [&] {
      auto it = std::min_element(terms.begin(), terms.end(), [](const Term& x, const Term& y) {
        return x.ready != y.ready ? x.ready < y.ready : x.seq < y.seq;
      });
      Term t = *it;
      terms.erase(it);
      return t;
    };
    Term x = first();
    Term y = first();
    return {x, y};
  }

  Term made(int v, int sign) { return {v, sign, lat_.ready(v), seq_++}; }

  int sum(std::vector<Term> terms) {
    while (terms.size() > 1) {
      auto [x, y] = two_first(terms);
      if (x.sign == y.sign) {
        terms.push_back(made(b_.add(x.v, y.v), x.sign));
      } else {
        const Term& pos = x.sign > 0 ? x : y;
        const Term& neg = x.sign > 0 ? y : x;
        terms.push_back(made(b_.sub(pos.v, neg.v), 1));
      }
    }
    return terms[0].sign > 0 ? terms[0].v : b_.neg(terms[0].v);
  }

  int product(std::vector<Term> terms) {
    while (terms.size() > 1) {
      auto [x, y] = two_first(terms);
      terms.push_back(made(b_.mul(x.v, y.v), 1));
    }
    return terms[0].v;
  }

  const Program& prog_;
  Program& out_;
  std::vector<int> uses_;
  std::vector<bool> inner_;
  Builder b_;
  Latency lat_;
  std::vector<int> nv_;  // old value -> new value
  int seq_ = 0;
  int count_ = 0;
};

}  // namespace

Program reassociate(const Program& prog, int* regrouped) {
  Program out;
  const int n = Regrouper(prog, out).run();
  if (regrouped) *regrouped = n;
  return out;
}

static int longest_path(const std::vector<Instr>& values,
                        const std::vector<std::vector<int>>& outputs) {
  Latency lat(values);
  int longest = 0;
  for (const auto& entries : outputs)
    for (int e : entries) longest = std::max(longest, lat.ready(e));
  return longest;
}

int critical_path(const Program& prog) { return longest_path(prog.values, prog.outputs); }
int critical_path(const Function& f) { return longest_path(f.code, f.outputs); }

}  // namespace sinew::codegen
