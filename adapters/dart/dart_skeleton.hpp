// The crossdyn arm as a DART Skeleton (docs/engines.md, DART).
//
// One BodyNode per link, each the child of a RevoluteJoint; contract.md's
// spatial convention, which is DART's own once the frames are put here:
//  - BodyNode i's frame is link i's frame, its origin at joint i;
//  - joint i's frame is BodyNode i's frame (T_ChildBodyToJoint = I) and sits
//    at (a_{i-1}, 0, 0) in BodyNode i-1's frame (T_ParentBodyToJoint), at
//    the world origin for i = 1; at q = 0 every frame is parallel to the
//    world, so R_i = R_{i-1} Rot(k_i, q_i) with k_i the RevoluteJoint axis;
//  - mass m_i, centre of mass (a_i/2, 0, 0), inertia diag(Ixx, Iyy, Izz)
//    about the centre of mass in the link frame (dart::dynamics::Inertia);
//  - unique names joint1..jointN, link1..linkN (DART prints a message for
//    every duplicate and renames it);
//  - no ShapeNodes: nothing for the collision detector to find.
// Every joint property that changes the physics is set explicitly here:
// FORCE actuator, limits off and infinite, no spring, no Coulomb friction,
// damping d_i (or 0 for the query skeleton, see dart_engine.cpp).
#pragma once

#include <dart/dynamics/Skeleton.hpp>
#include <dart/simulation/World.hpp>

#include "crossdyn/arm.hpp"

namespace crossdyn::dart_adapter {

enum class JointDamping {
  from_model,  // DART's joint damping coefficient = the link's damping d_i
  none,        // 0 on every joint (the adapter adds -D qd itself)
};

// Builds the arm at q = 0, qd = 0 with gravity arm.gravity. Call inside
// call_dart (DART may abort or print).
dart::dynamics::SkeletonPtr make_skeleton(const Arm& arm, JointDamping damping);

// The stepping world: time step dt [s], gravity arm.gravity (World's default
// is (0, 0, -9.81), and World::addSkeleton overwrites a skeleton's gravity
// with the world's), and the arm's skeleton with the model's damping as
// skeleton 0. Call inside call_dart.
dart::simulation::WorldPtr make_world(const Arm& arm, double dt);

}  // namespace crossdyn::dart_adapter
