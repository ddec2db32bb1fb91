// The ground support as a kernel of the parameters (support_interval): a new value of a
// symbolic parameter it depends on moves it at run time, to the interval a recompile with
// that value as the default gives; the ABI's support_x stays the interval at the defaults.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "compiler/open_model.h"
#include "compiler/pipeline.h"
#include "runtime/analysis/equilibrium.h"

namespace sinew {
namespace {

namespace fs = std::filesystem;

// tests/specs/finger.yaml's two links, standing on a support whose front end s_front is a
// kernel input (symbolic) and whose rear end folds.
std::string support_spec(double s_front) {
  return R"(model: finger_support
planar: true
gravity: [0, -9.81]
support: [-s_rear, s_front]
parameters:
  s_rear: {value: 0.01, unit: m}
  s_front: {value: )" +
         std::to_string(s_front) + R"(, unit: m, symbolic: true}
bodies:
  - name: proximal
    parent: ground
    joint: {name: q1}
    mass: 0.02
    com: [0, 0.025]
    inertia: 4e-6
  - name: distal
    parent: proximal
    joint: {name: q2, at: [0, 0.05]}
    mass: 0.01
    com: [0, 0.02]
    inertia: 1.5e-6
)";
}

class SupportKernel : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("sinew-support-" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  fs::path dir_;
};

TEST_F(SupportKernel, SetOfASymbolicParameterGivesTheIntervalOfARecompile) {
  OpenOptions jit;
  jit.cache_dir = SINEW_TEST_CACHE_DIR;
  const std::shared_ptr<KernelModel> model =
      open_model(write("finger_support.yaml", support_spec(0.02)), jit);
  const StaticModel statics(*model, static_model_info(*model));
  ASSERT_GE(model->find("support_interval"), 0);
  const int j = statics.param("s_front");
  Eigen::VectorXd p =
      Eigen::Map<const Eigen::VectorXd>(model->p_defaults().data(), model->np());

  // the ABI's interval is the one at the defaults, and so is the kernel's there
  ASSERT_TRUE(statics.info().support_x.has_value());
  EXPECT_EQ(*statics.info().support_x, (std::array<double, 2>{-0.01, 0.02}));
  EXPECT_EQ(statics.support(p), statics.info().support_x);

  // --set s_front=0.035, as the command line does it: p only, no recompile
  p[j] = 0.035;
  const auto moved = statics.support(p);
  ASSERT_TRUE(moved.has_value());

  // the spec recompiled with 0.035 as its default: derive's value and the kernel's agree
  const std::string edited = write("finger_support_edited.yaml", support_spec(0.035));
  const CompiledSpec recompiled = compile_spec(edited);
  ASSERT_TRUE(recompiled.kernels.desc.has_support);
  EXPECT_EQ((*moved)[0], recompiled.kernels.desc.support_x[0]);
  EXPECT_EQ((*moved)[1], recompiled.kernels.desc.support_x[1]);
  EXPECT_EQ(*moved, (std::array<double, 2>{-0.01, 0.035}));

  // and an equilibrium result at the new p reports the CoM against the moved support
  EquilibriumResult r = solve_critical_point(statics, p, Eigen::Vector2d(0.1, 0.1));
  ASSERT_TRUE(r.converged) << r.message;
  ASSERT_TRUE(r.com_over_support.has_value());
  EXPECT_EQ(*r.com_over_support, r.com.x() >= -0.01 && r.com.x() <= 0.035);
}

TEST_F(SupportKernel, ModelWithoutSupportHasNoKernelAndNoInterval) {
  std::string text = support_spec(0.02);
  text.erase(text.find("support: [-s_rear, s_front]\n"), 28);
  OpenOptions interpreted;
  interpreted.backend = Backend::Interpreted;
  const std::shared_ptr<KernelModel> model = open_model(write("no_support.yaml", text),
                                                        interpreted);
  EXPECT_LT(model->find("support_interval"), 0);
  const StaticModel statics(*model, static_model_info(*model));
  EXPECT_FALSE(statics.support(Eigen::Map<const Eigen::VectorXd>(model->p_defaults().data(),
                                                                  model->np()))
                   .has_value());
}

}  // namespace
}  // namespace sinew
