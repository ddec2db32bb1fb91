// KernelModel: what the solvers see of a compiled model. Sizes, names and a function table;
// nothing about cables or joints. Backends: a generated model linked into the program or
// loaded from a shared object (FunctionTableModel), or the interpreted GiNaC evaluation of
// the same expressions (compiler/codegen/interpret.h), used to check the generated code.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/sinew_abi.h"

namespace sinew {

// "a, b, c": the name lists of the runtime's error messages.
std::string join_names(const std::vector<std::string>& names);

struct KernelShape {
  int rows = 0, cols = 0;
  int size() const { return rows * cols; }
};

class KernelModel {
 public:
  virtual ~KernelModel() = default;

  virtual const std::string& name() const = 0;
  virtual int nq() const = 0;
  virtual int np() const = 0;
  virtual const std::vector<std::string>& q_names() const = 0;
  virtual const std::vector<std::string>& p_names() const = 0;
  virtual const std::vector<double>& p_defaults() const = 0;
  virtual int nkernels() const = 0;
  virtual const std::string& kernel_name(int k) const = 0;
  virtual KernelShape shape(int k) const = 0;
  // out must hold shape(k).size() doubles, row-major. qd may be null for static kernels.
  virtual void eval(int k, const double* q, const double* qd, const double* p,
                    double* out) const = 0;
  // Short description of the backend, e.g. "generated (linked)" or "interpreted (GiNaC)".
  virtual std::string backend() const = 0;

  // -1 when the model has no kernel of that name.
  int find(const std::string& kernel) const;
  int find_param(const std::string& name) const;
  // Like find, but throws std::runtime_error naming the model and the known kernels.
  int require(const std::string& kernel) const;
};

// A model behind a generated sinew_model_info table (linked, or dlopen'ed).
class FunctionTableModel : public KernelModel {
 public:
  // keep_alive: owner of the code the table points into (a loaded library), may be null.
  FunctionTableModel(const sinew_model_info* info, std::string backend,
                     std::shared_ptr<void> keep_alive = nullptr);

  const std::string& name() const override { return name_; }
  int nq() const override { return info_->nq; }
  int np() const override { return info_->np; }
  const std::vector<std::string>& q_names() const override { return q_names_; }
  const std::vector<std::string>& p_names() const override { return p_names_; }
  const std::vector<double>& p_defaults() const override { return p_defaults_; }
  int nkernels() const override { return info_->nkernels; }
  const std::string& kernel_name(int k) const override { return kernel_names_[k]; }
  KernelShape shape(int k) const override {
    return {info_->kernels[k].rows, info_->kernels[k].cols};
  }
  void eval(int k, const double* q, const double* qd, const double* p,
            double* out) const override {
    info_->kernels[k].fn(q, qd, p, out);
  }
  std::string backend() const override { return backend_; }
  const sinew_model_info* info() const { return info_; }

 private:
  const sinew_model_info* info_;
  std::string backend_;
  std::shared_ptr<void> keep_alive_;
  std::string name_;
  std::vector<std::string> q_names_, p_names_, kernel_names_;
  std::vector<double> p_defaults_;
};

}  // namespace sinew
