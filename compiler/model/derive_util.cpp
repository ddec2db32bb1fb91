#include "compiler/model/derive_util.h"

#include "compiler/model/differentiate.h"

namespace sinew {

using GiNaC::ex;
using GiNaC::matrix;

matrix column(const std::vector<ex>& v) {
  matrix m(v.size(), 1);
  for (size_t i = 0; i < v.size(); ++i) m(i, 0) = v[i];
  return m;
}

std::vector<ex> gradient(const ex& f, const std::vector<GiNaC::symbol>& q) {
  std::vector<ex> g;
  for (const auto& s : q) g.push_back(differentiate(f, s));
  return g;
}

matrix jacobian(const std::vector<ex>& v, const std::vector<GiNaC::symbol>& x) {
  matrix j(v.size(), x.size());
  for (size_t r = 0; r < v.size(); ++r)
    for (size_t c = 0; c < x.size(); ++c) j(r, c) = differentiate(v[r], x[c]);
  return j;
}

ex time_derivative(const ex& f, const SymbolicModel& m) {
  ex d = 0;
  for (size_t k = 0; k < m.q.size(); ++k) {
    const ex dk = differentiate(f, m.q[k]);
    if (!dk.is_zero()) d += dk * m.qd[k];
  }
  return d;
}

std::vector<ex> times_qd(const matrix& a, const SymbolicModel& m) {
  std::vector<ex> v(a.rows());
  for (unsigned r = 0; r < a.rows(); ++r) {
    ex s = 0;
    for (unsigned c = 0; c < a.cols(); ++c)
      if (!a(r, c).is_zero()) s += a(r, c) * m.qd[c];
    v[r] = s;
  }
  return v;
}

std::vector<std::string> axis_names(int dim) {
  if (dim == 2) return {"x", "y"};
  return {"x", "y", "z"};
}

}  // namespace sinew
