#include "compiler/verify_options.h"

#include <limits>

namespace sinew {

void set_verify_ranges(const Mechanism& mech, int nq, VerifyOptions& o) {
  const double inf = std::numeric_limits<double>::infinity();
  const size_t n = static_cast<size_t>(nq);
  o.q_lo.assign(n, -inf);
  o.q_hi.assign(n, inf);
  o.reference_q.assign(n, 0.0);
  for (size_t i = 0; i < n && i < mech.coords.size(); ++i) {
    const Coordinate& c = mech.coords[i];
    if (c.has_range) o.q_lo[i] = c.range_lo, o.q_hi[i] = c.range_hi;
    if (i < mech.reference_q.size()) o.reference_q[i] = mech.reference_q[i];
  }
}

}  // namespace sinew
