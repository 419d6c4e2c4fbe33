// Shared pieces of the ODE adapter's spatial tests: engines through the
// registry, the contract's kinematics computed independently of the
// adapter, and fine reference trajectories (the analytic adapter's, and one
// from crossdyn's Newton–Euler alone to check it).
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "analytic/integrators.hpp"
#include "analytic/newton_euler.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"
#include "support/random_arm.hpp"

namespace crossdyn::ode_test {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

inline Arm model(const std::string& name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}

inline std::unique_ptr<Engine> make(const std::string& id, const Arm& arm, double dt = 1e-3,
                                    std::map<std::string, std::string> options = {}) {
  EngineConfig config;
  config.dt = dt;
  config.options = std::move(options);
  return Registry::instance().create(EngineId::parse(id), arm, config);
}

// A random arm (tests/support/random_arm.hpp) with random unit joint axes,
// every component of either sign, and gravity anywhere in space.
inline Arm random_spatial_arm(std::mt19937_64& rng, int n) {
  Arm arm = testing::random_arm(rng, n);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::uniform_real_distribution<double> g(-12.0, 12.0);
  arm.gravity = {g(rng), g(rng), g(rng)};
  for (Link& link : arm.links) {
    Eigen::Vector3d k(normal(rng), normal(rng), normal(rng));
    k.normalize();
    link.axis = {k.x(), k.y(), k.z()};
  }
  return arm;
}

// The contract's frames, written out again with rotation matrices
// (Eigen::AngleAxis), not the adapter's quaternions:
// R_i = R_{i-1} Rot(k_i, q_i), p_{i+1} = p_i + R_i (a_i, 0, 0), z_i = R_i k_i.
struct ContractKinematics {
  std::vector<Eigen::Vector3d> joints;  // p_1 .. p_{N+1} [m]
  std::vector<Eigen::Vector3d> axes;    // z_1 .. z_N

  ContractKinematics(const Arm& arm, const Vector& q) {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    joints.push_back(p);
    for (int i = 0; i < arm.dof(); ++i) {
      const Link& l = arm.links[static_cast<std::size_t>(i)];
      const Eigen::Vector3d k(l.axis[0], l.axis[1], l.axis[2]);
      R = R * Eigen::AngleAxisd(q[i], k).toRotationMatrix();
      axes.push_back(R * k);
      p = p + R * Eigen::Vector3d(l.length, 0.0, 0.0);
      joints.push_back(p);
    }
  }
  Eigen::Vector3d tip() const { return joints.back(); }
  // Column j = (z_j x (p_{N+1} - p_j), z_j), linear rows first.
  Matrix jacobian() const {
    Matrix J(6, static_cast<Eigen::Index>(axes.size()));
    for (std::size_t j = 0; j < axes.size(); ++j) {
      J.col(static_cast<Eigen::Index>(j)).head<3>() = axes[j].cross(tip() - joints[j]);
      J.col(static_cast<Eigen::Index>(j)).tail<3>() = axes[j];
    }
    return J;
  }
};

// The free arm (zero torque) sampled every `every` seconds.
struct Sample {
  Vector q, qd;
};

// The reference: the analytic adapter's default variant (the Lagrangian
// with adaptive RKF78, tolerances 1e-13 per step), one engine step per
// sample.
inline std::vector<Sample> reference_path(const Arm& arm, const Vector& q0, const Vector& qd0, double every,
                                          int samples) {
  auto ref = make("analytic", arm, every);
  ref->set_state(q0, qd0);
  std::vector<Sample> path;
  for (int k = 0; k < samples; ++k) {
    ref->step(Vector::Zero(arm.dof()));
    path.push_back({ref->q(), ref->qd()});
  }
  return path;
}

// An independent one: crossdyn's RKF78 (tolerances 1e-14) over the analytic
// Newton–Euler forward dynamics (analytic/newton_euler.hpp: M from n passes
// plus LDLT), no Lagrangian involved.
inline std::vector<Sample> newton_euler_path(const Arm& arm, const Vector& q0, const Vector& qd0,
                                             double every, int samples) {
  const analytic::NewtonEulerT<double> model(arm);
  const Vector tau = Vector::Zero(arm.dof());
  const analytic::Acceleration f = [&](const Vector& q, const Vector& qd) {
    return model.forward(q, qd, tau);
  };
  std::vector<Sample> path;
  Vector q = q0, qd = qd0;
  for (int k = 0; k < samples; ++k) {
    analytic::adaptive_rkf78(f, q, qd, every, 1e-14, 1e-14);
    path.push_back({q, qd});
  }
  return path;
}

// Least-squares slope of log(err) against log(dt): the observed order.
inline double fitted_order(const std::vector<double>& dts, const std::vector<double>& errs) {
  const double n = static_cast<double>(dts.size());
  double sx = 0.0, sy = 0.0, sxx = 0.0, sxy = 0.0;
  for (std::size_t i = 0; i < dts.size(); ++i) {
    const double x = std::log(dts[i]), y = std::log(errs[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// The initial states of the spatial figures: away from every symmetry, with
// all joints moving so that every inertia component and the gyroscopic
// terms enter.
inline Vector start_q(const Arm& arm) {
  const Vector q = Vector{{0.3, -0.2, 0.1, 0.4}};
  return q.head(arm.dof());
}
inline Vector start_qd(const Arm& arm) {
  const Vector qd = Vector{{1.5, -0.5, 3.0, -2.0}};
  return qd.head(arm.dof());
}

}  // namespace crossdyn::ode_test
