// MJCF (MuJoCo's XML model format) for a crossdyn Arm.
//
// Standard library only: no MuJoCo header, so the text can be generated,
// exported and diffed without the engine. The MuJoCo adapter compiles what
// this writes; models/arm3.xml and models/arm2.xml are its committed output.
#pragma once

#include <string>

#include "crossdyn/arm.hpp"

namespace crossdyn::mujoco {

// Name of the site at the arm's tip p_{N+1} (MjcfOptions::tip_site).
inline constexpr char kTipSite[] = "tip";

struct MjcfOptions {
  double timestep = 1e-3;            // <option timestep> [s]
  std::string integrator = "Euler";  // <option integrator>: Euler, RK4 or implicit
  // A massless site named kTipSite at (a_N, 0, 0) in the last body: the tip
  // p_{N+1}, for site_xpos and mj_jacSite. The engine compiles it; exports
  // leave it out (it changes no physics, and the committed models/*.xml
  // stay what they were before tip kinematics).
  bool tip_site = false;
};

// The arm as a chain of bodies, body i+1 at (a_i, 0, 0) in body i, one hinge
// about the link's axis k_i (link frame; +z for a planar arm) at each link's
// proximal end, explicit inertials at (a_i/2, 0, 0) with the cuboid's
// principal moments (geoms are visual only and carry no mass), contacts
// disabled, energy computation enabled: the frames of the contract's
// "Spatial arms". Every number is printed with 17 significant digits so the
// compiled model holds the Arm's doubles exactly.
std::string make_mjcf(const Arm& arm, const MjcfOptions& options = {});

// "%.17g": 17 significant digits, enough for every double to read back exactly.
std::string format_exact(double x);

}  // namespace crossdyn::mujoco
