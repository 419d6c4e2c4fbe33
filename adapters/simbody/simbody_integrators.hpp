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
// otherwise: tight enough for rkm-adaptive to serve as a second reference.
// On the ci suite's driven run (dt 1e-4) accuracy 1e-12 left 1.3e-12 rad of
// Simbody's own error, 1e-14 left 1.9e-14 at 2.2x the cost
// (docs/engines.md, "simbody").
inline constexpr double kDefaultAccuracy = 1e-14;
// Verlet's velocity iteration stops when a pass changes u by less than
// min(1e-4, accuracy/10) (relative). At Simbody's default accuracy (1e-3)
// the iteration's error, 5.4e-6 rad over the 2 s free swing at dt 1e-4,
// exceeds Verlet's own truncation (1.1e-6); at 1e-9 it is 1.9e-10, and the
// iteration still converges at dt 4e-3 with rates of 3 rad/s, where 1e-12
// does not (an unconverged step is refused as an EngineError).
inline constexpr double kVerletAccuracy = 1e-9;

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
