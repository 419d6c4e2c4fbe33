// ODE plumbing for the adapter: one-time initialisation with error handlers
// that throw, RAII ownership of ODE handles, ODE's own defaults read from a
// fresh world, and the library's version.
//
// ODE reports failures through its error, debug and message handlers, whose
// defaults abort or print. The handlers installed here throw EngineError.
// ODE is compiled as C++ (with unwind tables), so the exception unwinds
// through ODE's frames back to the caller; the engine's state after such an
// exception is not trusted (the engine refuses further steps).
#pragma once

#include <ode/ode.h>

#include <memory>
#include <string>

#if !defined(dDOUBLE) || defined(dSINGLE)
#error "crossdyn's ODE adapter needs ODE's double-precision headers (dDOUBLE)"
#endif

namespace crossdyn::ode {

// dInitODE2(0) once per process, handlers installed first, and a check that
// the library is a double-precision build like the headers. Throws
// EngineError if either fails.
void init_ode_once();

// ODE's version as the headers compiled against give it (ode/version.h).
// ODE 0.16 has no run-time version call: dGetConfiguration() lists build
// options ("ODE_double_precision ...") but no version number.
std::string ode_version();

// Shortest decimal that reads back as x, for the settings table.
std::string format_number(double x);

// RAII. Destruction order matters: joints and bodies belong to the world, so
// they go first (an owner declares world, bodies, joint group, in that order).
struct WorldDeleter {
  void operator()(dxWorld* w) const { dWorldDestroy(w); }
};
using World = std::unique_ptr<dxWorld, WorldDeleter>;

struct BodyDeleter {
  void operator()(dxBody* b) const { dBodyDestroy(b); }
};
using Body = std::unique_ptr<dxBody, BodyDeleter>;

// Joints are created in a group and destroyed with it (dJointDestroy ignores
// a joint that belongs to a group).
struct JointGroupDeleter {
  void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); }
};
using JointGroup = std::unique_ptr<dxJointGroup, JointGroupDeleter>;

// What ODE does when left alone, read from a fresh world and body, so the
// settings table reports the library's defaults rather than the
// documentation's.
struct OdeDefaults {
  double erp = 0.0, cfm = 0.0;
  dVector3 gravity{};
  int iterations = 0;
  double sor_w = 0.0;
  double linear_damping = 0.0, angular_damping = 0.0;
  double max_angular_speed = 0.0;
  int auto_disable = 0;
  // Per-body modes (ODE 0.16 has no world-level switch for either).
  // dBodyGetGyroscopicMode returns the flag bit (256 in 0.16), not 1: these
  // hold the truth value, 0 or 1.
  int gyroscopic = 0, finite_rotation = 0;

  static OdeDefaults read();
};

// Read once per process (init_ode_once first).
const OdeDefaults& ode_defaults();

}  // namespace crossdyn::ode
