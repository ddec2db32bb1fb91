// Prescribed coordinates in the classical case (a driven program, a passive free
// coordinate, R = F): a planar pendulum on a support that slides along x by the program
// x_s(t) = A sin(w t). Its reduced equation has the closed form
//   m l^2 th'' + m l (g sin th + x_s'' cos th) = 0
// (th from the downward vertical), checked on the interpreted kernels at random states;
// and a spec without 'prescribed' gets no time parameter.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "compiler/pipeline.h"
#include "runtime/dynamics/reduced_model.h"

namespace sinew {
namespace {

std::string write_spec(const std::string& name, const std::string& text) {
  const std::string path = std::string(SINEW_BINARY_DIR) + "/" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

const char* kCart = R"(model: prescribed_cart
parameters:
  A: {value: 0.2, symbolic: true}
  w: {value: 3, symbolic: true}
  l: 0.7
  m: 1.5
bodies:
  - name: cart
    parent: ground
    joint: {name: xs, type: prismatic, actuated: true, prescribed: A*sin(w*t)}
  - name: bob
    parent: cart
    joint: {name: th, offset: -pi/2}
    mass: m
    com: [l, 0]
)";

TEST(DynamicsPrescribedSupport, PendulumOnADrivenCartMatchesTheClosedForm) {
  const CompiledSpec spec = compile_spec(write_spec("prescribed_cart", kCart));
  const auto model = make_model(spec, Backend::Interpreted);
  ASSERT_EQ(model->p_names().back(), "t");
  const ReducedModel r(*model, {1}, {0});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double l = 0.7, m = 1.5, g = 9.81;
  for (int k = 0; k < 5; ++k) {
    const double A = 0.2 + 0.1 * u(rng), w = 3 + u(rng), t = 2 + u(rng);
    Eigen::VectorXd p(3);
    p << A, w, t;
    const Eigen::VectorXd th = Eigen::VectorXd::Constant(1, u(rng)),
                          thd = Eigen::VectorXd::Constant(1, 2 * u(rng));
    Eigen::VectorXd qdd;
    ASSERT_TRUE(r.acceleration(t, th, thd, p, qdd));
    const double xdd = -A * w * w * std::sin(w * t);
    const double closed = -(g * std::sin(th[0]) + xdd * std::cos(th[0])) / l;
    EXPECT_NEAR(qdd[0], closed, 1e-12 * (1 + std::abs(closed)));
    // the centre of mass acceleration of the bob (the only mass): the cart's plus the swing
    const Eigen::VectorXd a = r.com_acceleration(t, th, thd, qdd, p);
    const double ax = xdd + l * (std::cos(th[0]) * qdd[0] - std::sin(th[0]) * thd[0] * thd[0]);
    const double ay = l * (std::sin(th[0]) * qdd[0] + std::cos(th[0]) * thd[0] * thd[0]);
    EXPECT_NEAR(a[0], ax, 1e-12 * (1 + std::abs(ax)));
    EXPECT_NEAR(a[1], ay, 1e-12 * (1 + std::abs(ay)));
  }
  (void)m;
}

TEST(DynamicsPrescribedSupport, NoProgramNoTimeParameter) {
  std::string text = kCart;
  text.replace(text.find(", prescribed: A*sin(w*t)"), 24, "");
  const CompiledSpec spec = compile_spec(write_spec("unprescribed_cart", text));
  for (const std::string& n : spec.kernels.in.p_names) EXPECT_NE(n, "t");
  EXPECT_EQ(spec.kernels.find("reduced_mass_matrix"), nullptr);
  EXPECT_EQ(spec.kernels.find("prescribed_motion"), nullptr);
}

}  // namespace
}  // namespace sinew
