#include "compiler/model/positive_step.h"

namespace sinew {
namespace {

GiNaC::ex positive_step_eval(const GiNaC::ex& x) {
  if (GiNaC::is_a<GiNaC::numeric>(x) && GiNaC::ex_to<GiNaC::numeric>(x).is_real())
    return GiNaC::ex_to<GiNaC::numeric>(x).is_positive() ? 1 : 0;
  return positive_step(x).hold();
}

GiNaC::ex positive_step_evalf(const GiNaC::ex& x) {
  if (GiNaC::is_a<GiNaC::numeric>(x)) return positive_step_eval(x);
  return positive_step(x).hold();
}

GiNaC::ex positive_step_deriv(const GiNaC::ex&, unsigned) { return 0; }

}  // namespace

REGISTER_FUNCTION(positive_step, eval_func(positive_step_eval)
                                     .evalf_func(positive_step_evalf)
                                     .derivative_func(positive_step_deriv))

}  // namespace sinew
