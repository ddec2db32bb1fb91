#include "compiler/codegen/interpret.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace sinew {

// evalf takes x^2.0 of a negative x through the complex logarithm and leaves an imaginary
// part of rounding size; anything larger is a genuinely complex value.
static bool negligibly_complex(const GiNaC::numeric& n) {
  if (n.is_real()) return true;
  double re = n.real().to_double(), im = n.imag().to_double();
  return std::fabs(im) <= 1e-14 * std::max(1.0, std::fabs(re));
}

InterpretedModel::InterpretedModel(KernelSet ks) : ks_(std::move(ks)) {}

void InterpretedModel::eval(int k, const double* q, const double* qd, const double* p,
                            double* out) const {
  const Kernel& kn = ks_.kernels.at(k);
  GiNaC::exmap values;
  for (size_t i = 0; i < ks_.in.q.size(); ++i) values[ks_.in.q[i]] = GiNaC::numeric(q[i]);
  if (qd)
    for (size_t i = 0; i < ks_.in.qd.size(); ++i) values[ks_.in.qd[i]] = GiNaC::numeric(qd[i]);
  for (size_t i = 0; i < ks_.in.p.size(); ++i) values[ks_.in.p[i]] = GiNaC::numeric(p[i]);
  // temporaries in definition order: each refers only to inputs and earlier ones
  for (const auto& [sym, def] : ks_.temporaries) values[sym] = def.subs(values).evalf();
  for (int r = 0, e = 0; r < kn.rows(); ++r)
    for (int c = 0; c < kn.cols(); ++c, ++e) {
      GiNaC::ex v = kn.value(r, c).subs(values).evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(v) || !negligibly_complex(GiNaC::ex_to<GiNaC::numeric>(v))) {
        std::ostringstream s;
        s << "interpreted model '" << ks_.model << "': kernel '" << kn.name << "' entry [" << r
          << "][" << c << "] is not a real number: " << v;
        throw std::runtime_error(s.str());
      }
      out[e] = GiNaC::ex_to<GiNaC::numeric>(v).real().to_double();
    }
}

}  // namespace sinew
