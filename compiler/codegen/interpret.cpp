#include "compiler/codegen/interpret.h"

#include "compiler/codegen/codegen.h"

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

InterpretedModel::InterpretedModel(KernelSet ks) : ks_(std::move(ks)), desc_(ks_.desc) {
  // the description a generated model of the same set carries (emit_cpp.cpp), but the
  // flags of what each kernel reads: the derivation's declaration, not the lowered code's
  desc_.abi_version = SINEW_ABI_VERSION;
  desc_.compiler_version = kSinewVersion;
  desc_.q_units = ks_.in.q_units;
  desc_.p_units = ks_.in.p_units;
  for (const Kernel& k : ks_.kernels) {
    KernelDescription d;
    d.name = k.name;
    d.doc = k.doc;
    d.unit = k.unit;
    d.rows = k.rows();
    d.cols = k.cols();
    d.row_names = k.row_names;
    d.col_names = k.col_names;
    d.reads = (k.uses_qd ? SINEW_READS_QD : 0) | (ks_.in.p.empty() ? 0 : SINEW_READS_P);
    desc_.kernels.push_back(std::move(d));
  }
}

const GiNaC::exmap& InterpretedModel::values_at(const double* q, const double* qd,
                                                const double* p) const {
  const size_t nq = ks_.in.q.size(), nqd = qd ? ks_.in.qd.size() : 0, np = ks_.in.p.size();
  std::vector<double> point(q, q + nq);
  if (qd) point.insert(point.end(), qd, qd + nqd);
  point.insert(point.end(), p, p + np);
  // the same numbers as last time (a NaN never compares equal, so it is recomputed)
  if (have_last_ && last_has_qd_ == (qd != nullptr) && point == last_point_) return last_values_;
  GiNaC::exmap values;
  for (size_t i = 0; i < nq; ++i) values[ks_.in.q[i]] = GiNaC::numeric(q[i]);
  for (size_t i = 0; i < nqd; ++i) values[ks_.in.qd[i]] = GiNaC::numeric(qd[i]);
  for (size_t i = 0; i < np; ++i) values[ks_.in.p[i]] = GiNaC::numeric(p[i]);
  // temporaries in definition order: each refers only to inputs and earlier ones
  for (const auto& [sym, def] : ks_.temporaries) values[sym] = def.subs(values).evalf();
  last_values_ = std::move(values);
  last_point_ = std::move(point);
  last_has_qd_ = qd != nullptr;
  have_last_ = true;
  return last_values_;
}

void InterpretedModel::eval(int k, const double* q, const double* qd, const double* p,
                            double* out) const {
  const Kernel& kn = ks_.kernels.at(k);
  const GiNaC::exmap& values = values_at(q, qd, p);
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
