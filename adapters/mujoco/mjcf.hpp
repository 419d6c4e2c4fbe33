// MJCF (MuJoCo's XML model format) for a crossdyn Arm.
//
// Standard library only: no MuJoCo header, so the text can be generated,
// exported and diffed without the engine. The MuJoCo adapter compiles what
// this writes; models/arm3.xml and models/arm2.xml are its committed output.
#pragma once

#include <string>

#include "crossdyn/arm.hpp"

namespace crossdyn::mujoco {

struct MjcfOptions {
  double timestep = 1e-3;            // <option timestep> [s]
  std::string integrator = "Euler";  // <option integrator>: Euler, RK4 or implicit
};

// The arm as a chain of bodies, one hinge about +z at each link's proximal
// end, explicit inertials (geoms are visual only and carry no mass), contacts
// disabled, energy computation enabled. Every number is printed with 17
// significant digits so the compiled model holds the Arm's doubles exactly.
std::string make_mjcf(const Arm& arm, const MjcfOptions& options = {});

// "%.17g": 17 significant digits, enough for every double to read back exactly.
std::string format_exact(double x);

}  // namespace crossdyn::mujoco
