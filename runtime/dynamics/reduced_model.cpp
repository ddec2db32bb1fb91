#include "runtime/dynamics/reduced_model.h"

#include <stdexcept>

namespace sinew {

ReducedModel::ReducedModel(const KernelModel& k, std::vector<int> free,
                           std::vector<int> prescribed)
    : k_(k), free_(std::move(free)), prescribed_(std::move(prescribed)) {
  const int nf = static_cast<int>(free_.size()), np = static_cast<int>(prescribed_.size());
  auto need = [&](const char* name, int rows, int cols) {
    const int id = k_.require(name);
    const KernelShape s = k_.shape(id);
    if (s.rows != rows || s.cols != cols)
      throw std::runtime_error(std::string("ReducedModel: kernel ") + name + " of model " +
                               k_.name() + " is " + std::to_string(s.rows) + " x " +
                               std::to_string(s.cols) + ", expected " + std::to_string(rows) +
                               " x " + std::to_string(cols));
    return id;
  };
  motion_ = need("prescribed_motion", np, 3);
  mass_ = need("reduced_mass_matrix", nf, nf);
  bias_ = need("reduced_bias", nf, 1);
  bias_dq_ = need("reduced_bias_dq", nf, nf);
  bias_dqd_ = need("reduced_bias_dqd", nf, nf);
  mass_dq_ = need("reduced_mass_matrix_dq", nf * nf, nf);
  const int dim = k_.shape(k_.require("reduced_com_bias")).rows;
  com_jac_ = need("reduced_com_jacobian", dim, nf);
  com_bias_ = need("reduced_com_bias", dim, 1);
}

ReducedModel::RowMat ReducedModel::eval(int id, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& qd,
                                        const Eigen::VectorXd& p) const {
  const KernelShape s = k_.shape(id);
  RowMat out(s.rows, s.cols);
  k_.eval(id, q.data(), qd.data(), p.data(), out.data());
  return out;
}

void ReducedModel::full_state(double t, const Eigen::VectorXd& qf, const Eigen::VectorXd& qdf,
                              Eigen::VectorXd& p, Eigen::VectorXd& q,
                              Eigen::VectorXd& qd) const {
  p[time_param()] = t;
  q = Eigen::VectorXd::Zero(k_.nq());
  qd = Eigen::VectorXd::Zero(k_.nq());
  const RowMat motion = eval(motion_, q, qd, p);
  for (size_t i = 0; i < prescribed_.size(); ++i) {
    q[prescribed_[i]] = motion(static_cast<Eigen::Index>(i), 0);
    qd[prescribed_[i]] = motion(static_cast<Eigen::Index>(i), 1);
  }
  for (size_t i = 0; i < free_.size(); ++i) {
    q[free_[i]] = qf[static_cast<Eigen::Index>(i)];
    qd[free_[i]] = qdf[static_cast<Eigen::Index>(i)];
  }
}

bool ReducedModel::acceleration(double t, const Eigen::VectorXd& qf, const Eigen::VectorXd& qdf,
                                Eigen::VectorXd p, Eigen::VectorXd& qdd, Eigen::MatrixXd* dq,
                                Eigen::MatrixXd* dqd) const {
  Eigen::VectorXd q, qd;
  full_state(t, qf, qdf, p, q, qd);
  const Eigen::MatrixXd M = eval(mass_, q, qd, p);
  const Eigen::VectorXd b = eval(bias_, q, qd, p);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  const double det = std::abs(lu.determinant());
  if (!(det > 1e-14 * std::max(1.0, M.cwiseAbs().maxCoeff()))) return false;
  qdd = lu.solve(-b);
  if (dq || dqd) {
    const int nf = this->nf();
    const RowMat bq = eval(bias_dq_, q, qd, p), bqd = eval(bias_dqd_, q, qd, p);
    const RowMat mq = eval(mass_dq_, q, qd, p);  // row r*nf + c, column k
    // M qdd + b = 0 -> dM/dx qdd + M dqdd/dx + db/dx = 0
    if (dq) {
      Eigen::MatrixXd rhs = bq;
      for (int k = 0; k < nf; ++k)
        for (int r = 0; r < nf; ++r)
          for (int c = 0; c < nf; ++c) rhs(r, k) += mq(r * nf + c, k) * qdd[c];
      *dq = lu.solve(-rhs);
    }
    if (dqd) *dqd = lu.solve(-Eigen::MatrixXd(bqd));
  }
  return qdd.allFinite();
}

VectorField ReducedModel::field(std::function<Eigen::VectorXd(double t)> params,
                                std::vector<double> breaks) const {
  VectorField f;
  const int nf = this->nf();
  f.n = 2 * nf;
  f.breaks = std::move(breaks);
  f.eval = [this, nf, params](double t, const Eigen::VectorXd& x, Eigen::VectorXd& xd,
                              Eigen::MatrixXd* J) {
    Eigen::VectorXd qdd;
    Eigen::MatrixXd dq, dqd;
    if (!acceleration(t, x.head(nf), x.tail(nf), params(t), qdd, J ? &dq : nullptr,
                      J ? &dqd : nullptr))
      return false;
    xd.resize(2 * nf);
    xd << x.tail(nf), qdd;
    if (J) {
      J->setZero(2 * nf, 2 * nf);
      J->topRightCorner(nf, nf).setIdentity();
      J->bottomLeftCorner(nf, nf) = dq;
      J->bottomRightCorner(nf, nf) = dqd;
    }
    return true;
  };
  return f;
}

Eigen::VectorXd ReducedModel::com_acceleration(double t, const Eigen::VectorXd& qf,
                                               const Eigen::VectorXd& qdf,
                                               const Eigen::VectorXd& qddf,
                                               Eigen::VectorXd p) const {
  Eigen::VectorXd q, qd;
  full_state(t, qf, qdf, p, q, qd);
  const Eigen::MatrixXd J = eval(com_jac_, q, qd, p);
  const Eigen::VectorXd b = eval(com_bias_, q, qd, p);
  return J * qddf + b;
}

}  // namespace sinew
