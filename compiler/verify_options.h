// The states `sinew verify` draws from, read from a spec: the joint ranges (docs/spec.md
// `range`) where a coordinate has one, else +-VerifyOptions::q_span around reference_q.
#pragma once

#include "compiler/mechanism/mechanism.h"
#include "runtime/verify/verify.h"

namespace sinew {

// Fills o.q_lo, o.q_hi (+-inf where no range) and o.reference_q for a model of nq coordinates.
void set_verify_ranges(const Mechanism& mech, int nq, VerifyOptions& o);

}  // namespace sinew
