// Recursive Newton–Euler inverse dynamics of the planar arm: an independent
// formulation (link velocities and forces, no mass matrix) that the
// Lagrangian model is tested against. World frame, 2-D vectors in x-y,
// moments about +z.
#pragma once

#include <Eigen/Core>

#include "crossdyn/arm.hpp"
#include "crossdyn/engine.hpp"

namespace crossdyn::analytic {

// tau = joint torques [N·m] that produce qdd at (q, qd), damping included.
Eigen::VectorXd newton_euler_inverse(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd);

// Forward dynamics from Newton–Euler alone: M column by column from unit
// accelerations without velocity or gravity, bias from qdd = 0, then LDLT
// (n + 1 inverse-dynamics calls) [rad/s²].
Eigen::VectorXd newton_euler_forward(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& tau);

// Energy from the link velocities, as the contract defines it:
// T = Σ ½ m_i |v_ci|² + ½ Izz_i φ̇_i², U = −Σ m_i g·p_ci [J].
Energy link_energy(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

}  // namespace crossdyn::analytic
