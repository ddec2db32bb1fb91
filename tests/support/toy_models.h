// ToyChain: a hand-written KernelModel of a planar inverted chain (relative joint angles,
// link masses at mid-link, a point mass m at the tip, identical torsional springs k_joint at
// the joints) with cables of constant moment arm (l = l0 + r.q) or point to point
// (l = |B - A|, A and B on links or the ground). Every kernel is in closed form with analytic
// derivatives, exposing the names and semantics the compiler generates for static models:
// p = [m, g, k_joint, (K_<c>, lv_<c>) per elastic cable, F_<c> per inextensible cable,
//      active_<c> per elastic cable]. Tests check its derivatives against central differences.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/analysis/static_model.h"
#include "runtime/kernel_model.h"

namespace sinew::toy {

struct Cable {
  std::string name;
  bool inextensible = false;
  bool tension_only = true;
  double K = 0, rest = 0;   // elastic: defaults of K_<name> (N/m), lv_<name> (m)
  // constant moment arm when r is non-empty: l = l0 + r.q
  double l0 = 0;
  std::vector<double> r;
  // else point to point: link index (-1 = ground) and local (along, across) coordinates
  int link_a = -1, link_b = 0;
  Eigen::Vector2d a = Eigen::Vector2d::Zero(), b = Eigen::Vector2d::Zero();
};

struct Config {
  std::vector<double> length;     // link lengths, m (size = number of links = nq)
  std::vector<double> link_mass;  // kg, at mid-link
  double m = 1, g = 9.81, k_joint = 0;
  std::vector<Cable> cables;
  std::optional<std::array<double, 2>> support_x;
};

class Chain : public KernelModel {
 public:
  explicit Chain(Config c) : c_(std::move(c)), n_(static_cast<int>(c_.length.size())) {
    for (int i = 0; i < n_; ++i) q_names_.push_back("q" + std::to_string(i + 1));
    add_param("m", c_.m);
    add_param("g", c_.g);
    add_param("k_joint", c_.k_joint);
    for (auto& cb : c_.cables)
      if (!cb.inextensible) {
        cb_K_.push_back(add_param("K_" + cb.name, cb.K));
        cb_lv_.push_back(add_param("lv_" + cb.name, cb.rest));
      } else {
        cb_K_.push_back(-1);
        cb_lv_.push_back(-1);
      }
    for (auto& cb : c_.cables) cb_F_.push_back(cb.inextensible ? add_param("F_" + cb.name, 0) : -1);
    for (auto& cb : c_.cables)
      cb_active_.push_back(cb.inextensible ? -1 : add_param("active_" + cb.name, 1));
    const int nc = static_cast<int>(c_.cables.size());
    kernels_ = {{"potential", 1, 1},
                {"potential_gradient", n_, 1},
                {"potential_hessian", n_, n_},
                {"cable_lengths", nc, 1},
                {"cable_length_jacobian", nc, n_},
                {"cable_length_hessian", nc * n_, n_},
                {"cable_tensions", nc, 1},
                {"com", 2, 1},
                {"com_jacobian", 2, n_},
                {"static_residual", n_, 1},
                {"static_residual_jacobian", n_, n_},
                {"static_residual_dp", n_, np()},
                {"joint_positions", n_, 2},
                {"point_positions", 1, 2}};
    for (const auto& k : kernels_) kernel_names_.push_back(k.name);
  }

  StaticModelInfo info() const {
    StaticModelInfo info;
    for (const auto& cb : c_.cables) {
      info.cable_names.push_back(cb.name);
      info.inextensible.push_back(cb.inextensible);
      info.tension_only.push_back(cb.tension_only);
    }
    info.support_x = c_.support_x;
    return info;
  }
  Eigen::VectorXd defaults() const {
    return Eigen::Map<const Eigen::VectorXd>(p_defaults_.data(), np());
  }

  const std::string& name() const override { return name_; }
  int nq() const override { return n_; }
  int np() const override { return static_cast<int>(p_names_.size()); }
  const std::vector<std::string>& q_names() const override { return q_names_; }
  const std::vector<std::string>& p_names() const override { return p_names_; }
  const std::vector<double>& p_defaults() const override { return p_defaults_; }
  int nkernels() const override { return static_cast<int>(kernels_.size()); }
  const std::string& kernel_name(int k) const override { return kernel_names_[k]; }
  KernelShape shape(int k) const override { return {kernels_[k].rows, kernels_[k].cols}; }
  std::string backend() const override { return "hand-written closed form (tests)"; }

  void eval(int k, const double* qp, const double*, const double* pp, double* out) const override {
    using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::Map<const Eigen::VectorXd> q(qp, n_), p(pp, np());
    const Eigen::MatrixXd M = evaluate(kernels_[k].name, q, p);
    Eigen::Map<RowMat>(out, M.rows(), M.cols()) = M;
  }

 private:
  struct KernelDef {
    std::string name;
    int rows, cols;
  };
  // A world point with its first and second derivatives in q.
  struct Point {
    Eigen::Vector2d x;
    Eigen::MatrixXd J;               // 2 x n
    std::array<Eigen::MatrixXd, 2> H;  // per component, n x n
  };

  int add_param(const std::string& n, double v) {
    p_names_.push_back(n);
    p_defaults_.push_back(v);
    return static_cast<int>(p_names_.size()) - 1;
  }

  // theta_i = q_0 + ... + q_i; e(t) = (-sin t, cos t) along a link, n(t) = (cos t, sin t)
  // across it; e' = -n, n' = e, e'' = -e, n'' = -n.
  Point point(int link, const Eigen::Vector2d& local, const Eigen::VectorXd& q) const {
    Point P;
    P.J = Eigen::MatrixXd::Zero(2, n_);
    P.H = {Eigen::MatrixXd::Zero(n_, n_), Eigen::MatrixXd::Zero(n_, n_)};
    if (link < 0) {
      P.x = local;
      return P;
    }
    P.x.setZero();
    double theta = 0;
    for (int i = 0; i <= link; ++i) {
      theta += q[i];
      const Eigen::Vector2d e(-std::sin(theta), std::cos(theta)), nn(std::cos(theta), std::sin(theta));
      // coefficients of e and n for this link's contribution
      const double ce = i < link ? c_.length[i] : local.x(), cn = i < link ? 0 : local.y();
      const Eigen::Vector2d v = ce * e + cn * nn, dv = -ce * nn + cn * e, d2v = -v;
      P.x += v;
      for (int j = 0; j <= i; ++j) {
        P.J.col(j) += dv;
        for (int l = 0; l <= i; ++l) {
          P.H[0](j, l) += d2v.x();
          P.H[1](j, l) += d2v.y();
        }
      }
    }
    return P;
  }

  struct Lengths {
    Eigen::VectorXd l;
    Eigen::MatrixXd J;               // nc x n
    std::vector<Eigen::MatrixXd> H;  // nc of n x n
  };
  Lengths lengths(const Eigen::VectorXd& q) const {
    const int nc = static_cast<int>(c_.cables.size());
    Lengths L{Eigen::VectorXd(nc), Eigen::MatrixXd(nc, n_), {}};
    for (int i = 0; i < nc; ++i) {
      const Cable& cb = c_.cables[i];
      if (!cb.r.empty()) {
        const Eigen::Map<const Eigen::VectorXd> r(cb.r.data(), n_);
        L.l[i] = cb.l0 + r.dot(q);
        L.J.row(i) = r.transpose();
        L.H.push_back(Eigen::MatrixXd::Zero(n_, n_));
        continue;
      }
      const Point A = point(cb.link_a, cb.a, q), B = point(cb.link_b, cb.b, q);
      const Eigen::Vector2d d = B.x - A.x;
      const Eigen::MatrixXd Jd = B.J - A.J;
      const double l = d.norm();
      const Eigen::VectorXd grad = Jd.transpose() * d / l;
      Eigen::MatrixXd H = Jd.transpose() * Jd;
      for (int c = 0; c < 2; ++c) H += d[c] * (B.H[c] - A.H[c]);
      L.l[i] = l;
      L.J.row(i) = grad.transpose();
      L.H.push_back(H / l - grad * grad.transpose() / l);
    }
    return L;
  }

  Eigen::MatrixXd evaluate(const std::string& k, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& p) const {
    const int nc = static_cast<int>(c_.cables.size());
    const double m = p[0], g = p[1], kj = p[2];
    // gravity: sum of weights times heights of the link centres and the tip
    std::vector<Point> mids;
    for (int i = 0; i < n_; ++i) mids.push_back(point(i, {0.5 * c_.length[i], 0}, q));
    const Point tip = point(n_ - 1, {c_.length[n_ - 1], 0}, q);
    double mass = m, Ug = m * tip.x.y();
    Eigen::Vector2d mx = m * tip.x;
    Eigen::MatrixXd mJ = m * tip.J, Hy = m * tip.H[1];
    for (int i = 0; i < n_; ++i) {
      mass += c_.link_mass[i];
      Ug += c_.link_mass[i] * mids[i].x.y();
      mx += c_.link_mass[i] * mids[i].x;
      mJ += c_.link_mass[i] * mids[i].J;
      Hy += c_.link_mass[i] * mids[i].H[1];
    }
    const Lengths L = lengths(q);
    double U = g * Ug + 0.5 * kj * q.squaredNorm();
    Eigen::VectorXd grad = g * mJ.row(1).transpose() + kj * q;
    Eigen::MatrixXd hess = g * Hy + kj * Eigen::MatrixXd::Identity(n_, n_);
    Eigen::VectorXd T(nc), Rext = Eigen::VectorXd::Zero(n_);
    Eigen::MatrixXd Hext = Eigen::MatrixXd::Zero(n_, n_), dp = Eigen::MatrixXd::Zero(n_, np());
    for (int i = 0; i < nc; ++i) {
      const Eigen::VectorXd gl = L.J.row(i).transpose();
      if (c_.cables[i].inextensible) {
        const double F = p[cb_F_[i]];
        T[i] = F;
        Rext += F * gl;
        Hext += F * L.H[i];
        dp.col(cb_F_[i]) = gl;
        continue;
      }
      const double K = p[cb_K_[i]], lv = p[cb_lv_[i]], act = p[cb_active_[i]];
      const double s = L.l[i] - lv;
      U += act * 0.5 * K * s * s;
      grad += act * K * s * gl;
      hess += act * K * (gl * gl.transpose() + s * L.H[i]);
      T[i] = act * K * s;
      dp.col(cb_K_[i]) = act * s * gl;
      dp.col(cb_lv_[i]) = -act * K * gl;
      dp.col(cb_active_[i]) = K * s * gl;
    }
    dp.col(0) = g * tip.J.row(1).transpose();
    dp.col(1) = mJ.row(1).transpose();
    dp.col(2) = q;

    if (k == "potential") return Eigen::MatrixXd::Constant(1, 1, U);
    if (k == "potential_gradient") return grad;
    if (k == "potential_hessian") return hess;
    if (k == "cable_lengths") return L.l;
    if (k == "cable_length_jacobian") return L.J;
    if (k == "cable_length_hessian") {
      Eigen::MatrixXd H(nc * n_, n_);
      for (int i = 0; i < nc; ++i) H.block(i * n_, 0, n_, n_) = L.H[i];
      return H;
    }
    if (k == "cable_tensions") return T;
    if (k == "com") return mx / mass;
    if (k == "com_jacobian") return mJ / mass;
    if (k == "static_residual") return grad + Rext;
    if (k == "static_residual_jacobian") return hess + Hext;
    if (k == "static_residual_dp") return dp;
    if (k == "joint_positions") {
      Eigen::MatrixXd J(n_, 2);
      for (int i = 0; i < n_; ++i) J.row(i) = point(i, {0, 0}, q).x.transpose();
      return J;
    }
    if (k == "point_positions") return tip.x.transpose();
    throw std::logic_error("toy chain: no kernel " + k);
  }

  Config c_;
  int n_;
  std::string name_ = "toy_chain";
  std::vector<std::string> q_names_, p_names_, kernel_names_;
  std::vector<double> p_defaults_;
  std::vector<KernelDef> kernels_;
  std::vector<int> cb_K_, cb_lv_, cb_F_, cb_active_;
};

}  // namespace sinew::toy

namespace sinew::toy {

// A cable of constant moment arm (l = l0 + r.q).
inline Cable moment_arm(std::string name, bool inextensible, double l0, std::vector<double> r,
                        double K = 0, double rest = 0) {
  Cable c;
  c.name = std::move(name);
  c.inextensible = inextensible;
  c.l0 = l0;
  c.r = std::move(r);
  c.K = K;
  c.rest = rest;
  return c;
}

// A straight cable from a point on link_a (-1 = ground) to a point on link_b.
inline Cable point_to_point(std::string name, bool inextensible, int link_a, Eigen::Vector2d a,
                            int link_b, Eigen::Vector2d b, double K = 0, double rest = 0) {
  Cable c;
  c.name = std::move(name);
  c.inextensible = inextensible;
  c.link_a = link_a;
  c.a = a;
  c.link_b = link_b;
  c.b = b;
  c.K = K;
  c.rest = rest;
  return c;
}

// One link of length 1 m, tip mass m = 1 kg, no link mass: U = g m cos q + k q^2 / 2 + ...
inline Config pendulum(std::vector<Cable> cables, double k_joint = 0) {
  Config c;
  c.length = {1.0};
  c.link_mass = {0.0};
  c.k_joint = k_joint;
  c.cables = std::move(cables);
  return c;
}

// Three links with every cable kind: elastic biarticular 'a' (moment arm), inextensible
// 'b' (moment arm, joint 1), elastic point-to-point 'c' (link 1 to link 2), inextensible
// point-to-point 'd' (ground to link 3).
inline Config three_link() {
  Config c;
  c.length = {0.4, 0.35, 0.3};
  c.link_mass = {0.5, 0.4, 0.3};
  c.m = 2.0;
  c.k_joint = 3.0;
  c.cables = {moment_arm("a", false, 0.5, {0.0, 0.02, 0.03}, 800, 0.49),
              moment_arm("b", true, 0.3, {-0.03, 0.0, 0.0}),
              point_to_point("c", false, 0, {0.3, 0.04}, 1, {0.1, 0.04}, 500, 0.15),
              point_to_point("d", true, -1, {0.2, 0.0}, 2, {0.15, -0.05})};
  c.support_x = std::array<double, 2>{-0.1, 0.1};
  return c;
}

}  // namespace sinew::toy
