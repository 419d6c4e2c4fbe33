#include "simbody_integrators.hpp"

#include "crossdyn/engine.hpp"

namespace crossdyn::simbody {

const std::vector<Variant>& variants() {
  // Orders and matches are measured (tests/engines/simbody/integrators_test.cpp):
  // only SemiExplicitEuler reproduces a crossdyn scheme (analytic:euler) to
  // round-off. Merson and Feldberg are 4th-order but not classic RK4.
  static const std::vector<Variant> table = {
      {"euler", "SemiExplicitEulerIntegrator", false, 1, "euler",
       "semi-explicit Euler, fixed step (u += h udot(q, u), then q += h u)"},
      {"explicit-euler", "ExplicitEulerIntegrator", false, 1, "", "explicit Euler, fixed step"},
      {"rk2", "RungeKutta2Integrator", false, 2, "", "RK2 (explicit trapezoid), fixed step"},
      {"rk3", "RungeKutta3Integrator", false, 3, "", "RK3, fixed step"},
      {"rkm", "RungeKuttaMersonIntegrator", false, 4, "", "RK-Merson 4(3), fixed step (5 stages)"},
      {"rkf", "RungeKuttaFeldbergIntegrator", false, 4, "",
       "RK-Fehlberg 4(5), fixed step (6 stages, the 4th-order solution propagated)"},
      {"verlet", "VerletIntegrator", false, 2, "",
       "Verlet, fixed step (q to 3rd order, u by the implicit trapezoid rule, functional iteration)"},
      {"rkm-adaptive", "RungeKuttaMersonIntegrator", true, 4, "",
       "RK-Merson 4(3), error-controlled (option accuracy)"},
      {"rkf-adaptive", "RungeKuttaFeldbergIntegrator", true, 4, "",
       "RK-Fehlberg 4(5), error-controlled (option accuracy; the 4th-order solution propagated)"},
  };
  return table;
}

const char* default_variant() { return "rkm-adaptive"; }

const Variant& find_variant(const std::string& name) {
  for (const Variant& v : variants())
    if (name == v.name) return v;
  std::string names;
  for (const Variant& v : variants()) names += std::string(names.empty() ? "" : ", ") + v.name;
  throw InputError("simbody: unknown variant '" + name + "' (use " + names + ")");
}

namespace {
std::unique_ptr<SimTK::Integrator> construct(const std::string& method, const SimTK::System& system,
                                             double dt) {
  // SemiExplicitEuler has no error estimate, so no constructor without a step.
  if (method == "SemiExplicitEulerIntegrator")
    return std::make_unique<SimTK::SemiExplicitEulerIntegrator>(system, dt);
  if (method == "ExplicitEulerIntegrator") return std::make_unique<SimTK::ExplicitEulerIntegrator>(system);
  if (method == "RungeKutta2Integrator") return std::make_unique<SimTK::RungeKutta2Integrator>(system);
  if (method == "RungeKutta3Integrator") return std::make_unique<SimTK::RungeKutta3Integrator>(system);
  if (method == "RungeKuttaMersonIntegrator")
    return std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  if (method == "RungeKuttaFeldbergIntegrator")
    return std::make_unique<SimTK::RungeKuttaFeldbergIntegrator>(system);
  if (method == "VerletIntegrator") return std::make_unique<SimTK::VerletIntegrator>(system);
  throw std::logic_error("simbody: no constructor for " + method);
}
}  // namespace

std::unique_ptr<SimTK::Integrator> make_integrator(const Variant& v, const SimTK::System& system,
                                                   const IntegratorSettings& s) {
  std::unique_ptr<SimTK::Integrator> integ = construct(v.method, system, s.dt);
  if (v.error_controlled) {
    integ->setAccuracy(s.accuracy);
    integ->setMaximumStepSize(s.dt / s.substeps);
  } else {
    // Initial = minimum = maximum step = dt: every internal step is dt.
    integ->setFixedStepSize(s.dt);
    // Verlet's velocity iteration stops at min(1e-4, accuracy/10).
    if (std::string(v.method) == "VerletIntegrator") integ->setAccuracy(s.accuracy);
  }
  // Report times are real steps: never an interpolant of a longer step.
  integ->setAllowInterpolation(false);
  return integ;
}

}  // namespace crossdyn::simbody
