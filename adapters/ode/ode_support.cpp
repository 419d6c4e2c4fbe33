#include "ode_support.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <mutex>

#include "crossdyn/engine.hpp"

namespace crossdyn::ode {
namespace {

std::string format_message(const char* kind, int errnum, const char* msg, va_list ap) {
  char text[1024];
  std::vsnprintf(text, sizeof text, msg ? msg : "(no message)", ap);
  return std::string("ode: ODE ") + kind + " " + std::to_string(errnum) + ": " + text;
}

// dError and dDebug are declared noreturn: the handler must not return.
// Throwing is how it leaves.
[[noreturn]] void on_error(int errnum, const char* msg, va_list ap) {
  throw EngineError(format_message("error", errnum, msg, ap));
}
[[noreturn]] void on_debug(int errnum, const char* msg, va_list ap) {
  throw EngineError(format_message("debug check failed", errnum, msg, ap));
}
// dMessage is a warning (e.g. "LCP internal error" in dWorldStep). It may
// return, but a warning inside a step means the step's numbers are not ones
// crossdyn stands behind, so it is reported as a failure too.
[[noreturn]] void on_message(int errnum, const char* msg, va_list ap) {
  throw EngineError(format_message("message", errnum, msg, ap));
}

}  // namespace

void init_ode_once() {
  static std::once_flag once;
  static std::string failure;
  std::call_once(once, [] {
    dSetErrorHandler(on_error);
    dSetDebugHandler(on_debug);
    dSetMessageHandler(on_message);
    if (!dInitODE2(0)) {
      failure = "ode: dInitODE2(0) failed";
      return;
    }
    if (!dCheckConfiguration("ODE_double_precision"))
      failure = std::string("ode: the ODE library is not a double-precision build (configuration: ") +
                dGetConfiguration() + ")";
  });
  if (!failure.empty()) throw EngineError(failure);
}

std::string ode_version() {
#if defined(dODE_VERSION)
  return dODE_VERSION;
#elif defined(CROSSDYN_ODE_PKG_VERSION)
  return CROSSDYN_ODE_PKG_VERSION;  // pkg-config's, at configure time
#else
  return "0.16.x";
#endif
}

std::string format_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  for (int digits = 1; digits <= 17; ++digits) {
    char shorter[40];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, x);
    if (std::strtod(shorter, nullptr) == x) return shorter;
  }
  return buf;
}

OdeDefaults OdeDefaults::read() {
  OdeDefaults d;
  World w(dWorldCreate());
  d.erp = dWorldGetERP(w.get());
  d.cfm = dWorldGetCFM(w.get());
  dWorldGetGravity(w.get(), d.gravity);
  d.iterations = dWorldGetQuickStepNumIterations(w.get());
  d.sor_w = dWorldGetQuickStepW(w.get());
  d.linear_damping = dWorldGetLinearDamping(w.get());
  d.angular_damping = dWorldGetAngularDamping(w.get());
  d.max_angular_speed = dWorldGetMaxAngularSpeed(w.get());
  d.auto_disable = dWorldGetAutoDisableFlag(w.get());
  Body b(dBodyCreate(w.get()));
  d.gyroscopic = dBodyGetGyroscopicMode(b.get()) != 0;
  d.finite_rotation = dBodyGetFiniteRotationMode(b.get()) != 0;
  return d;
}

const OdeDefaults& ode_defaults() {
  static const OdeDefaults d = OdeDefaults::read();
  return d;
}

}  // namespace crossdyn::ode
