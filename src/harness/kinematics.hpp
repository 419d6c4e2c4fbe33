// The arm's geometry as the harness needs it: the tip (end effector), its
// geometric Jacobian and the angular momentum about the base axis z_1, all
// from the analytic model (docs/metrics.md). Frames and signs follow
// docs/conventions.md, "Spatial arms": world frame, the tip is p_{N+1}, the
// Jacobian is 6 x N with linear rows first.
// The analytic model covers planar and spatial arms.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "analytic/lagrangian.hpp"
#include "harness/trajectory.hpp"

namespace crossdyn::harness {

// Tip position p_{N+1}(q) [m], world frame.
Eigen::Vector3d tip_position(const analytic::Lagrangian& model, const Eigen::VectorXd& q);

// Geometric Jacobian of the tip, 6 x N, world frame: column j is
// (z_j × (p_{N+1} − p_j), z_j); linear rows [m/rad], then angular rows [1].
Eigen::MatrixXd tip_jacobian(const analytic::Lagrangian& model, const Eigen::VectorXd& q);

// The component about the base axis z_1 (fixed in the world) of the arm's
// angular momentum about the base joint [kg·m²/s]: Σ m_i (c_i × v_ci)·z_1 +
// (I_i ω_i)·z_1. Conserved without gravity, torque and damping.
double angular_momentum(const analytic::Lagrangian& model, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& qd);

// Per sample: |tip(q_run) − tip(q_ref)| [m], both through the analytic
// forward kinematics of `model`.
std::vector<double> tip_distances(const analytic::Lagrangian& model, const Trajectory& run,
                                  const Trajectory& ref);

}  // namespace crossdyn::harness
