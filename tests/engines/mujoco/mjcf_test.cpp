// The generated MJCF compiles to exactly the Arm: masses, inertias, frames,
// joints and options, bit for bit; the committed models/*.xml are current.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "mjcf.hpp"
#include "model/model_file.hpp"
#include "mujoco_support.hpp"

namespace crossdyn::mujoco {
namespace {

Arm odd_arm() {
  // Five unequal links, damping on some joints, gravity off-axis, numbers
  // that are not short decimals: any rounding in the MJCF would show.
  Arm arm;
  arm.name = "odd <&> \"arm\"";
  arm.gravity = {0.3, -9.80665, 0.1};
  const double length[] = {1.0 / 3.0, 0.7, 0.123456789012345, 1.1, 0.29};
  for (int i = 0; i < 5; ++i)
    arm.links.push_back({length[i], 0.04 + 0.01 * i, 0.05 / 3.0, 0.5 + i / 7.0, i % 2 ? 0.1 * i : 0.0});
  return arm;
}

void expect_model_is_arm(const Arm& arm, double dt, mjtIntegrator integrator, const char* integrator_name) {
  SCOPED_TRACE(arm.name);
  ModelPtr m = load_mjcf(make_mjcf(arm, {dt, integrator_name}));
  const int n = arm.dof();
  ASSERT_EQ(m->nq, n);
  ASSERT_EQ(m->nv, n);
  ASSERT_EQ(m->nbody, n + 1);  // world + one body per link
  ASSERT_EQ(m->njnt, n);
  EXPECT_EQ(m->nu, 0);
  EXPECT_EQ(m->opt.timestep, dt);
  EXPECT_EQ(m->opt.integrator, integrator);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(m->opt.gravity[k], arm.gravity[k]);
  EXPECT_TRUE(m->opt.disableflags & mjDSBL_CONTACT);
  EXPECT_TRUE(m->opt.enableflags & mjENBL_ENERGY);
  EXPECT_EQ(m->body_mass[0], 0.0);  // the world carries nothing
  for (int i = 0; i < n; ++i) {
    SCOPED_TRACE("link " + std::to_string(i + 1));
    const Link& l = arm.links[i];
    const int b = i + 1;
    EXPECT_EQ(m->body_parentid[b], i);
    EXPECT_EQ(m->body_mass[b], l.mass);
    EXPECT_EQ(m->body_inertia[3 * b + 0], l.ixx());
    EXPECT_EQ(m->body_inertia[3 * b + 1], l.iyy());
    EXPECT_EQ(m->body_inertia[3 * b + 2], l.izz());
    // Inertial frame: at a/2 along x, axes along the body's (unit quaternion).
    EXPECT_EQ(m->body_ipos[3 * b + 0], 0.5 * l.length);
    EXPECT_EQ(m->body_ipos[3 * b + 1], 0.0);
    EXPECT_EQ(m->body_ipos[3 * b + 2], 0.0);
    EXPECT_EQ(m->body_iquat[4 * b + 0], 1.0);
    for (int k = 1; k < 4; ++k) EXPECT_EQ(m->body_iquat[4 * b + k], 0.0);
    // Body frame at the tip of the previous link, parallel to it.
    EXPECT_EQ(m->body_pos[3 * b + 0], i == 0 ? 0.0 : arm.links[i - 1].length);
    EXPECT_EQ(m->body_pos[3 * b + 1], 0.0);
    EXPECT_EQ(m->body_pos[3 * b + 2], 0.0);
    EXPECT_EQ(m->body_quat[4 * b + 0], 1.0);
    for (int k = 1; k < 4; ++k) EXPECT_EQ(m->body_quat[4 * b + k], 0.0);
    // Hinge about +z at the body origin; nothing but the model's damping.
    EXPECT_EQ(m->jnt_type[i], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_bodyid[i], b);
    EXPECT_EQ(m->jnt_limited[i], 0);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m->jnt_pos[3 * i + k], 0.0);
    EXPECT_EQ(m->jnt_axis[3 * i + 0], 0.0);
    EXPECT_EQ(m->jnt_axis[3 * i + 1], 0.0);
    EXPECT_EQ(m->jnt_axis[3 * i + 2], 1.0);
    EXPECT_EQ(m->jnt_stiffness[i], 0.0);
    EXPECT_EQ(m->qpos0[i], 0.0);
    EXPECT_EQ(m->dof_damping[i], l.damping);
    EXPECT_EQ(m->dof_armature[i], 0.0);
    EXPECT_EQ(m->dof_frictionloss[i], 0.0);
  }
  // Geoms are visual only: one box per link, no collisions.
  ASSERT_EQ(m->ngeom, n);
  for (int g = 0; g < n; ++g) {
    EXPECT_EQ(m->geom_contype[g], 0);
    EXPECT_EQ(m->geom_conaffinity[g], 0);
    EXPECT_EQ(m->geom_size[3 * g + 0], 0.5 * arm.links[g].length);
  }
}

TEST(Mjcf, CompiledModelIsTheArm) {
  expect_model_is_arm(default_arm(), 1e-3, mjINT_EULER, "Euler");
  expect_model_is_arm(odd_arm(), 1.0 / 3000.0, mjINT_RK4, "RK4");
  Arm one;
  one.name = "one";
  one.links = {{0.4, 0.02, 0.03, 0.7, 0.2}};
  expect_model_is_arm(one, 2e-4, mjINT_IMPLICIT, "implicit");
}

TEST(Mjcf, NumbersHave17SignificantDigits) {
  EXPECT_EQ(format_exact(0.1), "0.10000000000000001");
  EXPECT_EQ(format_exact(1e-3), "0.001");
  EXPECT_EQ(format_exact(-9.81), "-9.8100000000000005");
  EXPECT_EQ(format_exact(0.0), "0");
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Mjcf, CommittedModelsAreGeneratorOutput) {
  for (const char* name : {"arm3", "arm2"}) {
    const std::string dir = std::string(CROSSDYN_SOURCE_DIR) + "/models/";
    const Arm arm = load_arm_file(dir + name + ".yaml");
    EXPECT_EQ(read_file(dir + name + ".xml"), make_mjcf(arm))
        << "models/" << name << ".xml is out of date with adapters/mujoco/mjcf.cpp; regenerate it with\n"
        << "  ./build/crossdyn export --model models/" << name << ".yaml --format mjcf > models/" << name
        << ".xml";
  }
}

}  // namespace
}  // namespace crossdyn::mujoco
