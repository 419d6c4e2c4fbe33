// The arm as a Simbody MultibodySystem, and the queries crossdyn asks of it.
// Compiled as C++17 (Simbody 3.7's headers are not C++20-clean); only files
// in adapters/simbody include this header.
//
// Model (docs/engines.md, "simbody"): one MobilizedBody::Pin per link in a
// chain from Ground. A Pin turns its outboard frame M about the common z of
// its inboard frame F; F and M are both rotated so that their z is the
// link's axis k_i (F in the parent's frame, M in the link's), so the link
// frame turns as R_i = R_{i-1} Rot(k_i, q_i) with q_i the Pin angle. F sits
// at (a_{i-1}, 0, 0) in the parent (the Ground origin for link 1), M at the
// link's origin (its proximal end). Mass properties: m at (a/2, 0, 0) with
// the cuboid's diagonal central inertia shifted to the body origin
// (Simbody takes inertia about the body origin). Forces: Force::Gravity
// (zero height 0, so U = -Σ m g·c: zero at the base height),
// Force::MobilityLinearDamper per damped joint, and a
// Force::MobilityConstantForce per joint holding the applied torque in the
// State (a Stage::Dynamics discrete variable). No constraints, no contacts.
#pragma once

#include <Simbody.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "crossdyn/arm.hpp"
#include "crossdyn/engine.hpp"
#include "simbody_probe.hpp"

namespace crossdyn::simbody {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

// Runs f, turning any exception Simbody throws (SimTK::Exception::Base,
// itself a std::exception) into crossdyn's EngineError naming `what`.
// crossdyn's own exceptions pass through unchanged.
template <class F>
auto guarded(const char* what, F&& f) -> decltype(f()) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const Unsupported&) {
    throw;
  } catch (const EngineError&) {
    throw;
  } catch (const std::exception& e) {
    // Simbody's messages span lines ("SimTK Exception thrown at ...:\n
    // Error detected by ..."): one line, blanks collapsed, for stderr.
    std::string message;
    for (const char c : std::string(e.what())) {
      const bool blank = c == '\n' || c == ' ' || c == '\t';
      if (blank && (message.empty() || message.back() == ' ')) continue;
      message += blank ? ' ' : c;
    }
    while (!message.empty() && message.back() == ' ') message.pop_back();
    throw EngineError(std::string("simbody: ") + what + ": " + message);
  } catch (...) {
    throw EngineError(std::string("simbody: ") + what + ": unknown exception");
  }
}

// The version of the Simbody library loaded at run time ("3.7.0").
std::string library_version();

class ArmSystem {
 public:
  explicit ArmSystem(const Arm& arm, Flaw flaw = Flaw::none);
  ArmSystem(const ArmSystem&) = delete;
  ArmSystem& operator=(const ArmSystem&) = delete;

  const Arm& arm() const { return arm_; }
  int dof() const { return arm_.dof(); }
  const SimTK::MultibodySystem& system() const { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
  const SimTK::GeneralForceSubsystem& forces() const { return forces_; }
  // The state after realizeTopology and realizeModel: q = 0, u = 0, t = 0,
  // zero applied torque.
  const SimTK::State& default_state() const { return default_state_; }
  SimTK::MobilizedBodyIndex body(int link) const { return bodies_[static_cast<std::size_t>(link)]; }

  // Writes q [rad], qd [rad/s] into a state (invalidating what depends on them).
  void set_joint_state(SimTK::State& s, const Vector& q, const Vector& qd) const;
  // The applied joint torques [N·m] held in a state's MobilityConstantForces.
  void set_torques(SimTK::State& s, const Vector& tau) const;
  Vector q(const SimTK::State& s) const;
  Vector qd(const SimTK::State& s) const;

  // Queries on a scratch state, loaded with the given joint state and zero
  // applied torque (unless stated). Units as in crossdyn/engine.hpp.
  //
  // tau = M qdd + C qd + G + D qd: calcResidualForceIgnoringConstraints
  // with the system's own mobility forces (damping) and body forces
  // (gravity) at Stage::Dynamics.
  Vector inverse_dynamics(SimTK::State& s, const Vector& q, const Vector& qd, const Vector& qdd) const;
  // qdd from realize(Acceleration) with the torques tau applied.
  Vector forward_dynamics(SimTK::State& s, const Vector& q, const Vector& qd, const Vector& tau) const;
  // calcM at Stage::Position.
  Matrix mass_matrix(SimTK::State& s, const Vector& q) const;
  // C qd + G: the residual at zero acceleration with gravity's body forces
  // and no mobility forces (damping and applied torques left out).
  Vector bias(SimTK::State& s, const Vector& q, const Vector& qd) const;
  // T and U of the state as it is (calcKineticEnergy, calcPotentialEnergy).
  Energy energy(const SimTK::State& s) const;
  // The station (a_N, 0, 0) of the last body, in Ground [m].
  Eigen::Vector3d tip_position(SimTK::State& s, const Vector& q) const;
  // 6 x N, linear rows (calcStationJacobian) first, then angular rows (the
  // angular half of calcFrameJacobian), Ground frame.
  Matrix tip_jacobian(SimTK::State& s, const Vector& q) const;

  // Plain-data description of what was built (simbody_probe.hpp).
  BuiltSystem describe() const;

 private:
  const Arm arm_;
  // Declared in this order: the subsystems are adopted by the system.
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  // Indices, never copies of the handles (a reassigned MobilizedBody handle
  // crashed realizeTopology: docs/engine-notes).
  std::vector<SimTK::MobilizedBodyIndex> bodies_;  // link i -> its Pin
  std::vector<SimTK::ForceIndex> torques_;         // MobilityConstantForce of joint i
  std::vector<SimTK::ForceIndex> dampers_;         // MobilityLinearDamper of joint i (if d_i > 0)
  std::vector<int> damper_joints_;                 // the joint (0-based) of each damper
  SimTK::ForceIndex gravity_;
  SimTK::State default_state_;
};

// Rotation whose z axis is the unit vector k and whose x axis is as close as
// the world x as it can be (the identity for k = +z).
SimTK::Rotation frame_with_z_along(const std::array<double, 3>& k);

}  // namespace crossdyn::simbody
