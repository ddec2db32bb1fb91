// Prescribed (rheonomic) coordinates: the reduced kernels of specs/compensating_mass_biped.yaml
// against an independent Lagrangian of the same machine written here (rotation matrices,
// body velocities, Euler-Lagrange rows of the two tipping coordinates on the programs), and
// the reduced kernels' derivatives against finite differences. The machine's numbers are
// typed from the spec: a change there must be mirrored here.
#include <gtest/gtest.h>

#include <ginac/ginac.h>

#include <Eigen/Dense>
#include <random>

#include "generated/registry.h"
#include "runtime/dynamics/reduced_model.h"
#include "runtime/kernel_model.h"

namespace sinew {
namespace {

using GiNaC::ex;
using GiNaC::matrix;
using GiNaC::symbol;

matrix rx(const ex& a) {
  return matrix{{1, 0, 0}, {0, GiNaC::cos(a), -GiNaC::sin(a)}, {0, GiNaC::sin(a), GiNaC::cos(a)}};
}
matrix ry(const ex& a) {
  return matrix{{GiNaC::cos(a), 0, GiNaC::sin(a)}, {0, 1, 0}, {-GiNaC::sin(a), 0, GiNaC::cos(a)}};
}
matrix col(const ex& x, const ex& y, const ex& z) { return matrix{{x}, {y}, {z}}; }

// The Lagrangian of the biped and its Euler-Lagrange rows of roll and pitch.
struct Lagrangian {
  symbol q[6], qd[6], qdd[6];  // roll, pitch, stance_hip, swing_hip, psi, theta
  symbol T{"T"}, am{"alpha_m"}, sag{"sag"}, lat{"lat"}, t{"t"};
  ex rows[2];                  // E_roll, E_pitch with the programs substituted

  Lagrangian() {
    const ex l = ex(8) / 10, w = ex(12) / 100, hb = ex(15) / 100, e = ex(3) / 10, c = ex(6) / 10;
    const ex mleg = 6, mb = 25, mc = 20, g = ex(981) / 100;
    const matrix ileg = matrix{{mleg * l * l / 12, 0, 0}, {0, mleg * l * l / 12, 0}, {0, 0, 0}};
    const matrix itrunk = matrix{{ex(12) / 10, 0, 0}, {0, ex(9) / 10, 0}, {0, 0, ex(5) / 10}};
    const matrix r1 = rx(q[0]).mul(ry(q[1]));
    const matrix o2 = r1.mul(col(0, 0, l));
    const matrix r2 = r1.mul(ry(q[2]));
    const matrix r3 = r2.mul(ry(q[3]));
    const matrix o3 = o2.add(r2.mul(col(0, -lat * w, 0)));
    const matrix o4 = o2.add(r2.mul(col(0, -lat * w / 2, e)));
    const matrix r4 = r2.mul(ry(q[4])).mul(rx(q[5]));
    struct Part {
      ex m;
      matrix com, R, I;
    };
    const std::vector<Part> parts = {
        {mleg, r1.mul(col(0, 0, l / 2)), r1, ileg},
        {mb, o2.add(r2.mul(col(0, -lat * w / 2, hb))), r2, itrunk},
        {mleg, o3.add(r3.mul(col(0, 0, -l / 2))), r3, ileg},
        {mc, o4.add(r4.mul(col(0, 0, c))), r4, matrix(3, 3)},
    };
    auto dt = [&](const ex& f) {
      ex d = 0;
      for (int k = 0; k < 6; ++k) d += f.diff(q[k]) * qd[k];
      return d;
    };
    ex kin = 0, pot = 0;
    for (const Part& p : parts) {
      matrix v(3, 1), rdot(3, 3);
      for (unsigned i = 0; i < 3; ++i) v(i, 0) = dt(p.com(i, 0));
      for (unsigned i = 0; i < 3; ++i)
        for (unsigned j = 0; j < 3; ++j) rdot(i, j) = dt(p.R(i, j));
      const matrix wskew = p.R.transpose().mul(rdot);  // body-frame angular velocity
      const matrix om = col(wskew(2, 1), wskew(0, 2), wskew(1, 0));
      kin += p.m * v.transpose().mul(v)(0, 0) / 2 + om.transpose().mul(p.I).mul(om)(0, 0) / 2;
      pot += p.m * g * p.com(2, 0);
    }
    const ex half = am / 4 * (1 - GiNaC::cos(2 * GiNaC::Pi * t / T));
    const ex prog[4] = {0, sag * half, -sag * half, -sag * half};
    GiNaC::exmap on;
    for (int k = 0; k < 4; ++k) {
      on[q[k]] = prog[k];
      on[qd[k]] = prog[k].diff(t);
      on[qdd[k]] = prog[k].diff(t, 2);
    }
    for (int r = 0; r < 2; ++r) {
      const ex p = kin.diff(qd[r]);
      ex e_r = -kin.diff(q[r]) + pot.diff(q[r]);
      for (int j = 0; j < 6; ++j) e_r += p.diff(q[j]) * qd[j] + p.diff(qd[j]) * qdd[j];
      rows[r] = e_r.subs(on);
    }
  }
};

class Prescribed : public ::testing::Test {
 protected:
  void SetUp() override {
    const sinew_model_info* info = linked_model("compensating_mass_biped");
    ASSERT_NE(info, nullptr);
    model_ = std::make_unique<FunctionTableModel>(info, "linked");
    reduced_ = std::make_unique<ReducedModel>(*model_, std::vector<int>{4, 5},
                                              std::vector<int>{0, 1, 2, 3});
  }
  Eigen::VectorXd params(double T, double am, double sag, double lat, double t) const {
    Eigen::VectorXd p(5);
    p << T, am, sag, lat, t;
    return p;
  }
  std::unique_ptr<FunctionTableModel> model_;
  std::unique_ptr<ReducedModel> reduced_;
};

TEST_F(Prescribed, KernelLayoutAndTimeInput) {
  EXPECT_EQ(model_->np(), 5);
  EXPECT_EQ(model_->p_names().back(), "t");
  EXPECT_EQ(model_->q_names()[4], "psi");
  EXPECT_EQ(model_->q_names()[5], "theta");
  // the program and its derivatives: pitch = sag alpha_m/4 (1 - cos(2 pi t/T))
  const int id = model_->require("prescribed_motion");
  const Eigen::VectorXd p = params(1.1, 0.4, -1, 1, 0.3);
  Eigen::Matrix<double, 4, 3, Eigen::RowMajor> m;
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
  model_->eval(id, q.data(), q.data(), p.data(), m.data());
  const double w = 2 * M_PI / 1.1;
  EXPECT_NEAR(m(1, 0), -0.1 * (1 - std::cos(w * 0.3)), 1e-15);
  EXPECT_NEAR(m(1, 1), -0.1 * w * std::sin(w * 0.3), 1e-14);
  EXPECT_NEAR(m(1, 2), -0.1 * w * w * std::cos(w * 0.3), 1e-13);
  EXPECT_EQ(m(0, 0), 0);
  EXPECT_NEAR(m(2, 0), -m(1, 0), 1e-16);
}

TEST_F(Prescribed, ReducedEquationsMatchAnIndependentLagrangian) {
  const Lagrangian L;
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0, scale = 0;
  for (int trial = 0; trial < 6; ++trial) {
    const double T = 0.8 + 0.3 * u(rng), am = 0.5 + 0.3 * u(rng), t = T * (0.5 + 0.5 * u(rng));
    const double sag = trial % 2 ? 1 : -1, lat = trial % 3 ? 1 : -1;
    const Eigen::Vector2d qf(0.3 * u(rng), 0.3 * u(rng)), qdf(u(rng), u(rng)),
        qddf(2 * u(rng), 2 * u(rng));
    const Eigen::VectorXd p = params(T, am, sag, lat, t);
    Eigen::VectorXd q, qd, pp = p;
    reduced_->full_state(t, qf, qdf, pp, q, qd);
    Eigen::Matrix<double, 2, 2, Eigen::RowMajor> M;
    Eigen::Vector2d b;
    model_->eval(model_->require("reduced_mass_matrix"), q.data(), qd.data(), p.data(), M.data());
    model_->eval(model_->require("reduced_bias"), q.data(), qd.data(), p.data(), b.data());
    const Eigen::Vector2d kernel = M * qddf + b;
    GiNaC::exmap at{{L.T, T}, {L.am, am}, {L.sag, sag}, {L.lat, lat}, {L.t, t}};
    for (int k = 0; k < 2; ++k) {
      at[L.q[4 + k]] = qf[k];
      at[L.qd[4 + k]] = qdf[k];
      at[L.qdd[4 + k]] = qddf[k];
    }
    for (int r = 0; r < 2; ++r) {
      const double lag = GiNaC::ex_to<GiNaC::numeric>(L.rows[r].subs(at).evalf()).to_double();
      worst = std::max(worst, std::abs(lag - kernel[r]));
      scale = std::max(scale, std::abs(lag));
    }
  }
  EXPECT_GT(scale, 1.0);  // the rows are N m of order 10..100, not trivially zero
  EXPECT_LT(worst, 1e-10 * scale);
}

TEST_F(Prescribed, AccelerationJacobianMatchesFiniteDifferences) {
  const Eigen::VectorXd p = params(0.9, 0.5, 1, 1, 0.2);
  const Eigen::Vector2d qf(0.1, -0.15), qdf(0.4, -0.3);
  Eigen::VectorXd qdd;
  Eigen::MatrixXd dq, dqd;
  ASSERT_TRUE(reduced_->acceleration(0.2, qf, qdf, p, qdd, &dq, &dqd));
  const double h = 1e-6;
  double worst = 0;
  for (int k = 0; k < 2; ++k) {
    Eigen::VectorXd a, b;
    Eigen::Vector2d e = Eigen::Vector2d::Zero();
    e[k] = h;
    reduced_->acceleration(0.2, qf + e, qdf, p, a);
    reduced_->acceleration(0.2, qf - e, qdf, p, b);
    worst = std::max(worst, ((a - b) / (2 * h) - dq.col(k)).lpNorm<Eigen::Infinity>());
    reduced_->acceleration(0.2, qf, qdf + e, p, a);
    reduced_->acceleration(0.2, qf, qdf - e, p, b);
    worst = std::max(worst, ((a - b) / (2 * h) - dqd.col(k)).lpNorm<Eigen::Infinity>());
  }
  EXPECT_GT(dq.norm(), 1.0);
  EXPECT_LT(worst, 1e-6);
}

TEST_F(Prescribed, GroundReactionAtRestIsTheWeight) {
  // alpha_m = 0 and the lever upright at rest: no motion, the ground carries m g
  const Eigen::VectorXd p = params(1.0, 0.0, 1, 1, 0.3);
  const Eigen::Vector2d z = Eigen::Vector2d::Zero();
  const Eigen::VectorXd a = reduced_->com_acceleration(0.3, z, z, z, p);
  EXPECT_LT(a.norm(), 1e-14);
}

}  // namespace
}  // namespace sinew
