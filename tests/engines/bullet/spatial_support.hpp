// Independent references for the Bullet adapters on spatial arms: the
// contract's kinematics written out with Eigen::AngleAxisd, finite
// differences of an engine's tip, random spatial arms, and the bias from the
// analytic recursive Newton–Euler (src/analytic/newton_euler.hpp).
// Conventions and units as in include/crossdyn/arm.hpp.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <string>

#include "analytic/newton_euler.hpp"
#include "bullet_test_support.hpp"
#include "model/model_file.hpp"

namespace crossdyn::testing {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using Vec3 = Eigen::Vector3d;

inline Arm model_arm(const std::string& stem) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + stem + ".yaml");
}

// The contract's frames at q: joint positions p_1..p_N, world axes z_i and
// the tip p_{N+1} (contract.md, "Spatial arms").
struct ContractFrames {
  std::vector<Vec3> joint, axis;
  Vec3 tip;
};

inline ContractFrames contract_frames(const Arm& arm, const Vector& q) {
  ContractFrames f;
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  // R_0
  Vec3 p = Vec3::Zero();                            // p_1
  for (int i = 0; i < arm.dof(); ++i) {
    const Link& l = arm.links[i];
    const Vec3 k(l.axis[0], l.axis[1], l.axis[2]);
    R = R * Eigen::AngleAxisd(q[i], k).toRotationMatrix();
    f.joint.push_back(p);
    f.axis.push_back(R * k);
    p += R * Vec3(l.length, 0, 0);
  }
  f.tip = p;
  return f;
}

// Column j = (z_j x (p_{N+1} - p_j), z_j), linear rows first.
inline Matrix contract_jacobian(const Arm& arm, const Vector& q) {
  const ContractFrames f = contract_frames(arm, q);
  Matrix J(6, arm.dof());
  for (int j = 0; j < arm.dof(); ++j) {
    J.col(j).head<3>() = f.axis[j].cross(f.tip - f.joint[j]);
    J.col(j).tail<3>() = f.axis[j];
  }
  return J;
}

// d p_tip / d q from the engine's own tip positions: fourth-order central
// differences, step h [rad]. Truncation ~ h^4 |p^(5)| / 30, round-off
// ~ 1.5 eps |p| / h.
inline Matrix tip_jacobian_by_differences(Engine& e, const Vector& q, double h) {
  Matrix J(3, e.dof());
  for (int j = 0; j < e.dof(); ++j) {
    auto at = [&](double s) {
      Vector x = q;
      x[j] += s * h;
      return e.tip_position(x);
    };
    J.col(j) = (at(-2) - 8 * at(-1) + 8 * at(1) - at(2)) / (12 * h);
  }
  return J;
}

// Random spatial arms (named apart from tests/support/random_arm.hpp's
// random_spatial_arm, which draws differently): links 0.2-1.5 m, width and height drawn separately
// (so every inertia component matters), 0.3-5 kg, damping up to 2 N·m·s/rad
// when `damped`; each axis a coordinate axis or a random unit vector;
// gravity anywhere in space up to 12 m/s² per component.
inline Arm random_bullet_spatial_arm(std::mt19937_64& rng, int n, bool damped = false) {
  std::uniform_real_distribution<double> len(0.2, 1.5), thick(0.02, 0.3), mass(0.3, 5.0), damp(0.0, 2.0),
      g(-12.0, 12.0), u(-1.0, 1.0);
  std::uniform_int_distribution<int> kind(0, 3);
  Arm arm;
  arm.name = "random_spatial";
  arm.gravity = {g(rng), g(rng), g(rng)};
  for (int i = 0; i < n; ++i) {
    Link l{len(rng), thick(rng), thick(rng), mass(rng), damped ? damp(rng) : 0.0};
    const int k = kind(rng);
    if (k < 3) {
      l.axis = {0, 0, 0};
      l.axis[k] = 1;
    } else {
      Vec3 v(u(rng), u(rng), u(rng));
      v.normalize();
      l.axis = {v.x(), v.y(), v.z()};
    }
    arm.links.push_back(l);
  }
  return arm;
}

// The contract's bias C qd + G (damping excluded), from Newton–Euler.
inline Vector ne_bias(const Arm& arm, const Vector& q, const Vector& qd) {
  const analytic::NewtonEulerT<double> model(arm);
  Vector b = model.bias_and_damping(q, qd);
  for (int i = 0; i < arm.dof(); ++i) b[i] -= arm.links[i].damping * qd[i];
  return b;
}

// The contract's reference state of arm3d (and the same pattern for longer
// arms): q = (0.1, 0.2, ...), qd = (0.5, -0.7, 0.9, -1.1, ...).
inline Vector reference_q(int n) { return Vector::LinSpaced(n, 0.1, 0.1 * n); }
inline Vector reference_qd(int n) {
  Vector v(n);
  for (int i = 0; i < n; ++i) v[i] = (i % 2 == 0 ? 1 : -1) * (0.5 + 0.2 * i);
  return v;
}

}  // namespace crossdyn::testing
