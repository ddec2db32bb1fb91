// Sinew's dynamics kernels against MuJoCo 2.2 on the same tree models: mass matrix
// (mj_fullM), bias h = C qd + G (qfrc_bias), and the total CoM, its velocity and the
// angular momentum about it (subtree_com / subtree_linvel / subtree_angmom of the world
// body), at 100 random states each. Damping, armature, friction loss, springs: zero;
// contacts disabled. The models are built twice from the same numbers: as a Mechanism
// and as MJCF (test_dynamics_models.h).
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Dense>
#include <cstdio>
#include <fstream>
#include <memory>

#include "compiler/codegen/jit.h"
#include "compiler/mechanism/resolve.h"
#include "generated/registry.h"
#include "test_dynamics_models.h"

namespace sinew::testing {
namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Mat eval(const KernelModel& m, const std::string& k, const std::vector<double>& q,
         const std::vector<double>& qd) {
  const int id = m.require(k);
  Mat out(m.shape(id).rows, m.shape(id).cols);
  m.eval(id, q.data(), qd.data(), nullptr, out.data());
  return out;
}

struct MujocoModel {
  mjModel* model = nullptr;
  mjData* data = nullptr;
  ~MujocoModel() {
    if (data) mj_deleteData(data);
    if (model) mj_deleteModel(model);
  }
};

std::unique_ptr<MujocoModel> load(const std::string& xml, const std::string& name) {
  const std::string path = std::string(SINEW_BINARY_DIR) + "/" + name + "_mujoco.xml";
  std::ofstream(path) << xml;
  auto mj = std::make_unique<MujocoModel>();
  char error[1000] = "";
  mj->model = mj_loadXML(path.c_str(), nullptr, error, sizeof error);
  if (!mj->model)
    ADD_FAILURE() << "MuJoCo: " << error << "\n" << xml;
  else
    mj->data = mj_makeData(mj->model);
  return mj;
}

double max_abs(const Mat& a) { return a.size() ? a.cwiseAbs().maxCoeff() : 0.0; }

// Compares the kernels of `mech` with MuJoCo's model of t at 100 random states
void compare_kernels(const KernelModel& kernels, const Mechanism& mech, const TestModel& t,
                     unsigned seed) {
  const KernelModel* sm = &kernels;
  const std::unique_ptr<MujocoModel> mj = load(to_mjcf(t), t.name);
  ASSERT_NE(mj->data, nullptr);
  const mjModel* m = mj->model;
  mjData* d = mj->data;
  const int n = static_cast<int>(mech.coords.size());
  ASSERT_EQ(m->nv, n);
  std::vector<int> qadr(n), vadr(n);  // MuJoCo addresses of each Sinew coordinate
  for (int i = 0; i < n; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, mech.coords[i].name.c_str());
    ASSERT_GE(j, 0) << mech.coords[i].name;
    qadr[i] = m->jnt_qposadr[j];
    vadr[i] = m->jnt_dofadr[j];
  }
  const int dim = t.dim;
  std::mt19937 rng(seed);
  double err_m = 0, err_h = 0, err_com = 0, err_vcom = 0, err_l = 0, scale_m = 0, scale_h = 0;
  std::vector<double> full(static_cast<size_t>(n) * n);
  for (int trial = 0; trial < 100; ++trial) {
    std::vector<double> q(n), qd(n);
    for (int i = 0; i < n; ++i) {
      q[i] = uniform(rng, -1.5, 1.5);
      qd[i] = uniform(rng, -2, 2);
      d->qpos[qadr[i]] = q[i];
      d->qvel[vadr[i]] = qd[i];
    }
    mj_fwdPosition(m, d);
    mj_fwdVelocity(m, d);
    mj_subtreeVel(m, d);
    mj_fullM(m, full.data(), d->qM);
    const Mat mass = eval(*sm, "mass_matrix", q, qd), h = eval(*sm, "bias", q, qd);
    Mat mass_mj(n, n), h_mj(n, 1);
    for (int i = 0; i < n; ++i) {
      h_mj(i, 0) = d->qfrc_bias[vadr[i]];
      for (int j = 0; j < n; ++j) mass_mj(i, j) = full[vadr[i] * n + vadr[j]];
    }
    err_m = std::max(err_m, max_abs(mass - mass_mj));
    err_h = std::max(err_h, max_abs(h - h_mj));
    scale_m = std::max(scale_m, max_abs(mass_mj));
    scale_h = std::max(scale_h, max_abs(h_mj));

    const Mat com = eval(*sm, "com", q, qd), vcom = eval(*sm, "com_velocity", q, qd);
    const Mat lg = eval(*sm, "centroidal_angular_momentum", q, qd);
    for (int k = 0; k < dim; ++k) {
      err_com = std::max(err_com, std::abs(com(k, 0) - d->subtree_com[k]));
      err_vcom = std::max(err_vcom, std::abs(vcom(k, 0) - d->subtree_linvel[k]));
    }
    if (dim == 2) {
      err_l = std::max(err_l, std::abs(lg(0, 0) - d->subtree_angmom[2]));
    } else {
      for (int k = 0; k < 3; ++k)
        err_l = std::max(err_l, std::abs(lg(k, 0) - d->subtree_angmom[k]));
    }
  }
  std::printf(
      "%s (n = %d): max |M - M_mujoco| = %.3g (max |M| %.3g), max |h - qfrc_bias| = %.3g "
      "(max |h| %.3g), com %.3g, com velocity %.3g, centroidal angular momentum %.3g\n",
      t.name.c_str(), n, err_m, scale_m, err_h, scale_h, err_com, err_vcom, err_l);
  EXPECT_LE(err_m, 1e-10);
  EXPECT_LE(err_h, 1e-10);
  EXPECT_LE(err_com, 1e-10);
  EXPECT_LE(err_vcom, 1e-10);
  EXPECT_LE(err_l, 1e-10);
}

// Builds the kernels of t by the compiler (JIT) and compares them with MuJoCo
void compare(const TestModel& t, unsigned seed) {
  const Mechanism mech = to_mechanism(t);
  const KernelSet ks = dynamics_kernels(mech);
  JitOptions jo;
  jo.cache_dir = std::string(SINEW_TEST_CACHE_DIR) + "/jit";
  jo.extra_flags = {"-O0"};  // the kernels are checked, not timed: compile quickly
  const std::shared_ptr<KernelModel> sm = jit_compile(ks, jo);
  compare_kernels(*sm, mech, t, seed);
}

// A committed spec: its generated kernels, linked into this test, against MuJoCo's model
// of the same spec at the parameter defaults.
void compare_spec(const std::string& name, unsigned seed) {
  const Mechanism mech = load_mechanism(std::string(SINEW_SOURCE_DIR) + "/specs/" + name + ".yaml");
  const sinew_model_info* info = linked_model(name);
  ASSERT_NE(info, nullptr) << name;
  const FunctionTableModel kernels(info, "linked");
  compare_kernels(kernels, mech, from_mechanism(mech), seed);
}

TEST(DynamicsMujoco, RevoluteKneeBipedSpec) { compare_spec("revolute_knee_biped", 21); }

TEST(DynamicsMujoco, HumanLegSpec) { compare_spec("human_leg", 22); }

TEST(DynamicsMujoco, PlanarRevoluteChain) {
  std::mt19937 rng(1);
  compare(planar_chain(rng, 5), 11);
}

TEST(DynamicsMujoco, PlanarFloatingBase) {
  std::mt19937 rng(2);
  compare(planar_floating_chain(rng, 3), 12);
}

TEST(DynamicsMujoco, SpatialTree) {
  std::mt19937 rng(3);
  compare(spatial_tree(rng), 13);
}

TEST(DynamicsMujoco, SpatialFloatingBase) {
  std::mt19937 rng(4);
  compare(spatial_floating_tree(rng), 14);
}

}  // namespace
}  // namespace sinew::testing
