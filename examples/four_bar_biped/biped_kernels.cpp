#include "examples/four_bar_biped/biped_kernels.h"

#include <stdexcept>

#include "compiler/pipeline.h"

namespace sinew::biped {

namespace {

int find_q(const std::vector<std::string>& names, const std::string& n) {
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == n) return static_cast<int>(i);
  return -1;
}

}  // namespace

BipedKernels::BipedKernels(const std::string& spec) {
  CompileOptions opt;
  opt.build.dynamics = DynamicsMode::On;
  opt.build.nlp_derivatives = true;
  const CompiledSpec cs = compile_spec(spec, opt);
  model_ = make_model(cs, Backend::Jit);
  const KernelModel& k = *model_;
  if (k.np() != 0)
    throw std::runtime_error(spec + ": the gait optimisation expects a biped without symbolic "
                             "parameters (np = " + std::to_string(k.np()) + ")");
  kM_ = k.require("mass_matrix");
  kMdq_ = k.require("mass_matrix_dq");
  kh_ = k.require("bias");
  khdq_ = k.require("bias_dq");
  khdqd_ = k.require("bias_dqd");
  kcp_ = k.require("contact_positions");
  kcJ_ = k.require("contact_jacobian");
  kcJdq_ = k.require("contact_jacobian_dq");
  kcb_ = k.require("contact_bias");
  kcbdq_ = k.require("contact_bias_dq");
  kcbdqd_ = k.require("contact_bias_dqd");
  kcom_ = k.require("com");
  if (k.find("constraints") >= 0) {
    kphi_ = k.require("constraints");
    kJ_ = k.require("constraint_jacobian");
    kJdq_ = k.require("constraint_jacobian_dq");
    kb_ = k.require("constraint_bias");
    kbdq_ = k.require("constraint_bias_dq");
    kbdqd_ = k.require("constraint_bias_dqd");
    nloop_ = k.shape(kphi_).rows;
  }
  const std::vector<std::string>& qn = k.q_names();
  auto need = [&](const std::string& n) {
    const int i = find_q(qn, n);
    if (i < 0) throw std::runtime_error(spec + ": the biped has no coordinate '" + n + "'");
    return i;
  };
  std::vector<std::string> contacts;
  for (const Contact& c : cs.mech->contacts) contacts.push_back(c.name);
  auto contact = [&](const std::string& n) {
    const int i = find_q(contacts, n);
    if (i < 0) throw std::runtime_error(spec + ": the biped has no contact '" + n + "'");
    return i;
  };
  for (int i = 0; i < 2; ++i) {
    const std::string s = "_" + std::to_string(i + 1);
    Leg& l = legs_[i];
    l.hip = need("hip" + s);
    l.ankle = need("ankle" + s);
    if (nloop_ > 0) {
      l.knee = need("alpha" + s);
      l.passive = {need("tibia" + s), need("bar" + s)};
      l.chain = {2, l.hip, l.knee, l.passive[0], l.ankle};  // shin hangs on bar AD
    } else {
      l.knee = need("knee" + s);
      l.chain = {2, l.hip, l.knee, l.ankle};
    }
    l.heel = contact("heel" + s);
    l.toe = contact("toe" + s);
    actuated_.insert(actuated_.end(), {l.hip, l.knee, l.ankle});
  }
  B_ = eval(k.require("actuation_matrix"), Vec::Zero(n()), nullptr);
  const Vec q0 = Vec::Zero(n());
  mass_ = mass_matrix(q0)(0, 0);
  const Mat cp = contact_positions(q0);
  foot_length_ = (cp.row(legs_[0].toe) - cp.row(legs_[0].heel)).norm();
}

int BipedKernels::coordinate(const std::string& name) const {
  const int i = find_q(q_names(), name);
  if (i < 0) throw std::invalid_argument("no coordinate '" + name + "' in " + this->name());
  return i;
}

Mat BipedKernels::eval(int id, const Vec& q, const Vec* qd) const {
  const KernelShape s = model_->shape(id);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> out(s.rows, s.cols);
  model_->eval(id, q.data(), qd ? qd->data() : nullptr, nullptr, out.data());
  return out;
}

Mat BipedKernels::mass_matrix(const Vec& q) const { return eval(kM_, q, nullptr); }
Mat BipedKernels::mass_matrix_dq(const Vec& q) const { return eval(kMdq_, q, nullptr); }
Vec BipedKernels::bias(const Vec& q, const Vec& qd) const { return eval(kh_, q, &qd); }
Mat BipedKernels::bias_dq(const Vec& q, const Vec& qd) const { return eval(khdq_, q, &qd); }
Mat BipedKernels::bias_dqd(const Vec& q, const Vec& qd) const { return eval(khdqd_, q, &qd); }
Mat BipedKernels::contact_positions(const Vec& q) const { return eval(kcp_, q, nullptr); }
Mat BipedKernels::contact_jacobian(const Vec& q) const { return eval(kcJ_, q, nullptr); }
Mat BipedKernels::com(const Vec& q) const { return eval(kcom_, q, nullptr); }

double BipedKernels::foot_angle(int leg, const Vec& q) const {
  double a = 0;
  for (int c : legs_[leg].chain) a += q[c];
  return a;
}

Stack BipedKernels::stack(const Vec& q, const Vec& qd, const std::vector<ContactRow>& rows,
                          bool derivatives) const {
  const int nn = n(), k = nloop_ + static_cast<int>(rows.size());
  Stack s;
  s.phi.resize(k);
  s.J.resize(k, nn);
  const bool rates = qd.size() == nn;
  if (rates) s.bias.resize(k);
  if (derivatives) {
    s.J_dq.resize(k * nn, nn);
    if (rates) {
      s.bias_dq.resize(k, nn);
      s.bias_dqd.resize(k, nn);
    }
  }
  if (nloop_ > 0) {
    s.phi.head(nloop_) = eval(kphi_, q, nullptr);
    s.J.topRows(nloop_) = eval(kJ_, q, nullptr);
    if (rates) s.bias.head(nloop_) = eval(kb_, q, &qd);
    if (derivatives) {
      s.J_dq.topRows(nloop_ * nn) = eval(kJdq_, q, nullptr);
      if (rates) {
        s.bias_dq.topRows(nloop_) = eval(kbdq_, q, &qd);
        s.bias_dqd.topRows(nloop_) = eval(kbdqd_, q, &qd);
      }
    }
  }
  if (rows.empty()) return s;
  const Mat cp = eval(kcp_, q, nullptr), cJ = eval(kcJ_, q, nullptr);
  Mat cb, cJdq, cbdq, cbdqd;
  if (rates) cb = eval(kcb_, q, &qd);
  if (derivatives) {
    cJdq = eval(kcJdq_, q, nullptr);
    if (rates) {
      cbdq = eval(kcbdq_, q, &qd);
      cbdqd = eval(kcbdqd_, q, &qd);
    }
  }
  for (size_t r = 0; r < rows.size(); ++r) {
    const int i = nloop_ + static_cast<int>(r), c = 2 * rows[r].first + rows[r].second;
    s.phi[i] = cp(rows[r].first, rows[r].second);
    s.J.row(i) = cJ.row(c);
    if (rates) s.bias[i] = cb(c, 0);
    if (derivatives) {
      s.J_dq.middleRows(i * nn, nn) = cJdq.middleRows(c * nn, nn);
      if (rates) {
        s.bias_dq.row(i) = cbdq.row(c);
        s.bias_dqd.row(i) = cbdqd.row(c);
      }
    }
  }
  return s;
}

Mat dJv_dq(const Mat& J_dq, int k, int n, const Vec& v) {
  Mat out(k, n);
  for (int i = 0; i < k; ++i) out.row(i) = v.transpose() * J_dq.middleRows(i * n, n);
  return out;
}

Mat dJtl_dq(const Mat& J_dq, int k, int n, const Vec& l) {
  Mat out = Mat::Zero(n, n);
  for (int i = 0; i < k; ++i) out += l[i] * J_dq.middleRows(i * n, n);
  return out;
}

}  // namespace sinew::biped
