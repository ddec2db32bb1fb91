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

// The buffers of one evaluation of the reduced equations, one set per thread: the field's
// right-hand side runs about 10^6 times for an operating diagram, and resizing an Eigen
// object to the size it has allocates nothing.
struct ReducedModel::Scratch {
  Eigen::VectorXd p, q, qd, b, qdd;
  RowMat motion, M, bq, bqd, mq;
  Eigen::MatrixXd rhs, d;  // d = d qdd_F / d (q_F, qd_F), nf x 2 nf
  Eigen::PartialPivLU<Eigen::MatrixXd> lu;
};

bool ReducedModel::solve(double t, const double* qf, const double* qdf, bool derivatives,
                         Scratch& s) const {
  const int nf = this->nf(), nq = k_.nq();
  s.p[time_param()] = t;
  s.q.setZero(nq);
  s.qd.setZero(nq);
  s.motion.resize(static_cast<Eigen::Index>(prescribed_.size()), 3);
  k_.eval(motion_, s.q.data(), s.qd.data(), s.p.data(), s.motion.data());
  for (size_t i = 0; i < prescribed_.size(); ++i) {
    s.q[prescribed_[i]] = s.motion(static_cast<Eigen::Index>(i), 0);
    s.qd[prescribed_[i]] = s.motion(static_cast<Eigen::Index>(i), 1);
  }
  for (size_t i = 0; i < free_.size(); ++i) {
    s.q[free_[i]] = qf[i];
    s.qd[free_[i]] = qdf[i];
  }
  auto eval_into = [&](int id, double* out) {
    k_.eval(id, s.q.data(), s.qd.data(), s.p.data(), out);
  };
  s.M.resize(nf, nf);
  s.b.resize(nf);
  eval_into(mass_, s.M.data());
  eval_into(bias_, s.b.data());
  s.lu.compute(s.M);
  const double det = std::abs(s.lu.determinant());
  if (!(det > 1e-14 * std::max(1.0, s.M.cwiseAbs().maxCoeff()))) return false;
  s.qdd = s.lu.solve(s.b);  // M qdd + b = 0
  s.qdd *= -1;
  if (derivatives) {
    s.bq.resize(nf, nf);
    s.bqd.resize(nf, nf);
    s.mq.resize(nf * nf, nf);  // row r*nf + c, column k
    eval_into(bias_dq_, s.bq.data());
    eval_into(bias_dqd_, s.bqd.data());
    eval_into(mass_dq_, s.mq.data());
    // M qdd + b = 0 -> dM/dx qdd + M dqdd/dx + db/dx = 0
    s.rhs.resize(nf, 2 * nf);
    s.rhs.leftCols(nf) = s.bq;
    s.rhs.rightCols(nf) = s.bqd;
    for (int k = 0; k < nf; ++k)
      for (int r = 0; r < nf; ++r)
        for (int c = 0; c < nf; ++c) s.rhs(r, k) += s.mq(r * nf + c, k) * s.qdd[c];
    s.d = s.lu.solve(s.rhs);
    s.d *= -1;
  }
  return s.qdd.allFinite();
}

bool ReducedModel::acceleration(double t, const Eigen::VectorXd& qf, const Eigen::VectorXd& qdf,
                                Eigen::VectorXd p, Eigen::VectorXd& qdd, Eigen::MatrixXd* dq,
                                Eigen::MatrixXd* dqd) const {
  Scratch& s = scratch();
  s.p = std::move(p);
  if (!solve(t, qf.data(), qdf.data(), dq || dqd, s)) return false;
  qdd = s.qdd;
  if (dq) *dq = s.d.leftCols(nf());
  if (dqd) *dqd = s.d.rightCols(nf());
  return true;
}

VectorField ReducedModel::field(std::function<void(double t, Eigen::VectorXd& p)> params,
                                std::vector<double> breaks) const {
  VectorField f;
  const int nf = this->nf();
  f.n = 2 * nf;
  f.breaks = std::move(breaks);
  // here, not in the right-hand side: an exception must not cross CVODE
  Eigen::VectorXd p0;
  params(0, p0);
  if (p0.size() != k_.np())
    throw std::invalid_argument("ReducedModel::field: params gives " +
                                std::to_string(p0.size()) + " parameters, model " + k_.name() +
                                " has " + std::to_string(k_.np()));
  f.eval = [this, nf, params](double t, const Eigen::VectorXd& x, Eigen::VectorXd& xd,
                              Eigen::MatrixXd* J) {
    Scratch& s = scratch();
    params(t, s.p);
    if (s.p.size() != k_.np()) return false;
    if (!solve(t, x.data(), x.data() + nf, J != nullptr, s)) return false;
    xd.resize(2 * nf);
    xd.head(nf) = x.tail(nf);
    xd.tail(nf) = s.qdd;
    if (J) {
      J->resize(2 * nf, 2 * nf);
      J->topLeftCorner(nf, nf).setZero();
      J->topRightCorner(nf, nf).setIdentity();
      J->bottomRows(nf) = s.d;
    }
    return true;
  };
  return f;
}

ReducedModel::Scratch& ReducedModel::scratch() {
  thread_local Scratch s;
  return s;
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

Eigen::VectorXd ReducedModel::angular_momentum_rate(double t, const Eigen::VectorXd& qf,
                                                    const Eigen::VectorXd& qdf,
                                                    const Eigen::VectorXd& qddf,
                                                    Eigen::VectorXd p) const {
  const int jac = k_.require("angular_momentum_jacobian"),
            bias = k_.require("angular_momentum_bias");
  Eigen::VectorXd q, qd;
  full_state(t, qf, qdf, p, q, qd);
  const RowMat motion = eval(motion_, q, qd, p);
  Eigen::VectorXd qdd = Eigen::VectorXd::Zero(k_.nq());
  for (size_t i = 0; i < prescribed_.size(); ++i)
    qdd[prescribed_[i]] = motion(static_cast<Eigen::Index>(i), 2);
  for (size_t i = 0; i < free_.size(); ++i) qdd[free_[i]] = qddf[static_cast<Eigen::Index>(i)];
  const RowMat A = eval(jac, q, qd, p);
  const Eigen::VectorXd b = eval(bias, q, qd, p);
  return A * qdd + b;
}

}  // namespace sinew
