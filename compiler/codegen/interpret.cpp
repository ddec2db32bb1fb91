#include "compiler/codegen/interpret.h"

#include <sstream>
#include <stdexcept>

namespace sinew {

InterpretedModel::InterpretedModel(KernelSet ks) : ks_(std::move(ks)) {}

void InterpretedModel::eval(int k, const double* q, const double* qd, const double* p,
                            double* out) const {
  const Kernel& kn = ks_.kernels.at(k);
  GiNaC::exmap values;
  for (size_t i = 0; i < ks_.in.q.size(); ++i) values[ks_.in.q[i]] = GiNaC::numeric(q[i]);
  if (qd)
    for (size_t i = 0; i < ks_.in.qd.size(); ++i) values[ks_.in.qd[i]] = GiNaC::numeric(qd[i]);
  for (size_t i = 0; i < ks_.in.p.size(); ++i) values[ks_.in.p[i]] = GiNaC::numeric(p[i]);
  for (int r = 0, e = 0; r < kn.rows(); ++r)
    for (int c = 0; c < kn.cols(); ++c, ++e) {
      GiNaC::ex v = kn.value(r, c).subs(values).evalf();
      if (!GiNaC::is_a<GiNaC::numeric>(v) || !GiNaC::ex_to<GiNaC::numeric>(v).is_real()) {
        std::ostringstream s;
        s << "interpreted model '" << ks_.model << "': kernel '" << kn.name << "' entry [" << r
          << "][" << c << "] is not a real number: " << v;
        throw std::runtime_error(s.str());
      }
      out[e] = GiNaC::ex_to<GiNaC::numeric>(v).to_double();
    }
}

}  // namespace sinew
