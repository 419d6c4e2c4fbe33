// The generated MJCF compiles to exactly the Arm: masses, inertias, frames,
// joint axes, the tip site and options, bit for bit, planar and spatial; the
// committed models/*.xml are current.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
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

Arm model_file(const std::string& name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}

// What MuJoCo 2.2's compiler makes of a joint axis (mjuu_normvec).
std::array<double, 3> renormalised(const std::array<double, 3>& k) {
  const double norm = std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]);
  return {k[0] / norm, k[1] / norm, k[2] / norm};
}

double ulp(double x) { return std::nextafter(std::abs(x), 2.0) - std::abs(x); }

void expect_model_is_arm(const Arm& arm, double dt, mjtIntegrator integrator, const char* integrator_name,
                         bool tip_site = false) {
  SCOPED_TRACE(arm.name + (tip_site ? " with tip site" : ""));
  ModelPtr m = load_mjcf(make_mjcf(arm, {dt, integrator_name, tip_site}));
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
    // Hinge about k_i (body frame) at the body origin; nothing but the
    // model's damping. MuJoCo's compiler divides the axis by its norm again
    // (k / sqrt(k·k) in double, exactly: checked bit for bit), which may move
    // a component of a unit vector by 1 ulp (never more).
    EXPECT_EQ(m->jnt_type[i], mjJNT_HINGE);
    EXPECT_EQ(m->jnt_bodyid[i], b);
    EXPECT_EQ(m->jnt_limited[i], 0);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(m->jnt_pos[3 * i + k], 0.0);
    const std::array<double, 3> axis = renormalised(l.axis);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(m->jnt_axis[3 * i + k], axis[k]) << "axis component " << k;
      EXPECT_LE(std::abs(axis[k] - l.axis[k]), ulp(l.axis[k])) << "axis component " << k;
    }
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
  // The tip site, only when asked for: (a_N, 0, 0) in the last body.
  ASSERT_EQ(m->nsite, tip_site ? 1 : 0);
  if (tip_site) {
    EXPECT_EQ(mj_name2id(m.get(), mjOBJ_SITE, kTipSite), 0);
    EXPECT_EQ(m->site_bodyid[0], n);
    EXPECT_EQ(m->site_pos[0], arm.links.back().length);
    EXPECT_EQ(m->site_pos[1], 0.0);
    EXPECT_EQ(m->site_pos[2], 0.0);
    EXPECT_EQ(m->site_quat[0], 1.0);
    for (int k = 1; k < 4; ++k) EXPECT_EQ(m->site_quat[k], 0.0);
  }
}

TEST(Mjcf, CompiledModelIsTheArm) {
  expect_model_is_arm(default_arm(), 1e-3, mjINT_EULER, "Euler");
  expect_model_is_arm(odd_arm(), 1.0 / 3000.0, mjINT_RK4, "RK4");
  Arm one;
  one.name = "one";
  one.links = {{0.4, 0.02, 0.03, 0.7, 0.2}};
  expect_model_is_arm(one, 2e-4, mjINT_IMPLICIT, "implicit");
  expect_model_is_arm(default_arm(), 1e-4, mjINT_RK4, "RK4", true);  // as the engine compiles it
}

TEST(Mjcf, CompiledSpatialModelIsTheArm) {
  // Joint axes named (arm3d: y, z, x) and oblique unit vectors
  // (arm4_oblique), width != height on every link, so all three principal
  // moments and every axis component are checked.
  for (const char* name : {"arm3d", "arm4_oblique"}) {
    const Arm arm = model_file(name);
    expect_model_is_arm(arm, 1e-3, mjINT_EULER, "Euler");
    expect_model_is_arm(arm, 1e-4, mjINT_RK4, "RK4", true);
    // The committed models' axes survive MuJoCo's normalisation bit for bit:
    // MuJoCo and the analytic model turn about the very same doubles.
    for (const Link& l : arm.links) EXPECT_EQ(renormalised(l.axis), l.axis) << name;
  }
  // Axes that are not short decimals on the odd arm.
  Arm odd = odd_arm();
  const double axes[5][3] = {
      {0.6, 0.0, 0.8}, {0.0, -1.0, 0.0}, {1.0, 2.0, 2.0}, {-0.3, 0.4, -1.2}, {1, 1, 1}};
  for (int i = 0; i < 5; ++i) {
    const double norm =
        std::sqrt(axes[i][0] * axes[i][0] + axes[i][1] * axes[i][1] + axes[i][2] * axes[i][2]);
    for (int k = 0; k < 3; ++k) odd.links[i].axis[k] = axes[i][k] / norm;  // as the loader scales them
  }
  expect_model_is_arm(odd, 1.0 / 3000.0, mjINT_IMPLICIT, "implicit", true);
  // Measured: here MuJoCo moves some components by 1 ulp (a relative change
  // of ~1e-16 in an axis, far below anything the dynamics checks resolve).
  int moved = 0;
  for (const Link& l : odd.links)
    for (int k = 0; k < 3; ++k) moved += renormalised(l.axis)[k] != l.axis[k];
  std::printf("measured: MuJoCo's axis normalisation moved %d of 15 odd-arm axis components by 1 ulp\n",
              moved);
}

TEST(Mjcf, HeaderCommentSaysPlanarOnlyForPlanarArms) {
  const std::string planar = make_mjcf(default_arm()), spatial = make_mjcf(model_file("arm3d"));
  EXPECT_NE(planar.find("The arm moves in the world x-y plane"), std::string::npos);
  EXPECT_EQ(spatial.find("x-y plane"), std::string::npos) << spatial;
  EXPECT_NE(spatial.find("A spatial arm"), std::string::npos) << spatial;
  // Every axis is listed in the comment and given to its joint.
  for (const char* text : {"joint1: 0 1 0", "joint2: 0 0 1", "joint3: 1 0 0",
                           "name=\"joint1\" type=\"hinge\" pos=\"0 0 0\" axis=\"0 1 0\"",
                           "name=\"joint3\" type=\"hinge\" pos=\"0 0 0\" axis=\"1 0 0\""})
    EXPECT_NE(spatial.find(text), std::string::npos) << text;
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
  for (const char* name : {"arm3", "arm2", "arm3d", "arm4_oblique"}) {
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
