#include "runtime/dynamics/dynamic_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sinew {

bool ContactSet::contains(int contact) const {
  return std::find(active.begin(), active.end(), contact) != active.end();
}

DynamicModelInfo dynamic_model_info(const KernelModel& model) {
  const ModelDescription& d = model.description();
  DynamicModelInfo info;
  info.contact_dim = d.dim;
  info.contact_names = d.contact_names;
  info.constraint_names = d.loop_row_names;
  return info;
}

DynamicModel::DynamicModel(const KernelModel& model, DynamicModelInfo info)
    : model_(model), info_(std::move(info)) {
  const int n = nq();
  const std::string who = "model '" + model_.name() + "': ";
  if (info_.contact_dim != 2 && info_.contact_dim != 3)
    throw std::runtime_error(who + "contact_dim must be 2 or 3, not " +
                             std::to_string(info_.contact_dim));
  auto check_shape = [&](int k, int rows, int cols) {
    KernelShape s = model_.shape(k);
    if (s.rows != rows || s.cols != cols)
      throw std::runtime_error(who + "kernel '" + model_.kernel_name(k) + "' is " +
                               std::to_string(s.rows) + "x" + std::to_string(s.cols) +
                               ", expected " + std::to_string(rows) + "x" +
                               std::to_string(cols));
    return k;
  };
  auto optional = [&](const char* name, int rows, int cols) {
    int k = model_.find(name);
    return k < 0 ? k : check_shape(k, rows, cols);
  };
  k_M_ = check_shape(model_.require("mass_matrix"), n, n);
  k_h_ = check_shape(model_.require("bias"), n, 1);
  k_T_ = optional("kinetic_energy", 1, 1);
  k_U_ = optional("potential", 1, 1);
  k_G_ = optional("gravity", n, 1);
  k_C_ = optional("coriolis_matrix", n, n);
  k_B_ = model_.find("actuation_matrix");
  if (k_B_ >= 0) na_ = model_.shape(check_shape(k_B_, n, model_.shape(k_B_).cols)).cols;

  // a group is all there or absent: a half-present group is a compiler bug worth reporting
  auto group = [&](const std::vector<std::string>& names) {
    std::vector<int> ks;
    for (const auto& nm : names) ks.push_back(model_.find(nm));
    const auto present = std::find_if(ks.begin(), ks.end(), [](int k) { return k >= 0; });
    if (present != ks.end())
      for (size_t i = 0; i < ks.size(); ++i)
        if (ks[i] < 0)
          throw std::runtime_error(who + "has kernel '" + names[present - ks.begin()] +
                                   "' but no kernel '" + names[i] + "' (the group is " +
                                   join_names(names) + ")");
    return ks;
  };
  const auto loops = group({"constraints", "constraint_jacobian", "constraint_bias"});
  if (loops[0] >= 0) {
    m_ = model_.shape(loops[0]).rows;
    k_phi_ = check_shape(loops[0], m_, 1);
    k_phi_J_ = check_shape(loops[1], m_, n);
    k_phi_b_ = check_shape(loops[2], m_, 1);
  }
  const auto contacts = group({"contact_positions", "contact_jacobian", "contact_bias"});
  const int dim = info_.contact_dim;
  if (contacts[0] >= 0) {
    nc_ = model_.shape(contacts[0]).rows;
    k_cp_ = check_shape(contacts[0], nc_, dim);
    k_cJ_ = check_shape(contacts[1], dim * nc_, n);
    k_cb_ = check_shape(contacts[2], dim * nc_, 1);
  }
  auto names = [&](const std::vector<std::string>& given, int count, const std::string& kind,
                   const std::string& fallback) {
    if (given.empty()) {
      std::vector<std::string> out;
      for (int i = 0; i < count; ++i) out.push_back(fallback + std::to_string(i));
      return out;
    }
    if (static_cast<int>(given.size()) != count)
      throw std::runtime_error(who + "DynamicModelInfo lists " + std::to_string(given.size()) +
                               " " + kind + " names for " + std::to_string(count) + " rows");
    return given;
  };
  contact_names_ = names(info_.contact_names, nc_, "contact", "contact ");
  constraint_names_ = names(info_.constraint_names, m_, "constraint", "Phi ");
}

Eigen::VectorXd DynamicModel::default_params() const {
  return Eigen::Map<const Eigen::VectorXd>(model_.p_defaults().data(), np());
}

int DynamicModel::contact(const std::string& name) const {
  for (int i = 0; i < nc_; ++i)
    if (contact_names_[i] == name) return i;
  throw std::invalid_argument("model '" + model_.name() + "' has no contact '" + name +
                              "' (contacts: " + join_names(contact_names_) + ")");
}

int DynamicModel::coordinate(const std::string& name) const {
  const auto& qn = model_.q_names();
  for (size_t i = 0; i < qn.size(); ++i)
    if (qn[i] == name) return static_cast<int>(i);
  throw std::invalid_argument("model '" + model_.name() + "' has no coordinate '" + name +
                              "' (coordinates: " + join_names(qn) + ")");
}

Eigen::MatrixXd DynamicModel::eval(int kernel, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd* qd, const Eigen::VectorXd& p) const {
  using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  if (q.size() != nq() || p.size() != np() || (qd && qd->size() != nq()))
    throw std::invalid_argument("model '" + model_.name() + "': kernel '" +
                                model_.kernel_name(kernel) + "' called with q of size " +
                                std::to_string(q.size()) + ", p of size " +
                                std::to_string(p.size()) + " (expected " +
                                std::to_string(nq()) + ", " + std::to_string(np()) + ")");
  const KernelShape s = model_.shape(kernel);
  RowMat out(s.rows, s.cols);
  model_.eval(kernel, q.data(), qd ? qd->data() : nullptr, p.data(), out.data());
  return out;
}

Eigen::MatrixXd DynamicModel::mass_matrix(const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& p) const {
  return eval(k_M_, q, nullptr, p);
}

Eigen::VectorXd DynamicModel::bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                   const Eigen::VectorXd& p) const {
  return eval(k_h_, q, &qd, p);
}

double DynamicModel::kinetic_energy(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& p) const {
  if (k_T_ >= 0) return eval(k_T_, q, &qd, p)(0, 0);
  return 0.5 * qd.dot(mass_matrix(q, p) * qd);
}

double DynamicModel::potential(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const {
  return k_U_ >= 0 ? eval(k_U_, q, nullptr, p)(0, 0) : NAN;
}

namespace {
int needed(int k, const KernelModel& model, const char* name) {
  if (k < 0) return model.require(name);  // throws, listing the known kernels
  return k;
}
}  // namespace

Eigen::VectorXd DynamicModel::gravity(const Eigen::VectorXd& q, const Eigen::VectorXd& p) const {
  return eval(needed(k_G_, model_, "gravity"), q, nullptr, p);
}

Eigen::MatrixXd DynamicModel::coriolis_matrix(const Eigen::VectorXd& q,
                                              const Eigen::VectorXd& qd,
                                              const Eigen::VectorXd& p) const {
  return eval(needed(k_C_, model_, "coriolis_matrix"), q, &qd, p);
}

Eigen::MatrixXd DynamicModel::actuation_matrix(const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& p) const {
  return eval(needed(k_B_, model_, "actuation_matrix"), q, nullptr, p);
}

Eigen::VectorXd DynamicModel::constraints(const Eigen::VectorXd& q,
                                          const Eigen::VectorXd& p) const {
  return k_phi_ < 0 ? Eigen::VectorXd(0) : Eigen::VectorXd(eval(k_phi_, q, nullptr, p));
}

Eigen::MatrixXd DynamicModel::constraint_jacobian(const Eigen::VectorXd& q,
                                                  const Eigen::VectorXd& p) const {
  return k_phi_J_ < 0 ? Eigen::MatrixXd(0, nq()) : eval(k_phi_J_, q, nullptr, p);
}

Eigen::VectorXd DynamicModel::constraint_bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                              const Eigen::VectorXd& p) const {
  return k_phi_b_ < 0 ? Eigen::VectorXd(0) : Eigen::VectorXd(eval(k_phi_b_, q, &qd, p));
}

Eigen::MatrixXd DynamicModel::contact_positions(const Eigen::VectorXd& q,
                                                const Eigen::VectorXd& p) const {
  return k_cp_ < 0 ? Eigen::MatrixXd(0, contact_dim()) : eval(k_cp_, q, nullptr, p);
}

Eigen::MatrixXd DynamicModel::contact_jacobian(const Eigen::VectorXd& q,
                                               const Eigen::VectorXd& p) const {
  return k_cJ_ < 0 ? Eigen::MatrixXd(0, nq()) : eval(k_cJ_, q, nullptr, p);
}

Eigen::VectorXd DynamicModel::contact_bias(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                           const Eigen::VectorXd& p) const {
  return k_cb_ < 0 ? Eigen::VectorXd(0) : Eigen::VectorXd(eval(k_cb_, q, &qd, p));
}

void DynamicModel::check(const ContactSet& contacts) const {
  for (size_t i = 0; i < contacts.active.size(); ++i) {
    const int c = contacts.active[i];
    if (c < 0 || c >= nc_)
      throw std::invalid_argument("model '" + model_.name() + "': contact index " +
                                  std::to_string(c) + " out of range (the model has " +
                                  std::to_string(nc_) + " contact points)");
    for (size_t j = 0; j < i; ++j)
      if (contacts.active[j] == c)
        throw std::invalid_argument("model '" + model_.name() + "': contact '" +
                                    contact_names_[c] + "' listed twice in a contact set");
  }
}

int ConstraintStack::coordinate_row(int k) const {
  return rows() - static_cast<int>(coordinates.size()) + k;
}

ConstraintStack DynamicModel::stack(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                    const Eigen::VectorXd& p, const ContactSet& contacts,
                                    const std::vector<int>& held) const {
  check(contacts);
  for (size_t k = 0; k < held.size(); ++k)
    if (held[k] < 0 || held[k] >= nq() || std::count(held.begin(), held.begin() + k, held[k]))
      throw std::invalid_argument("model '" + model_.name() + "': held coordinate index " +
                                  std::to_string(held[k]) + " out of range or listed twice");
  const int dim = contact_dim(), na = static_cast<int>(contacts.active.size());
  const int nh = static_cast<int>(held.size()), k = m_ + dim * na + nh;
  ConstraintStack s;
  s.loop_rows = m_;
  s.contacts = contacts.active;
  s.coordinates = held;
  s.J = Eigen::MatrixXd::Zero(k, nq());
  const bool with_bias = qd.size() > 0;
  if (with_bias) s.bias = Eigen::VectorXd::Zero(k);
  for (int i = 0; i < nh; ++i) s.J(m_ + dim * na + i, held[i]) = 1;
  if (m_ > 0) {
    s.J.topRows(m_) = constraint_jacobian(q, p);
    if (with_bias) s.bias.head(m_) = constraint_bias(q, qd, p);
  }
  if (na > 0) {
    const Eigen::MatrixXd Jc = contact_jacobian(q, p);
    const Eigen::VectorXd bc = with_bias ? contact_bias(q, qd, p) : Eigen::VectorXd();
    for (int i = 0; i < na; ++i) {
      const int c = contacts.active[i];
      s.J.middleRows(m_ + dim * i, dim) = Jc.middleRows(dim * c, dim);
      if (with_bias) s.bias.segment(m_ + dim * i, dim) = bc.segment(dim * c, dim);
    }
  }
  return s;
}

void DynamicModel::split(const ConstraintStack& s, const Eigen::VectorXd& mu,
                         Eigen::VectorXd& loop_forces,
                         std::vector<ContactForce>& contact_forces) const {
  const int dim = contact_dim();
  loop_forces = mu.head(s.loop_rows);
  contact_forces.clear();
  for (size_t i = 0; i < s.contacts.size(); ++i) {
    ContactForce f;
    f.contact = s.contacts[i];
    f.force = mu.segment(s.loop_rows + dim * static_cast<int>(i), dim);
    f.normal = f.force[dim - 1];
    f.tangential = f.force.head(dim - 1);
    contact_forces.push_back(f);
  }
}

}  // namespace sinew
