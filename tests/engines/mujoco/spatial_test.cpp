// The mujoco plugin on spatial arms (joint axes other than +z), against
// references that share no code with MuJoCo:
//  - the contract's cross-checked torque on models/arm3d.yaml;
//  - inverse and forward dynamics, mass matrix, bias and energy against the
//    analytic world-frame recursive Newton–Euler (src/analytic/newton_euler)
//    and the analytic Lagrangian, on arm3d, arm4_oblique and a damped arm3d;
//  - the tip p_{N+1} and its 6 x N Jacobian against the contract's frame
//    formula (Eigen::AngleAxis), finite differences of the tip, the
//    Lagrangian's forward kinematics, and for the planar arm the handout's
//    closed form;
//  - RK4 at dt 1e-4 against an RKF78 reference over Newton–Euler, and Euler
//    against analytic:euler and against semi-implicit Euler over
//    Newton–Euler forward dynamics;
//  - a swapped width/height (Iyy <-> Izz) on one link, which the dynamics
//    checks catch on arm3d and cannot see on arm3 (width = height there).
//
// Every test prints the figure it measured ("measured: ...").
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cstdio>
#include <functional>
#include <memory>
#include <random>
#include <utility>

#include "analytic/integrators.hpp"
#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"
#include "mujoco_test_support.hpp"

namespace crossdyn {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

using crossdyn::testing::make_engine;

Arm model(const std::string& name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}

Arm damped_arm3d() {
  Arm arm = model("arm3d");
  arm.name = "arm3d-damped";
  arm.links[0].damping = 0.4;
  arm.links[1].damping = 0.0;
  arm.links[2].damping = 0.7;
  return arm;
}

Vector random_vector(std::mt19937_64& rng, int n, double scale) {
  std::uniform_real_distribution<double> u(-scale, scale);
  Vector v(n);
  for (int i = 0; i < n; ++i) v[i] = u(rng);
  return v;
}

double max_abs(const Matrix& m) { return m.cwiseAbs().maxCoeff(); }
// As the conformance suite measures: the largest entry error over the
// largest reference entry (at least 1, so zeros do not divide).
double relative(const Matrix& got, const Matrix& want) {
  return max_abs(got - want) / std::max(1.0, max_abs(want));
}

// ---------------------------------------------------------------------------
// The contract's torque.

TEST(MujocoSpatial, ReproducesTheContractTorqueOnArm3d) {
  auto engine = make_engine("mujoco", model("arm3d"));
  const Vector q = Eigen::Vector3d(0.1, 0.2, 0.3), qd = Eigen::Vector3d(0.5, -0.7, 0.9),
               qdd = Eigen::Vector3d(1.0, 2.0, 3.0);
  const Vector tau = engine->inverse_dynamics(q, qd, qdd);
  const double want[3] = {8.447160151150133, 19.626820806346117, 0.0012020188654464081};
  // 1e-13 N·m: the contract's two sources agree to 1e-14 on these ~20 N·m
  // torques, and one mj_inverse pass is good to a few ulps of them.
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(tau[i], want[i], 1e-13) << "tau" << i + 1;
  std::printf("measured: arm3d contract torque, mujoco - contract = %.2g, %.2g, %.2g N·m\n", tau[0] - want[0],
              tau[1] - want[1], tau[2] - want[2]);
}

// ---------------------------------------------------------------------------
// Dynamics against the analytic models.

// One analytic model of the arm, as the checks below need it.
struct Reference {
  std::string name;
  std::function<Vector(const Vector&, const Vector&, const Vector&)> inverse;  // damping included [N·m]
  std::function<Matrix(const Vector&)> mass;                                   // [kg·m²]
  std::function<Vector(const Vector&, const Vector&)> bias;                    // C qd + G [N·m]
  std::function<Energy(const Vector&, const Vector&)> energy;                  // [J]
};

// The world-frame recursive Newton–Euler (link velocities and forces).
Reference newton_euler(const Arm& arm) {
  auto ne = std::make_shared<analytic::NewtonEulerT<double>>(arm);
  Vector damping(arm.dof());
  for (int i = 0; i < arm.dof(); ++i) damping[i] = arm.links[i].damping;
  return {"Newton-Euler",
          [ne](const Vector& q, const Vector& qd, const Vector& qdd) { return ne->inverse(q, qd, qdd); },
          [ne](const Vector& q) { return ne->mass_matrix(q); },
          [ne, damping](const Vector& q, const Vector& qd) {
            return Vector(ne->bias_and_damping(q, qd) - damping.cwiseProduct(qd));
          },
          [arm](const Vector& q, const Vector& qd) { return analytic::link_energy(arm, q, qd); }};
}

// The Lagrangian (Jacobians, Christoffel symbols).
Reference lagrangian(const Arm& arm) {
  auto l = std::make_shared<analytic::Lagrangian>(arm);
  return {
      "Lagrangian",
      [l](const Vector& q, const Vector& qd, const Vector& qdd) { return l->inverse_dynamics(q, qd, qdd); },
      [l](const Vector& q) { return l->mass_matrix(q); },
      [l](const Vector& q, const Vector& qd) { return l->bias(q, qd); },
      [l](const Vector& q, const Vector& qd) { return l->energy(q, qd); }};
}

struct DynamicsResiduals {  // worst relative error over the states
  double inverse = 0, mass = 0, bias = 0, energy = 0;
  double forward = 0;         // qdd from the engine's forward dynamics
  double forward_torque = 0;  // the reference's tau for that qdd (backward error)
  double condition = 0;       // largest cond(M) over the states, for the record
};

// `engine` runs the arm it was built from; `truth` is the model of the arm
// the answers should belong to (the same arm, unless a test built the engine
// wrong on purpose).
DynamicsResiduals dynamics_residuals(Engine& engine, const Reference& truth, int states = 200) {
  const int n = engine.dof();
  std::mt19937_64 rng(11);
  DynamicsResiduals r;
  for (int k = 0; k < states; ++k) {
    // Angles anywhere, rates up to 3 rad/s, accelerations up to 10 rad/s².
    const Vector q = random_vector(rng, n, 3.14), qd = random_vector(rng, n, 3.0),
                 qdd = random_vector(rng, n, 10.0);
    const Vector tau = truth.inverse(q, qd, qdd);
    r.inverse = std::max(r.inverse, relative(engine.inverse_dynamics(q, qd, qdd), tau));
    const Vector forward = engine.forward_dynamics(q, qd, tau);
    r.forward = std::max(r.forward, relative(forward, qdd));
    r.forward_torque = std::max(r.forward_torque, relative(truth.inverse(q, qd, forward), tau));
    const Matrix M = truth.mass(q);
    const Eigen::SelfAdjointEigenSolver<Matrix> eig(M);
    r.condition = std::max(r.condition, eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff());
    r.mass = std::max(r.mass, relative(engine.mass_matrix(q), M));
    r.bias = std::max(r.bias, relative(engine.bias(q, qd), truth.bias(q, qd)));
    engine.set_state(q, qd);
    const Energy e = engine.energy(), want = truth.energy(q, qd);
    r.energy = std::max(r.energy, relative(Eigen::Vector2d(e.kinetic, e.potential),
                                           Eigen::Vector2d(want.kinetic, want.potential)));
  }
  return r;
}

// 1e-12 relative (the bar) for inverse dynamics, mass matrix, bias,
// energy and the torque residual of forward dynamics. Measured worst over
// these arms and variants (printed below), against Newton–Euler / the
// Lagrangian: inverse 4.0e-15 / 4.7e-15, mass 2.0e-15 / 1.8e-15, bias
// 5.8e-15 / 6.0e-15, energy 1.5e-15 / 1.6e-15, torque residual 7.3e-15 /
// 5.7e-15: round-off of terms up to ~100 N·m and kg·m²; bound ~100x.
constexpr double kDynamicsTol = 1e-12;
// qdd itself: forward dynamics solves with M, so round-off grows by cond(M).
// On arm3d cond(M) reaches 1.9e4 (the last link rolls about its own length,
// Ixx = 4.3e-4 kg·m²), eps cond(M) = 4e-12; measured 1.5e-12 / 1.6e-12
// (3.2e-14 on arm4_oblique, cond 9.6e2). Bound ~100x.
constexpr double kForwardTol = 1e-10;

bool passes(const DynamicsResiduals& r) {
  return r.inverse < kDynamicsTol && r.mass < kDynamicsTol && r.bias < kDynamicsTol &&
         r.energy < kDynamicsTol && r.forward_torque < kDynamicsTol && r.forward < kForwardTol;
}

void print(const std::string& what, const DynamicsResiduals& r) {
  std::printf(
      "measured: %s, worst relative: inverse %.2g, mass %.2g, bias %.2g, energy %.2g, forward qdd %.2g "
      "(torque residual %.2g; cond(M) up to %.2g)\n",
      what.c_str(), r.inverse, r.mass, r.bias, r.energy, r.forward, r.forward_torque, r.condition);
}

class MujocoSpatialDynamics : public ::testing::TestWithParam<std::string> {};

TEST_P(MujocoSpatialDynamics, MatchesTheAnalyticModels) {
  for (const Arm& arm : {model("arm3d"), model("arm4_oblique"), damped_arm3d()}) {
    auto engine = make_engine(GetParam(), arm);
    for (const Reference& reference : {newton_euler(arm), lagrangian(arm)}) {
      SCOPED_TRACE(arm.name + " vs " + reference.name);
      const DynamicsResiduals r = dynamics_residuals(*engine, reference);
      EXPECT_LT(r.inverse, kDynamicsTol);
      EXPECT_LT(r.mass, kDynamicsTol);
      EXPECT_LT(r.bias, kDynamicsTol);
      EXPECT_LT(r.energy, kDynamicsTol);
      EXPECT_LT(r.forward_torque, kDynamicsTol);
      EXPECT_LT(r.forward, kForwardTol);
      print(GetParam() + " " + arm.name + " vs " + reference.name, r);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Variants, MujocoSpatialDynamics,
                         ::testing::Values("mujoco:euler", "mujoco:rk4", "mujoco:implicit"),
                         [](const auto& p) { return p.param.substr(p.param.find(':') + 1); });

// A swapped width and height on one link swaps its Iyy and Izz in the MJCF
// inertia. On arm3d (width != height on every link, joints about y, z and
// x) every such swap is caught by orders of magnitude; on arm3 (width =
// height = 0.05 m on every link) it changes no number at all, so the same
// checks pass: the planar default arm cannot see this mistake.
TEST(MujocoSpatial, SwappedWidthHeightFailsOnArm3dButNotOnArm3) {
  for (const char* name : {"arm3", "arm3d"}) {
    const Arm truth = model(name);
    for (int j = 0; j < truth.dof(); ++j) {
      Arm wrong = truth;
      std::swap(wrong.links[j].width, wrong.links[j].height);  // Iyy <-> Izz of link j+1
      auto engine = make_engine("mujoco", wrong);
      for (const Reference& reference : {newton_euler(truth), lagrangian(truth)}) {
        const DynamicsResiduals r = dynamics_residuals(*engine, reference, 50);
        print(std::string(name) + " with link " + std::to_string(j + 1) + " width <-> height vs " +
                  reference.name,
              r);
        if (std::string(name) == "arm3") {
          EXPECT_TRUE(passes(r)) << "link " << j + 1 << " vs " << reference.name;
        } else {
          EXPECT_FALSE(passes(r)) << "link " << j + 1 << " vs " << reference.name;
          // By far: the inverse dynamics alone is off by over 1e3 times its bound.
          EXPECT_GT(r.inverse, 1e3 * kDynamicsTol) << "link " << j + 1 << " vs " << reference.name;
        }
      }
    }
  }
}

// ---------------------------------------------------------------------------
// Tip position and Jacobian.

struct Kinematics {
  Eigen::Vector3d tip;
  Matrix jacobian;  // 6 x N, linear rows first
};

// The contract's frames, composed with Eigen::AngleAxis: R_0 = I,
// R_i = R_{i-1} Rot(k_i, q_i), p_1 = 0, p_{i+1} = p_i + R_i (a_i, 0, 0),
// z_i = R_i k_i; column j of J is (z_j x (p_{N+1} - p_j), z_j).
Kinematics contract_kinematics(const Arm& arm, const Vector& q) {
  const int n = arm.dof();
  std::vector<Eigen::Vector3d> p(n + 1), z(n);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  p[0].setZero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d k(arm.links[i].axis[0], arm.links[i].axis[1], arm.links[i].axis[2]);
    R = R * Eigen::AngleAxisd(q[i], k).toRotationMatrix();
    z[i] = R * k;
    p[i + 1] = p[i] + R * Eigen::Vector3d(arm.links[i].length, 0.0, 0.0);
  }
  Kinematics out{p[n], Matrix(6, n)};
  for (int j = 0; j < n; ++j) {
    out.jacobian.col(j).head<3>() = z[j].cross(p[n] - p[j]);
    out.jacobian.col(j).tail<3>() = z[j];
  }
  return out;
}

// d tip / d q_j by the 5-point central difference: truncation h⁴/30 |p⁽⁵⁾|
// (~1e-13 m/rad at h = 1e-3 on these ~2 m arms), round-off
// ~18 eps |p| / (12 h) (~1e-12).
Matrix finite_difference_linear_jacobian(Engine& engine, const Vector& q, double h = 1e-3) {
  Matrix J(3, q.size());
  for (int j = 0; j < q.size(); ++j) {
    auto at = [&](double s) {
      Vector x = q;
      x[j] += s * h;
      return engine.tip_position(x);
    };
    J.col(j) = (at(-2) - 8.0 * at(-1) + 8.0 * at(1) - at(2)) / (12.0 * h);
  }
  return J;
}

TEST(MujocoSpatial, TipPositionAndJacobian) {
  // Bounds. Position and Jacobian against the frame formula: round-off of a
  // few products of rotations on a 2.4 m arm; measured worst 1.1e-15 m and
  // 1.8e-15 (printed below), bound ~100x. Finite differences: their own
  // round-off and truncation, measured 7.4e-13 m/rad, bound ~100x.
  constexpr double kTipTol = 1e-13, kJacobianTol = 1e-13, kFiniteDifferenceTol = 1e-10;
  for (const char* name : {"arm3", "arm3d", "arm4_oblique"}) {
    SCOPED_TRACE(name);
    const Arm arm = model(name);
    auto engine = make_engine("mujoco", arm);
    const Capabilities caps = engine->capabilities();
    EXPECT_EQ(caps.tip_position.support, Support::native);
    EXPECT_EQ(caps.tip_jacobian.support, Support::native);
    const analytic::Lagrangian lagrangian(arm);
    std::mt19937_64 rng(5);
    double worst_tip = 0, worst_jac = 0, worst_fd = 0, worst_planar = 0, worst_lagrangian = 0;
    for (int k = 0; k < 200; ++k) {
      const Vector q = random_vector(rng, arm.dof(), 3.14);
      const Kinematics want = contract_kinematics(arm, q);
      const Eigen::Vector3d tip = engine->tip_position(q);
      const Matrix J = engine->tip_jacobian(q);
      worst_tip = std::max(worst_tip, max_abs(tip - want.tip));
      worst_jac = std::max(worst_jac, max_abs(J - want.jacobian));
      worst_fd = std::max(worst_fd, max_abs(J.topRows(3) - finite_difference_linear_jacobian(*engine, q)));
      worst_lagrangian = std::max({worst_lagrangian, max_abs(tip - lagrangian.tip_position(q)),
                                   max_abs(J - lagrangian.tip_jacobian(q))});
      if (arm.is_planar()) {
        // The handout's end effector: x = Σ a_i cos φ_i, y = Σ a_i sin φ_i,
        // φ_i = q_1 + ... + q_i; Jacobian rows (-Σ_{i≥j} a_i sin φ_i,
        // Σ_{i≥j} a_i cos φ_i, 0, 0, 0, 1).
        Eigen::Vector3d closed = Eigen::Vector3d::Zero();
        Matrix Jc = Matrix::Zero(6, arm.dof());
        double phi = 0.0;
        for (int i = 0; i < arm.dof(); ++i) {
          phi += q[i];
          const double a = arm.links[i].length;
          closed += Eigen::Vector3d(a * std::cos(phi), a * std::sin(phi), 0.0);
          for (int j = 0; j <= i; ++j) {
            Jc(0, j) -= a * std::sin(phi);
            Jc(1, j) += a * std::cos(phi);
          }
        }
        Jc.row(5).setOnes();
        worst_planar = std::max({worst_planar, max_abs(tip - closed), max_abs(J - Jc)});
      }
    }
    // Queries leave the state alone.
    EXPECT_EQ(engine->q(), Vector::Zero(arm.dof()));
    EXPECT_LT(worst_tip, kTipTol);
    EXPECT_LT(worst_jac, kJacobianTol);
    EXPECT_LT(worst_fd, kFiniteDifferenceTol);
    EXPECT_LT(worst_lagrangian, kJacobianTol);
    if (arm.is_planar()) {
      EXPECT_LT(worst_planar, kJacobianTol);
    }
    std::printf(
        "measured: %s tip vs contract frames %.2g m, Jacobian vs frames %.2g, linear rows vs finite "
        "differences %.2g m/rad, planar closed form %.2g, Lagrangian's tip and Jacobian %.2g\n",
        name, worst_tip, worst_jac, worst_fd, worst_planar, worst_lagrangian);
  }
}

TEST(MujocoSpatial, TipAtZeroIsTheStretchedArm) {
  // q = 0: every link along +x, the tip at (Σ a_i, 0, 0), every joint axis
  // reads in the world as in its link frame.
  const Arm arm = model("arm4_oblique");
  auto engine = make_engine("mujoco", arm);
  const Vector zero = Vector::Zero(arm.dof());
  double reach = 0.0;
  for (const Link& l : arm.links) reach += l.length;
  EXPECT_LT((engine->tip_position(zero) - Eigen::Vector3d(reach, 0.0, 0.0)).norm(), 1e-15);
  const Matrix J = engine->tip_jacobian(zero);
  for (int j = 0; j < arm.dof(); ++j)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(J(3 + k, j), arm.links[j].axis[k]) << "column " << j;
}

// ---------------------------------------------------------------------------
// Stepping.

// qdd from Newton–Euler alone, torque held.
analytic::Acceleration newton_euler_acceleration(const Arm& arm, const Vector& tau) {
  return [arm, tau](const Vector& q, const Vector& qd) {
    return analytic::newton_euler_forward(arm, q, qd, tau);
  };
}

Vector initial(int n, double first, double last) { return Vector::LinSpaced(n, first, last); }

TEST(MujocoSpatial, Rk4FollowsTheReference) {
  // Free swing under gravity from a state that moves every joint, 1 s at
  // dt 1e-4. Reference: RKF78 over Newton–Euler forward dynamics, tolerance
  // 1e-14 per step, sampled every 10 ms. Its own error is estimated against
  // a second, independent fine solution, RK4 at dt/10 = 1e-5 over the same
  // Newton–Euler (truncation 1e4 times below RK4 at dt). Bound 1e-10 rad
  // (the bar). Measured (printed below): 6.0e-14 rad on arm3d,
  // 1.5e-13 on arm4_oblique, the size of the two references' own
  // disagreement (6.5e-14, 5.8e-14): round-off carried along the motion;
  // RK4's truncation at dt 1e-4 is below it (engine-notes.md saw 2e-13 while
  // planning).
  const double dt = 1e-4, sample = 1e-2, duration = 1.0;
  for (const char* name : {"arm3d", "arm4_oblique"}) {
    SCOPED_TRACE(name);
    const Arm arm = model(name);
    const int n = arm.dof();
    const Vector tau = Vector::Zero(n);
    const auto f = newton_euler_acceleration(arm, tau);
    auto engine = make_engine("mujoco:rk4", arm, dt);
    Vector q = initial(n, 0.3, -0.5), qd = initial(n, 0.8, -1.2);
    Vector q_fine = q, qd_fine = qd;
    engine->set_state(q, qd);
    double worst = 0.0, reference_error = 0.0;
    const int samples = static_cast<int>(std::lround(duration / sample));
    const int steps_per_sample = static_cast<int>(std::lround(sample / dt));
    for (int s = 0; s < samples; ++s) {
      for (int k = 0; k < steps_per_sample; ++k) engine->step(tau);
      analytic::adaptive_rkf78(f, q, qd, sample, 1e-14, 1e-14);
      for (int k = 0; k < 10 * steps_per_sample; ++k) analytic::rk4_step(f, q_fine, qd_fine, dt / 10);
      worst = std::max(worst, max_abs(engine->q() - q));
      reference_error = std::max(reference_error, max_abs(q_fine - q));
    }
    EXPECT_LT(worst, 1e-10);
    EXPECT_LT(reference_error, 1e-11);  // the reference is fine enough to judge 1e-10
    std::printf(
        "measured: %s mujoco:rk4 dt 1e-4 vs RKF78(1e-14) over 1 s: %.2g rad (RKF78 vs RK4 at dt 1e-5: "
        "%.2g rad)\n",
        name, worst, reference_error);
  }
}

TEST(MujocoSpatial, EulerIsSemiImplicitEulerOverNewtonEuler) {
  // Undamped: MuJoCo's Euler is qd += h qdd(q, qd); q += h qd. The same
  // scheme over Newton–Euler forward dynamics differs only by round-off,
  // which grows step by step: each qdd carries ~eps cond(M) (~1e-12
  // relative on arm3d, see kForwardTol). Measured (printed below) over 1000
  // steps of 1 ms with a torque on every joint: 2.5e-12 rad in q,
  // 1.0e-11 rad/s in qd.
  const double h = 1e-3;
  const Arm arm = model("arm3d");
  const Vector tau = Eigen::Vector3d(1.0, -2.0, 0.5);
  const auto f = newton_euler_acceleration(arm, tau);
  auto engine = make_engine("mujoco:euler", arm, h);
  Vector q = initial(3, 0.3, -0.5), qd = initial(3, 0.8, -1.2);
  engine->set_state(q, qd);
  double worst_q = 0.0, worst_qd = 0.0;
  for (int k = 0; k < 1000; ++k) {
    engine->step(tau);
    analytic::semi_implicit_euler_step(f, q, qd, h);
    worst_q = std::max(worst_q, max_abs(engine->q() - q));
    worst_qd = std::max(worst_qd, max_abs(engine->qd() - qd));
  }
  // Round-off: ~100x the measured worst. (A different scheme, explicit
  // Euler, would be ~1e-4 rad away after 1 s.)
  EXPECT_LT(worst_q, 3e-10);
  EXPECT_LT(worst_qd, 1e-9);
  std::printf(
      "measured: arm3d mujoco:euler vs semi-implicit Euler over Newton-Euler, 1000 steps of 1 ms: "
      "q %.2g rad, qd %.2g rad/s\n",
      worst_q, worst_qd);
}

TEST(MujocoSpatial, EulerIsAnalyticEuler) {
  // mujoco:euler against analytic:euler (the Lagrangian, semi-implicit
  // Euler), same dt and torque, on arm3d: the same scheme over the same
  // model, so they differ by round-off carried along the motion (each qdd
  // carries ~eps cond(M), see kForwardTol). Measured (printed below) over
  // 1000 steps of 1 ms: 2.6e-12 rad in q, 1.1e-11 rad/s in qd.
  const double h = 1e-3;
  const Arm arm = model("arm3d");
  const Vector tau = Eigen::Vector3d(1.0, -2.0, 0.5);
  auto mujoco = make_engine("mujoco:euler", arm, h);
  auto analytic = make_engine("analytic:euler", arm, h);
  ASSERT_EQ(mujoco->info().matched_integrator, "euler");
  const Vector q0 = initial(3, 0.3, -0.5), qd0 = initial(3, 0.8, -1.2);
  mujoco->set_state(q0, qd0);
  analytic->set_state(q0, qd0);
  double worst_q = 0.0, worst_qd = 0.0;
  for (int k = 0; k < 1000; ++k) {
    mujoco->step(tau);
    analytic->step(tau);
    worst_q = std::max(worst_q, max_abs(mujoco->q() - analytic->q()));
    worst_qd = std::max(worst_qd, max_abs(mujoco->qd() - analytic->qd()));
  }
  // Round-off: ~100x the measured worst.
  EXPECT_LT(worst_q, 3e-10);
  EXPECT_LT(worst_qd, 1e-9);
  std::printf(
      "measured: arm3d mujoco:euler vs analytic:euler, 1000 steps of 1 ms: q %.2g rad, qd %.2g rad/s\n",
      worst_q, worst_qd);
}

// ---------------------------------------------------------------------------
// What the engine says about itself.

TEST(MujocoSpatial, InfoSaysTrueThingsAboutASpatialArm) {
  auto spatial = make_engine("mujoco", model("arm3d"));
  auto planar = make_engine("mujoco", model("arm3"));
  const EngineInfo s = spatial->info(), p = planar->info();
  EXPECT_EQ(s.version_source, "library");
  auto note = [](const EngineInfo& i, const std::string& setting) {
    for (const Setting& x : i.settings)
      if (x.name == setting) return x.note;
    ADD_FAILURE() << "no setting " << setting;
    return std::string();
  };
  EXPECT_NE(note(p, "gravity").find("x-y plane"), std::string::npos);
  EXPECT_EQ(note(s, "gravity").find("x-y plane"), std::string::npos) << note(s, "gravity");
  for (const Setting& x : s.settings)
    EXPECT_EQ(x.note.find("plane"), std::string::npos) << x.name << ": " << x.note;
}

}  // namespace
}  // namespace crossdyn
