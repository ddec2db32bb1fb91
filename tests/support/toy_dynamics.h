// Hand-written KernelModels for the runtime dynamics tests: a planar tree of rigid bodies on
// revolute joints (optionally on a floating base point (x, y)), with loop closures and
// ground contact points, evaluated numerically from its kinematics. Each body's angle is
// its parent's plus its own coordinate; a body's frame has its x-axis at that angle. A
// world point's position, Jacobian and Hessian come from the chain sum
//   x = base + sum_a R(theta_a) v_a,  dx/dq_j = sum_{a: j <= a} R'(theta_a) v_a, ...
// and the dynamics from them: M = sum m Jc^T Jc + I w^T w, h = sum m Jc^T (Jcdot qd) + dU/dq,
// the Christoffel matrix from dM/dq. Kernels and shapes follow runtime/dynamics/dynamic_model.h;
// p = [g]. Also a closed-form planar point-mass double pendulum in Cartesian coordinates
// (two distance constraints), an independent check of the constrained solve.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/kernel_model.h"

namespace sinew::toy {

constexpr int kGround = -1;  // the world frame (fixed)
constexpr int kBase = -2;    // the floating base point (translation only)

struct Body {
  std::string name;
  int parent = kGround;                        // kGround, kBase or an earlier body
  Eigen::Vector2d at = Eigen::Vector2d::Zero();  // joint, in the parent's frame (m)
  double mass = 0, inertia = 0;                // kg, kg m^2 about the centre of mass
  Eigen::Vector2d com = Eigen::Vector2d::Zero();  // in the body frame (m)
};

struct BodyPoint {
  std::string name;
  int body = kGround;
  Eigen::Vector2d at = Eigen::Vector2d::Zero();
};

struct TreeConfig {
  std::string name = "toy_tree";
  bool floating = false;  // q = (x, y, body angles...) when true
  double base_mass = 0;   // a point mass at the floating base, kg
  std::vector<Body> bodies;
  std::vector<BodyPoint> contacts;
  std::vector<std::array<BodyPoint, 2>> loops;  // point a == point b, 2 rows each
  std::vector<int> actuated;                   // coordinates driven by actuators
  double g = 9.81;
};

class PlanarTree : public KernelModel {
 public:
  explicit PlanarTree(TreeConfig c) : c_(std::move(c)) {
    off_ = c_.floating ? 2 : 0;
    n_ = off_ + static_cast<int>(c_.bodies.size());
    if (c_.floating) q_names_ = {"x", "y"};
    for (const auto& b : c_.bodies) q_names_.push_back("q_" + b.name);
    const int nc = static_cast<int>(c_.contacts.size()), m = 2 * static_cast<int>(c_.loops.size());
    const int na = static_cast<int>(c_.actuated.size());
    kernels_ = {{"mass_matrix", n_, n_},     {"bias", n_, 1},
                {"kinetic_energy", 1, 1},    {"potential", 1, 1},
                {"gravity", n_, 1},          {"coriolis_matrix", n_, n_}};
    if (na > 0) kernels_.push_back({"actuation_matrix", n_, na});
    if (m > 0) {
      kernels_.push_back({"constraints", m, 1});
      kernels_.push_back({"constraint_jacobian", m, n_});
      kernels_.push_back({"constraint_bias", m, 1});
    }
    if (nc > 0) {
      kernels_.push_back({"contact_positions", nc, 2});
      kernels_.push_back({"contact_jacobian", 2 * nc, n_});
      kernels_.push_back({"contact_bias", 2 * nc, 1});
    }
    for (const auto& k : kernels_) kernel_names_.push_back(k.name);
    p_defaults_ = {c_.g};
  }

  const TreeConfig& config() const { return c_; }
  const std::string& name() const override { return c_.name; }
  int nq() const override { return n_; }
  int np() const override { return 1; }
  const std::vector<std::string>& q_names() const override { return q_names_; }
  const std::vector<std::string>& p_names() const override { return p_names_; }
  const std::vector<double>& p_defaults() const override { return p_defaults_; }
  int nkernels() const override { return static_cast<int>(kernels_.size()); }
  const std::string& kernel_name(int k) const override { return kernel_names_[k]; }
  KernelShape shape(int k) const override { return {kernels_[k].rows, kernels_[k].cols}; }
  std::string backend() const override { return "hand-written planar tree (tests)"; }

  void eval(int k, const double* qp, const double* qdp, const double* pp,
            double* out) const override {
    using RowMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(qp, n_);
    const Eigen::VectorXd qd =
        qdp ? Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(qdp, n_)) : Eigen::VectorXd::Zero(n_);
    const Eigen::MatrixXd R = evaluate(kernels_[k].name, q, qd, pp[0]);
    Eigen::Map<RowMat>(out, R.rows(), R.cols()) = R;
  }

  // A world point with its first and second derivatives in q.
  struct Point {
    Eigen::Vector2d x;
    Eigen::MatrixXd J;                 // 2 x n
    std::array<Eigen::MatrixXd, 2> H;  // per component, n x n
    Eigen::Vector2d bias(const Eigen::VectorXd& qd) const {  // Jdot qd = qd^T H qd
      return {qd.dot(H[0] * qd), qd.dot(H[1] * qd)};
    }
  };

  Point point(const BodyPoint& bp, const Eigen::VectorXd& q) const { return point(bp.body, bp.at, q); }

  Point point(int body, const Eigen::Vector2d& local, const Eigen::VectorXd& q) const {
    Point P;
    P.J = Eigen::MatrixXd::Zero(2, n_);
    P.H = {Eigen::MatrixXd::Zero(n_, n_), Eigen::MatrixXd::Zero(n_, n_)};
    P.x = local;
    if (body == kGround) return P;
    if (c_.floating) {
      P.x += q.head(2);
      P.J.leftCols(2).setIdentity();
    }
    if (body == kBase) return P;
    // the path root .. body with the vector each body contributes in its own frame
    std::vector<std::pair<int, Eigen::Vector2d>> path;
    Eigen::Vector2d v = local;
    for (int b = body; b >= 0; b = c_.bodies[b].parent) {
      path.insert(path.begin(), {b, v});
      v = c_.bodies[b].at;
    }
    P.x = v + (c_.floating ? Eigen::Vector2d(q.head(2)) : Eigen::Vector2d::Zero());
    double theta = 0;
    std::vector<int> coords;  // coordinates whose angle rotates the current body
    for (const auto& [b, vb] : path) {
      theta += q[off_ + b];
      coords.push_back(off_ + b);
      const Eigen::Matrix2d Rt = rotation(theta);
      const Eigen::Vector2d w = Rt * vb, dw(-w.y(), w.x());
      P.x += w;
      for (int j : coords) {
        P.J.col(j) += dw;
        for (int l : coords) {
          P.H[0](j, l) -= w.x();
          P.H[1](j, l) -= w.y();
        }
      }
    }
    return P;
  }

 private:
  struct KernelDef {
    std::string name;
    int rows, cols;
  };

  static Eigen::Matrix2d rotation(double t) {
    Eigen::Matrix2d R;
    R << std::cos(t), -std::sin(t), std::sin(t), std::cos(t);
    return R;
  }
  // d theta_b / dq: 1 for the coordinates of b and its ancestors
  Eigen::RowVectorXd angular(int b) const {
    Eigen::RowVectorXd w = Eigen::RowVectorXd::Zero(n_);
    for (; b >= 0; b = c_.bodies[b].parent) w[off_ + b] = 1;
    return w;
  }

  Eigen::MatrixXd evaluate(const std::string& k, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& qd, double g) const {
    if (k == "actuation_matrix") {
      Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n_, static_cast<int>(c_.actuated.size()));
      for (size_t j = 0; j < c_.actuated.size(); ++j) B(c_.actuated[j], static_cast<int>(j)) = 1;
      return B;
    }
    if (k == "constraints" || k == "constraint_jacobian" || k == "constraint_bias") {
      const int m = 2 * static_cast<int>(c_.loops.size());
      Eigen::MatrixXd out = Eigen::MatrixXd::Zero(m, k == "constraint_jacobian" ? n_ : 1);
      for (size_t i = 0; i < c_.loops.size(); ++i) {
        const Point A = point(c_.loops[i][0], q), B = point(c_.loops[i][1], q);
        const int r = 2 * static_cast<int>(i);
        if (k == "constraints") out.block(r, 0, 2, 1) = A.x - B.x;
        if (k == "constraint_jacobian") out.middleRows(r, 2) = A.J - B.J;
        if (k == "constraint_bias") out.block(r, 0, 2, 1) = A.bias(qd) - B.bias(qd);
      }
      return out;
    }
    if (k == "contact_positions" || k == "contact_jacobian" || k == "contact_bias") {
      const int nc = static_cast<int>(c_.contacts.size());
      Eigen::MatrixXd out = k == "contact_positions" ? Eigen::MatrixXd(nc, 2)
                            : k == "contact_jacobian" ? Eigen::MatrixXd(2 * nc, n_)
                                                      : Eigen::MatrixXd(2 * nc, 1);
      for (int i = 0; i < nc; ++i) {
        const Point P = point(c_.contacts[i], q);
        if (k == "contact_positions") out.row(i) = P.x.transpose();
        if (k == "contact_jacobian") out.middleRows(2 * i, 2) = P.J;
        if (k == "contact_bias") out.block(2 * i, 0, 2, 1) = P.bias(qd);
      }
      return out;
    }
    // mass terms: the floating base mass, then each body's centre of mass
    Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n_, n_);
    Eigen::VectorXd cq = Eigen::VectorXd::Zero(n_), G = Eigen::VectorXd::Zero(n_);
    std::vector<Eigen::MatrixXd> dM(n_, Eigen::MatrixXd::Zero(n_, n_));
    double U = 0;
    auto add_mass = [&](double m, const Point& P) {
      M += m * P.J.transpose() * P.J;
      cq += m * P.J.transpose() * P.bias(qd);
      G += g * m * P.J.row(1).transpose();
      U += g * m * P.x.y();
      for (int l = 0; l < n_; ++l) {
        Eigen::MatrixXd dJ(2, n_);  // d J / d q_l
        dJ.row(0) = P.H[0].col(l).transpose();
        dJ.row(1) = P.H[1].col(l).transpose();
        dM[l] += m * (dJ.transpose() * P.J + P.J.transpose() * dJ);
      }
    };
    if (c_.floating && c_.base_mass > 0) add_mass(c_.base_mass, point(kBase, {0, 0}, q));
    for (int b = 0; b < static_cast<int>(c_.bodies.size()); ++b) {
      add_mass(c_.bodies[b].mass, point(b, c_.bodies[b].com, q));
      const Eigen::RowVectorXd w = angular(b);
      M += c_.bodies[b].inertia * w.transpose() * w;
    }
    if (k == "mass_matrix") return M;
    if (k == "bias") return cq + G;
    if (k == "kinetic_energy") return Eigen::MatrixXd::Constant(1, 1, 0.5 * qd.dot(M * qd));
    if (k == "potential") return Eigen::MatrixXd::Constant(1, 1, U);
    if (k == "gravity") return G;
    if (k == "coriolis_matrix") {
      Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n_, n_);
      for (int i = 0; i < n_; ++i)
        for (int j = 0; j < n_; ++j)
          for (int l = 0; l < n_; ++l)
            C(i, j) += 0.5 * (dM[l](i, j) + dM[j](i, l) - dM[i](j, l)) * qd[l];
      return C;
    }
    throw std::logic_error("toy tree: no kernel " + k);
  }

  TreeConfig c_;
  int off_ = 0, n_ = 0;
  std::vector<std::string> q_names_, p_names_{"g"}, kernel_names_;
  std::vector<double> p_defaults_;
  std::vector<KernelDef> kernels_;
};

// A uniform bar of length l and mass m along its body x-axis, jointed at its start.
inline Body bar(std::string name, int parent, Eigen::Vector2d at, double l, double m) {
  return {std::move(name), parent, at, m, m * l * l / 12, {l / 2, 0}};
}

// Serial chain of uniform bars hanging from the ground origin (angle -pi/2 hangs down).
inline TreeConfig chain(const std::vector<double>& lengths, const std::vector<double>& masses) {
  TreeConfig c;
  c.name = "toy_chain_" + std::to_string(lengths.size());
  for (size_t i = 0; i < lengths.size(); ++i)
    c.bodies.push_back(bar("link" + std::to_string(i + 1), static_cast<int>(i) - 1,
                           i == 0 ? Eigen::Vector2d(0, 0) : Eigen::Vector2d(lengths[i - 1], 0),
                           lengths[i], masses[i]));
  return c;
}

// Double pendulum of point masses m1, m2 on massless rods l1, l2 from the ground origin;
// q = (absolute angle of rod 1 from +x, angle of rod 2 relative to rod 1).
inline TreeConfig double_pendulum(double m1, double m2, double l1, double l2) {
  TreeConfig c;
  c.name = "toy_double_pendulum";
  c.bodies = {{"rod1", kGround, {0, 0}, m1, 0, {l1, 0}}, {"rod2", 0, {l1, 0}, m2, 0, {l2, 0}}};
  c.actuated = {0, 1};
  return c;
}

// Four-bar: crank a from the ground pivot (0, 0), coupler b, rocker c closing on the ground
// pivot (d, 0); q = (crank angle, coupler relative, rocker relative), one loop (2 rows).
inline TreeConfig four_bar(double a, double b, double c, double d) {
  TreeConfig t;
  t.name = "toy_four_bar";
  t.bodies = {bar("crank", kGround, {0, 0}, a, 1.0), bar("coupler", 0, {a, 0}, b, 2.0),
              bar("rocker", 1, {b, 0}, c, 1.5)};
  t.loops = {{BodyPoint{"tip", 2, {c, 0}}, BodyPoint{"pivot", kGround, {d, 0}}}};
  t.actuated = {0};
  return t;
}

// Planar biped: hip on a floating base (x, y) carrying a torso, two legs and two feet with
// heel and toe contact points. q = (x, y, torso, leg1, foot1, leg2, foot2); angles relative
// to the parent; upright torso = pi/2, vertical leg = -pi/2 relative to the ground, flat
// foot = 0 relative to the ground, ankle 0.08 m above the sole; feet symmetric about the
// ankle. Contacts: heel1, toe1, heel2, toe2; hips and ankles actuated (coordinates 3..6).
inline TreeConfig biped() {
  TreeConfig t;
  t.name = "toy_biped";
  t.floating = true;
  t.base_mass = 10;
  const double L = 0.8;
  t.bodies = {bar("torso", kBase, {0, 0}, 0.6, 20),
              // legs hang from the hip point (the torso frame origin)
              bar("leg1", 0, {0, 0}, L, 5),
              {"foot1", 1, {L, 0}, 1.0, 0.01, {0, -0.05}},
              bar("leg2", 0, {0, 0}, L, 5),
              {"foot2", 3, {L, 0}, 1.0, 0.01, {0, -0.05}}};
  t.contacts = {{"heel1", 2, {-0.1, -0.08}}, {"toe1", 2, {0.1, -0.08}},
                {"heel2", 4, {-0.1, -0.08}}, {"toe2", 4, {0.1, -0.08}}};
  t.actuated = {3, 4, 5, 6};
  return t;
}

// q of biped(): hip at (x, y), torso upright, leg i at absolute angle -pi/2 + leg_i (leg_i > 0
// swings it forward, +x), foot i at absolute angle foot_i (> 0: toe up). With a flat foot
// the sole is on the ground when y = 0.8 cos(leg_i) + 0.08.
inline Eigen::VectorXd biped_pose(double x, double y, double leg1, double foot1, double leg2,
                                  double foot2) {
  const double up = M_PI / 2, l1 = -M_PI / 2 + leg1, l2 = -M_PI / 2 + leg2;
  Eigen::VectorXd q(7);
  q << x, y, up, l1 - up, foot1 - l1, l2 - up, foot2 - l2;
  return q;
}

// A point mass m on the floating base with one contact point at it; q = (x, y).
inline TreeConfig point_mass(double m) {
  TreeConfig t;
  t.name = "toy_point_mass";
  t.floating = true;
  t.base_mass = m;
  t.contacts = {{"mass", kBase, {0, 0}}};
  return t;
}

// Closed form: point masses m1 at (x1, y1), m2 at (x2, y2), q = (x1, y1, x2, y2), rods of
// length l1 (origin to mass 1) and l2 (mass 1 to mass 2) as the loop constraints
//   Phi = (|p1|^2 - l1^2, |p2 - p1|^2 - l2^2) / 2.
class CartesianDoublePendulum : public KernelModel {
 public:
  CartesianDoublePendulum(double m1, double m2, double l1, double l2, double g = 9.81)
      : m1_(m1), m2_(m2), l1_(l1), l2_(l2), p_{g} {}
  const std::string& name() const override { return name_; }
  int nq() const override { return 4; }
  int np() const override { return 1; }
  const std::vector<std::string>& q_names() const override { return q_names_; }
  const std::vector<std::string>& p_names() const override { return p_names_; }
  const std::vector<double>& p_defaults() const override { return p_; }
  int nkernels() const override { return static_cast<int>(names_.size()); }
  const std::string& kernel_name(int k) const override { return names_[k]; }
  KernelShape shape(int k) const override {
    static const KernelShape s[] = {{4, 4}, {4, 1}, {1, 1}, {2, 1}, {2, 4}, {2, 1}};
    return s[k];
  }
  std::string backend() const override { return "hand-written closed form (tests)"; }
  void eval(int k, const double* q, const double* qd, const double* p, double* out) const override {
    const double x1 = q[0], y1 = q[1], dx = q[2] - q[0], dy = q[3] - q[1], g = p[0];
    const double v1x = qd ? qd[0] : 0, v1y = qd ? qd[1] : 0;
    const double dvx = qd ? qd[2] - qd[0] : 0, dvy = qd ? qd[3] - qd[1] : 0;
    switch (k) {
      case 0:  // mass_matrix
        for (int i = 0; i < 16; ++i) out[i] = 0;
        out[0] = out[5] = m1_;
        out[10] = out[15] = m2_;
        return;
      case 1:  // bias: gravity only
        out[0] = 0, out[1] = m1_ * g, out[2] = 0, out[3] = m2_ * g;
        return;
      case 2:  // potential
        out[0] = g * (m1_ * y1 + m2_ * q[3]);
        return;
      case 3:  // constraints
        out[0] = 0.5 * (x1 * x1 + y1 * y1 - l1_ * l1_);
        out[1] = 0.5 * (dx * dx + dy * dy - l2_ * l2_);
        return;
      case 4: {  // constraint_jacobian
        const double J[8] = {x1, y1, 0, 0, -dx, -dy, dx, dy};
        for (int i = 0; i < 8; ++i) out[i] = J[i];
        return;
      }
      case 5:  // constraint_bias = Jdot qd
        out[0] = v1x * v1x + v1y * v1y;
        out[1] = dvx * dvx + dvy * dvy;
        return;
    }
  }

 private:
  double m1_, m2_, l1_, l2_;
  std::vector<double> p_;
  std::string name_ = "toy_cartesian_double_pendulum";
  std::vector<std::string> q_names_{"x1", "y1", "x2", "y2"}, p_names_{"g"};
  std::vector<std::string> names_{"mass_matrix", "bias",           "potential",
                                  "constraints", "constraint_jacobian", "constraint_bias"};
};

}  // namespace sinew::toy
