#include "runtime/analysis/static_model.h"

#include <cmath>
#include <stdexcept>

namespace sinew {

StaticModelInfo static_model_info(const KernelModel& model) {
  const ModelDescription& d = model.description();
  StaticModelInfo info;
  info.cable_names = d.cable_names;
  for (size_t i = 0; i < d.cable_names.size(); ++i) {
    info.inextensible.push_back(d.cable_kinds[i] == SINEW_CABLE_INEXTENSIBLE);
    info.tension_only.push_back(d.cable_tension_only[i] != 0);
  }
  info.cable_params = d.cable_params;
  if (d.has_support) info.support_x = std::array<double, 2>{d.support_x[0], d.support_x[1]};
  return info;
}

StaticModel::StaticModel(const KernelModel& model, StaticModelInfo info)
    : model_(model), info_(std::move(info)) {
  const int nc = ncables(), n = nq();
  const std::string who = "model '" + model_.name() + "': ";
  if (static_cast<int>(info_.inextensible.size()) != nc ||
      static_cast<int>(info_.tension_only.size()) != nc)
    throw std::runtime_error(who + "StaticModelInfo lists " + std::to_string(nc) +
                             " cable names but " + std::to_string(info_.inextensible.size()) +
                             " kinds and " + std::to_string(info_.tension_only.size()) +
                             " tension_only flags");
  auto check = [&](int k, int rows, int cols) {
    KernelShape s = model_.shape(k);
    if (s.rows != rows || s.cols != cols)
      throw std::runtime_error(who + "kernel '" + model_.kernel_name(k) + "' is " +
                               std::to_string(s.rows) + "x" + std::to_string(s.cols) +
                               ", expected " + std::to_string(rows) + "x" +
                               std::to_string(cols));
    return k;
  };
  k_U_ = check(model_.require("potential"), 1, 1);
  k_grad_ = check(model_.require("potential_gradient"), n, 1);
  k_hess_ = check(model_.require("potential_hessian"), n, n);
  k_com_ = check(model_.require("com"), 2, 1);
  k_residual_ = check(model_.require("static_residual"), n, 1);
  k_residual_jac_ = check(model_.require("static_residual_jacobian"), n, n);
  k_residual_dp_ = model_.find("static_residual_dp");
  if (k_residual_dp_ >= 0) check(k_residual_dp_, n, np());
  k_support_ = model_.find("support_interval");
  if (k_support_ >= 0) check(k_support_, 2, 1);
  k_len_dp_ = model_.find("cable_length_dp");
  if (k_len_dp_ >= 0) check(k_len_dp_, nc, np());
  // a model without cables may omit the cable kernels
  if (nc > 0) {
    k_len_ = check(model_.require("cable_lengths"), nc, 1);
    k_len_jac_ = check(model_.require("cable_length_jacobian"), nc, n);
    k_len_hess_ = check(model_.require("cable_length_hessian"), nc * n, n);
    k_tension_ = check(model_.require("cable_tensions"), nc, 1);
  }
  if (!info_.cable_params.empty() && static_cast<int>(info_.cable_params.size()) != nc)
    throw std::runtime_error(who + "StaticModelInfo lists " + std::to_string(nc) +
                             " cables but " + std::to_string(info_.cable_params.size()) +
                             " cable parameters");
  for (int i = 0; i < nc; ++i) {
    const std::string pname = (info_.inextensible[i] ? "F_" : "active_") + info_.cable_names[i];
    const int j = info_.cable_params.empty() ? model_.find_param(pname) : info_.cable_params[i];
    if (j < 0 || j >= np())
      throw std::runtime_error(who + "cable '" + info_.cable_names[i] + "' is " +
                               (info_.inextensible[i] ? "inextensible" : "elastic") +
                               " but the model has no parameter '" + pname +
                               "' (parameters: " + join_names(model_.p_names()) + ")");
    param_.push_back(j);
    if (info_.inextensible[i]) inext_.push_back(i);
  }
}

int StaticModel::cable(const std::string& name) const {
  for (int i = 0; i < ncables(); ++i)
    if (info_.cable_names[i] == name) return i;
  throw std::invalid_argument("model '" + model_.name() + "' has no cable '" + name +
                              "' (cables: " + join_names(info_.cable_names) + ")");
}

int StaticModel::param(const std::string& name) const {
  int j = model_.find_param(name);
  if (j < 0)
    throw std::invalid_argument("model '" + model_.name() + "' has no parameter '" + name +
                                "' (parameters: " + join_names(model_.p_names()) + ")");
  return j;
}

Eigen::MatrixXd StaticModel::eval(int k, const Eigen::VectorXd& q,
                                  const Eigen::VectorXd& p) const {
  if (q.size() != nq() || p.size() != np())
    throw std::invalid_argument("model '" + model_.name() + "': q has " +
                                std::to_string(q.size()) + " entries (nq = " +
                                std::to_string(nq()) + "), p has " + std::to_string(p.size()) +
                                " (np = " + std::to_string(np()) + ")");
  KernelShape s = model_.shape(k);
  // kernels write row-major
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(s.rows, s.cols);
  model_.eval(k, q.data(), nullptr, p.data(), out.data());
  return out;
}

std::optional<std::array<double, 2>> StaticModel::support(const Eigen::VectorXd& p) const {
  if (k_support_ < 0) return info_.support_x;
  if (p.size() != np())
    throw std::invalid_argument("model '" + model_.name() + "': p has " +
                                std::to_string(p.size()) + " entries (np = " +
                                std::to_string(np()) + ")");
  const std::vector<double> q(static_cast<size_t>(nq()), 0.0);  // the kernel reads p only
  std::array<double, 2> x{};
  model_.eval(k_support_, q.data(), nullptr, p.data(), x.data());
  return x;
}

double StaticModel::potential(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const {
  return eval(k_U_, q, p)(0, 0);
}
Eigen::VectorXd StaticModel::potential_gradient(const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& p) const {
  return eval(k_grad_, q, p);
}
Eigen::MatrixXd StaticModel::potential_hessian(const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& p) const {
  return eval(k_hess_, q, p);
}
Eigen::VectorXd StaticModel::cable_lengths(const Eigen::VectorXd& q,
                                           const Eigen::VectorXd& p) const {
  return k_len_ < 0 ? Eigen::VectorXd(0) : Eigen::VectorXd(eval(k_len_, q, p));
}
Eigen::MatrixXd StaticModel::cable_length_jacobian(const Eigen::VectorXd& q,
                                                   const Eigen::VectorXd& p) const {
  return k_len_jac_ < 0 ? Eigen::MatrixXd(0, nq()) : eval(k_len_jac_, q, p);
}
Eigen::MatrixXd StaticModel::cable_length_hessian(const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& p) const {
  return k_len_hess_ < 0 ? Eigen::MatrixXd(0, nq()) : eval(k_len_hess_, q, p);
}
Eigen::VectorXd StaticModel::cable_tensions(const Eigen::VectorXd& q,
                                            const Eigen::VectorXd& p) const {
  return k_tension_ < 0 ? Eigen::VectorXd(0) : Eigen::VectorXd(eval(k_tension_, q, p));
}
Eigen::Vector2d StaticModel::com(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const {
  return eval(k_com_, q, p);
}
Eigen::VectorXd StaticModel::static_residual(const Eigen::VectorXd& q,
                                             const Eigen::VectorXd& p) const {
  return eval(k_residual_, q, p);
}
Eigen::MatrixXd StaticModel::static_residual_jacobian(const Eigen::VectorXd& q,
                                                      const Eigen::VectorXd& p) const {
  return eval(k_residual_jac_, q, p);
}
Eigen::MatrixXd StaticModel::static_residual_dp(const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& p) const {
  if (k_residual_dp_ < 0) model_.require("static_residual_dp");  // throws with the kernel list
  return eval(k_residual_dp_, q, p);
}

void StaticModel::potential_gradient(const double* q, const double* p, double* out) const {
  model_.eval(k_grad_, q, nullptr, p, out);
}
void StaticModel::potential_hessian(const double* q, const double* p, double* out) const {
  model_.eval(k_hess_, q, nullptr, p, out);
}
void StaticModel::cable_lengths(const double* q, const double* p, double* out) const {
  if (k_len_ >= 0) model_.eval(k_len_, q, nullptr, p, out);
}
void StaticModel::cable_length_jacobian(const double* q, const double* p, double* out) const {
  if (k_len_jac_ >= 0) model_.eval(k_len_jac_, q, nullptr, p, out);
}
void StaticModel::static_residual(const double* q, const double* p, double* out) const {
  model_.eval(k_residual_, q, nullptr, p, out);
}
void StaticModel::static_residual_jacobian(const double* q, const double* p, double* out) const {
  model_.eval(k_residual_jac_, q, nullptr, p, out);
}

Eigen::VectorXd StaticModel::cable_lengths_dparam(const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& p, int j) const {
  if (ncables() == 0) return Eigen::VectorXd(0);
  if (k_len_dp_ >= 0) return eval(k_len_dp_, q, p).col(j);
  const double h = 1e-6 * std::max(1.0, std::abs(p[j]));
  Eigen::VectorXd pp = p, pm = p;
  pp[j] += h;
  pm[j] -= h;
  return (cable_lengths(q, pp) - cable_lengths(q, pm)) / (2 * h);
}

}  // namespace sinew
