// The Simbody system the adapter builds, read back as plain data, for
// tests/engines/simbody. No Simbody type appears here, so C++20 test code
// can include it (Simbody's own headers compile only as C++17).
#pragma once

#include <array>
#include <string>
#include <vector>

#include "crossdyn/arm.hpp"

namespace crossdyn::simbody {

// A modelling mistake built in on purpose, so tests can show that their
// comparisons catch it. The plugin always builds Flaw::none.
enum class Flaw {
  none,
  unshifted_inertia,  // the central inertia handed to Simbody as if it were about the body origin
  com_at_joint,       // the centre of mass left at the body origin (the joint), inertia central
};

// One mobilized body as Simbody holds it after realizeTopology. Frames: P is
// the parent body's frame (Ground for link 1), B the link's own frame, F and
// M the Pin's inboard and outboard frames (it turns B about their common z).
struct BuiltBody {
  int parent = -1;                           // MobilizedBodyIndex of the parent (0 = Ground)
  double mass = 0.0;                         // [kg]
  std::array<double, 3> com{};               // centre of mass in B [m]
  std::array<double, 6> central_inertia{};   // about the COM, in B: xx yy zz xy xz yz [kg·m²]
  std::array<double, 3> joint_in_parent{};   // origin of F in P [m]
  std::array<double, 3> axis_in_parent{};    // z of F in P
  std::array<double, 3> axis_in_body{};      // z of M in B
  std::array<double, 3> body_origin_in_m{};  // origin of B from M's origin [m]
  std::string mobilizer;                     // Simbody's name for the mobilizer type
  int nq = 0, nu = 0;                        // coordinates and speeds of this mobilizer
};

struct BuiltSystem {
  std::vector<BuiltBody> bodies;     // link 1..N, base to tip
  int nq = 0, nu = 0;                // the whole matter subsystem
  int constraints = 0;               // Simbody Constraint objects
  std::array<double, 3> gravity{};   // Force::Gravity's vector in Ground [m/s²]
  double gravity_zero_height = 0.0;  // where Force::Gravity's potential is zero [m]
  std::vector<double> damping;       // Force::MobilityLinearDamper per joint [N·m·s/rad]
  int force_elements = 0;            // every Force in the GeneralForceSubsystem
};

BuiltSystem inspect(const Arm& arm, Flaw flaw = Flaw::none);

// Inverse dynamics of a possibly flawed build (as the plugin computes it),
// for the tests that show a flaw is caught. Vectors have arm.dof() entries.
std::vector<double> inverse_dynamics(const Arm& arm, Flaw flaw, const std::vector<double>& q,
                                     const std::vector<double>& qd, const std::vector<double>& qdd);

// What a fresh Simbody integrator does when left alone, read from the
// library at run time (for the defaults audit).
struct IntegratorDefaults {
  double accuracy = 0.0;              // getAccuracyInUse() after initialize
  double constraint_tolerance = 0.0;  // getConstraintToleranceInUse()
  double time_scale = 0.0;            // System::getDefaultTimeScale() [s]
  double initial_step = 0.0;          // getPredictedNextStepSize() after initialize [s]
  bool interpolates = false;          // stepTo(t) returned an interpolated state
};
IntegratorDefaults integrator_defaults(const Arm& arm);

}  // namespace crossdyn::simbody
