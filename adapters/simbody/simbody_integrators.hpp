// Simbody's integrators as crossdyn variants: the table, and how each one
// is built so that it advances exactly to every dt boundary.
#pragma once

#include <Simbody.h>

#include <memory>
#include <string>
#include <vector>

namespace crossdyn::simbody {

struct Variant {
  const char* name;         // crossdyn variant
  const char* method;       // Simbody class
  bool error_controlled;    // true: Simbody picks the steps (accuracy); false: one step of exactly dt
  int order;                // global order of the propagated solution
  const char* matched;      // crossdyn analytic scheme reproducing it to round-off, or ""
  const char* description;  // for `crossdyn engines`
};

// Every variant, fixed-step ones first; the default is the first
// error-controlled one.
const std::vector<Variant>& variants();
const Variant& find_variant(const std::string& name);
const char* default_variant();

// Accuracy (Simbody's weighted relative RMS norm of the local error
// estimate) of the error-controlled variants unless the option says
// otherwise: tight enough to serve as a second reference (measured in
// docs/engines.md, "simbody").
inline constexpr double kDefaultAccuracy = 1e-12;

struct IntegratorSettings {
  double dt = 0.0;        // [s], the crossdyn step; every stepTo ends on one
  double accuracy = 0.0;  // used by error-controlled variants and by Verlet's iteration
  int substeps = 1;       // error-controlled: internal steps at most dt/substeps
};

// The integrator of `v` on `system`, every setting explicit: interpolation
// off (each stepTo(t + dt) ends on a real step at exactly t + dt), fixed
// step dt for the fixed-step variants, accuracy and maximum step for the
// error-controlled ones.
std::unique_ptr<SimTK::Integrator> make_integrator(const Variant& v, const SimTK::System& system,
                                                   const IntegratorSettings& settings);

}  // namespace crossdyn::simbody
