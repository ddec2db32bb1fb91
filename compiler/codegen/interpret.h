// The interpreted backend: evaluates a KernelSet's expressions by GiNaC substitution and
// evalf. It shares nothing with the IR (compiler/codegen/ir.h) or the emitters, so it is an
// independent check of lowering and of the generated code. Slow (microseconds to
// milliseconds per kernel); for tests and for models not compiled yet.
#pragma once

#include <string>
#include <vector>

#include "compiler/model/kernel_set.h"
#include "runtime/kernel_model.h"

namespace sinew {

class InterpretedModel : public KernelModel {
 public:
  explicit InterpretedModel(KernelSet ks);

  const std::string& name() const override { return ks_.model; }
  int nq() const override { return static_cast<int>(ks_.in.q.size()); }
  int np() const override { return static_cast<int>(ks_.in.p.size()); }
  const std::vector<std::string>& q_names() const override { return ks_.in.q_names; }
  const std::vector<std::string>& p_names() const override { return ks_.in.p_names; }
  const std::vector<double>& p_defaults() const override { return ks_.in.p_defaults; }
  int nkernels() const override { return static_cast<int>(ks_.kernels.size()); }
  const std::string& kernel_name(int k) const override { return ks_.kernels[k].name; }
  KernelShape shape(int k) const override { return {ks_.kernels[k].rows(), ks_.kernels[k].cols()}; }
  // q: nq values, qd: nq values or null (then qd symbols stay symbols, and a kernel that
  // reads them throws), p: np values, out: rows*cols, row-major.
  // Throws std::runtime_error naming model, kernel and entry when an entry does not
  // evaluate to a real number (an imaginary part of rounding size, as evalf leaves for
  // x^2.0 with x < 0, is dropped). Not thread-safe (GiNaC is not; and the values of the
  // temporaries at the last point are kept, since callers evaluate every kernel at a point
  // before moving on and the temporaries are most of the work).
  void eval(int k, const double* q, const double* qd, const double* p, double* out) const override;
  std::string backend() const override { return "interpreted (GiNaC)"; }
  const ModelDescription& description() const override { return desc_; }

  const KernelSet& kernel_set() const { return ks_; }

 private:
  // the inputs and temporaries bound to numbers, at the point of the last call
  const GiNaC::exmap& values_at(const double* q, const double* qd, const double* p) const;

  KernelSet ks_;
  ModelDescription desc_;
  mutable std::vector<double> last_point_;  // q, then qd if given, then p
  mutable bool last_has_qd_ = false;
  mutable bool have_last_ = false;
  mutable GiNaC::exmap last_values_;
};

}  // namespace sinew
