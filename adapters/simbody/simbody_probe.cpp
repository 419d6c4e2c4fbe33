#include "simbody_probe.hpp"

#include "simbody_system.hpp"

namespace crossdyn::simbody {

BuiltSystem inspect(const Arm& arm, Flaw flaw) { return ArmSystem(arm, flaw).describe(); }

std::vector<double> inverse_dynamics(const Arm& arm, Flaw flaw, const std::vector<double>& q,
                                     const std::vector<double>& qd, const std::vector<double>& qdd) {
  const ArmSystem sys(arm, flaw);
  auto map = [](const std::vector<double>& v) {
    return Eigen::Map<const Vector>(v.data(), static_cast<Eigen::Index>(v.size()));
  };
  SimTK::State s = sys.default_state();
  const Vector tau = sys.inverse_dynamics(s, map(q), map(qd), map(qdd));
  return {tau.data(), tau.data() + tau.size()};
}

IntegratorDefaults integrator_defaults(const Arm& arm) {
  return guarded("reading integrator defaults", [&] {
    const ArmSystem sys(arm);
    // A fresh error-controlled integrator, nothing set, from the default
    // state posed away from equilibrium so that it moves.
    SimTK::RungeKuttaMersonIntegrator integ(sys.system());
    SimTK::State s = sys.default_state();
    s.updQ()[0] = 0.3;
    integ.initialize(s);
    IntegratorDefaults d;
    d.accuracy = integ.getAccuracyInUse();
    d.constraint_tolerance = integ.getConstraintToleranceInUse();
    d.time_scale = sys.system().getDefaultTimeScale();
    d.initial_step = integ.getPredictedNextStepSize();
    // Ask for a report well inside the first internal step: with
    // interpolation allowed (the default) Simbody steps past it and returns
    // an interpolated state.
    const double report = 0.01 * d.initial_step;
    for (int k = 0; k < 10 && integ.getTime() < report; ++k) integ.stepTo(report);
    d.interpolates = integ.isStateInterpolated();
    return d;
  });
}

}  // namespace crossdyn::simbody
