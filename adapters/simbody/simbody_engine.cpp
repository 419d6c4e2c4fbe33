// Simbody 3.7 as a crossdyn engine (docs/engines.md, "simbody").
//
// The arm is a chain of MobilizedBody::Pin (simbody_system.hpp): reduced
// coordinates, q_i the Pin angle about k_i, exactly the contract's joint
// angle, planar and spatial arms alike. Variants are Simbody's own
// integrators (simbody_integrators.cpp):
//
//   fixed step      euler (SemiExplicitEuler), explicit-euler, rk2, rk3,
//                   rkm (Merson), rkf (Fehlberg), verlet
//   error control   rkm-adaptive (default), rkf-adaptive
//
// Options (Simbody's own default in brackets, read from a fresh integrator):
//   accuracy=A  error-controlled variants: Simbody's accuracy [1e-3; crossdyn
//               uses 1e-14]; verlet: its velocity iteration stops at
//               min(1e-4, A/10) [A = 1e-3; crossdyn uses 1e-9]
//   substeps=N  error-controlled variants: internal steps at most dt/N [1]
//
// Stepping: one Integrator holds the stepping State. Every step ends with a
// real (never interpolated) integrator step at exactly t + dt; the joint
// torques are Force::MobilityConstantForce values in that State, set at the
// step's start and held to t + dt. Simbody's clock is set back to 0 before
// every step (so that each step is exactly dt), and the integrator is told
// of that and of any torque change (reinitialize at Stage::Time).
//
// Queries (inverse/forward dynamics, M, bias, energy, tip) run on a second
// State, so they never touch the integrator's.
#include <cmath>
#include <cstdio>
#include <mutex>

#include "crossdyn/engine.hpp"
#include "simbody_integrators.hpp"
#include "simbody_probe.hpp"
#include "simbody_system.hpp"

namespace crossdyn::simbody {
namespace {

std::string number(double x) {
  for (int digits = 1; digits <= 17; ++digits) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    if (std::strtod(buf, nullptr) == x) return buf;
  }
  return "nan";
}

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : " ") + number(x);
  return s;
}

// What Simbody does when left alone, asked of the library once per process.
const IntegratorDefaults& library_defaults(const Arm& arm) {
  static std::once_flag once;
  static IntegratorDefaults defaults;
  std::call_once(once, [&] { defaults = integrator_defaults(arm); });
  return defaults;
}

// Most stepTo calls one crossdyn step may take: one returns at the start of
// a continuous interval (after initialize or a torque change), one reaches
// t + dt; more means Simbody is not doing what this adapter expects.
constexpr int kMaxStepCalls = 4;

class SimbodyEngine final : public Engine {
 public:
  SimbodyEngine(const Arm& arm, const EngineConfig& config)
      : Engine(arm, config), variant_(find_variant(config.variant)) {
    OptionReader options("simbody", config.options);
    const bool uses_accuracy =
        variant_.error_controlled || std::string(variant_.method) == "VerletIntegrator";
    if (uses_accuracy)
      accuracy_ = options.number("accuracy", variant_.error_controlled ? kDefaultAccuracy : kVerletAccuracy);
    if (variant_.error_controlled) substeps_ = options.integer("substeps", 1);
    options.finish();  // accuracy on a fixed-step Runge-Kutta would be ignored: refused as unknown
    if (uses_accuracy && !(accuracy_ > 0.0 && accuracy_ < 1.0))
      throw InputError("simbody: option accuracy must be in (0, 1), got " + number(accuracy_));
    if (substeps_ < 1) throw InputError("simbody: option substeps must be >= 1");
    defaults_ = library_defaults(arm);
    if (!uses_accuracy) accuracy_ = defaults_.accuracy;  // left at Simbody's own
    system_ = std::make_unique<ArmSystem>(arm);
    scratch_ = system_->default_state();
    integ_ = guarded("creating the integrator", [&] {
      return make_integrator(variant_, system_->system(), {config.dt, accuracy_, substeps_});
    });
    held_ = Vector::Zero(arm.dof());
    do_set_state(Vector::Zero(arm.dof()), Vector::Zero(arm.dof()));
  }

  EngineInfo info() const override {
    EngineInfo i;
    i.name = "simbody";
    i.variant = variant_.name;
    i.library = "Simbody";
    i.version = library_version();  // SimTK_version_simbody, at run time
    i.version_source = "library";
    i.precision = "float64";  // SimTK::Real is double in the Debian build
    i.coordinates = "reduced";
    i.integrator = std::string(variant_.description) + " (SimTK::" + variant_.method + ")";
    i.integrator_order = variant_.order;
    i.matched_integrator = variant_.matched;
    const std::string fixed = variant_.error_controlled ? "" : " (unused: the step is fixed)";
    const auto& g = arm().gravity;
    std::vector<double> damping;
    for (const Link& l : arm().links) damping.push_back(l.damping);
    i.settings = {
        {"integrator", std::string("SimTK::") + variant_.method, "none: the caller picks one",
         "from the variant; Simbody has no default integrator"},
        {"step",
         variant_.error_controlled
             ? "error-controlled, ending on every dt boundary, at most dt/" + std::to_string(substeps_)
             : "fixed, " + number(dt()) + " s (setFixedStepSize)",
         variant_.error_controlled || std::string(variant_.method) != "SemiExplicitEulerIntegrator"
             ? "error-controlled, first trial step " + number(defaults_.initial_step) + " s"
             : "fixed, the constructor's step",
         "s; crossdyn's dt is the report interval"},
        {"accuracy", number(accuracy_), number(defaults_.accuracy),
         variant_.error_controlled ? "weighted RMS norm of Simbody's local error estimate (option accuracy)"
         : std::string(variant_.method) == "VerletIntegrator"
             ? "stops Verlet's velocity iteration at min(1e-4, accuracy/10) (option accuracy)"
             : "no error control" + fixed},
        {"allow_interpolation", "false", defaults_.interpolates ? "true" : "false",
         "left on, stepTo(t + dt) may return a cubic interpolant of a longer step, and the held torque "
         "would act past t + dt"},
        {"constraint_tolerance", number(defaults_.constraint_tolerance),
         number(defaults_.constraint_tolerance),
         "accuracy/10; the arm has no constraints, nothing is projected"},
        {"error_norm", "weighted RMS", "weighted RMS", "setUseInfinityNorm left off"},
        {"project_every_step", "false", "false", "no constraints"},
        {"time_scale", number(defaults_.time_scale), number(defaults_.time_scale),
         "s, System default; sets only the first trial step of error control"},
        {"gravity", number(g[0]) + " " + number(g[1]) + " " + number(g[2]), "none (no Force::Gravity)",
         "m/s^2, Force::Gravity on every body, from the model"},
        {"gravity_zero_height", "0", "0",
         "m; Simbody's U = -sum m g.c, zero at the base height as the contract's"},
        {"joint_damping", numbers(damping), "0",
         "N·m·s/rad, one Force::MobilityLinearDamper per damped joint"},
        {"applied_torque", "Force::MobilityConstantForce per joint, set at each step's start, held to t + dt",
         "none", "Simbody's clock restarts at 0 each step so h = dt exactly; reinitialize(Stage::Time) then"},
        {"contacts", "none", "none", "no contact geometry or ContactSubsystem"},
        {"constraints", "none", "none", "a tree of Pin mobilizers"},
        {"inertia_reference", "body origin (central inertia shifted by m (a/2)^2)", "body origin",
         "Simbody's MassProperties take inertia about the body origin"},
    };
    return i;
  }

  Capabilities capabilities() const override {
    Capabilities c;
    c.inverse_dynamics = {
        Support::native,
        "calcResidualForceIgnoringConstraints with the system's mobility (damping) and body "
        "(gravity) forces at Stage::Dynamics"};
    c.forward_dynamics = {Support::native, "udot after realize(Acceleration) with the torques applied"};
    c.mass_matrix = {Support::native, "SimbodyMatterSubsystem::calcM"};
    c.bias = {
        Support::native,
        "calcResidualForceIgnoringConstraints at udot = 0 with gravity's body forces, no mobility forces"};
    c.energy = {Support::native, "System::calcKineticEnergy and calcPotentialEnergy (Force::Gravity)"};
    c.joint_separation = {Support::none, "reduced coordinates: joints cannot separate"};
    c.tip_position = {Support::native, "findStationLocationInGround of (a_N, 0, 0) on the last body"};
    c.tip_jacobian = {Support::native,
                      "calcStationJacobian (linear rows) and calcFrameJacobian's angular rows, Ground frame"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override {
    guarded("setting the state", [&] {
      SimTK::State s = system_->default_state();
      system_->set_joint_state(s, q, qd);
      system_->set_torques(s, Vector::Zero(dof()));
      held_ = Vector::Zero(dof());
      elapsed_ = 0.0;
      integ_->initialize(s);
    });
  }
  Vector do_q() const override { return system_->q(integ_->getState()); }
  Vector do_qd() const override { return system_->qd(integ_->getState()); }

  void do_step(const Vector& tau) override {
    const double t0 = elapsed_;
    guarded("step", [&] {
      // Simbody's clock restarts at 0 for every step, so the step is exactly
      // dt: on a running clock h = (t + dt) - t is off by up to ulp(t)
      // (1e-12 relative at t ~ 1 s, dt = 1e-4; 9e-13 rad against
      // analytic:euler over 1 s). Nothing in the arm depends on time.
      SimTK::State& advanced = integ_->updAdvancedState();
      bool restart = false;
      if (advanced.getTime() != 0.0) {
        advanced.updTime() = 0.0;
        restart = true;
      }
      if (tau != held_) {
        system_->set_torques(advanced, tau);
        held_ = tau;
        restart = true;
      }
      if (restart) integ_->reinitialize(SimTK::Stage::Time, false);
      const double target = dt();
      const int failures = integ_->getNumConvergenceTestFailures();
      for (int k = 0; integ_->getTime() < target; ++k) {
        if (k == kMaxStepCalls)
          throw EngineError("simbody: " + std::to_string(k) +
                            " stepTo calls did not reach t = " + number(target) + " s");
        integ_->stepTo(target);
      }
      // A fixed step is accepted whatever happens inside it; a Verlet
      // iteration that did not converge is not a step crossdyn stands behind.
      if (!variant_.error_controlled && integ_->getNumConvergenceTestFailures() != failures)
        throw EngineError("simbody: " + std::string(variant_.method) +
                          " did not converge in the step from t = " + number(t0) + " s");
    });
    elapsed_ += dt();
    // Read in place: do_q() and do_qd() would allocate two vectors per step (bench/run_all.sh).
    const SimTK::State& s = integ_->getState();
    bool finite = true;
    for (int i = 0; i < dof() && finite; ++i)
      finite = std::isfinite(s.getQ()[i]) && std::isfinite(s.getU()[i]);
    if (!finite) throw EngineError("simbody: the state diverged in the step from t = " + number(t0) + " s");
  }

  Vector do_inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) override {
    return system_->inverse_dynamics(scratch_, q, qd, qdd);
  }
  Vector do_forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) override {
    return system_->forward_dynamics(scratch_, q, qd, tau);
  }
  Matrix do_mass_matrix(const Vector& q) override { return system_->mass_matrix(scratch_, q); }
  Vector do_bias(const Vector& q, const Vector& qd) override { return system_->bias(scratch_, q, qd); }
  Energy do_energy() override {
    // The integrator's state, copied: realizing it here would be harmless,
    // but queries keep their hands off the stepping state.
    scratch_ = integ_->getState();
    return system_->energy(scratch_);
  }
  Eigen::Vector3d do_tip_position(const Vector& q) override { return system_->tip_position(scratch_, q); }
  Matrix do_tip_jacobian(const Vector& q) override { return system_->tip_jacobian(scratch_, q); }

 private:
  const Variant& variant_;
  double accuracy_ = kDefaultAccuracy;
  int substeps_ = 1;
  IntegratorDefaults defaults_;
  // Declared in this order: the integrator refers to the system.
  std::unique_ptr<ArmSystem> system_;
  std::unique_ptr<SimTK::Integrator> integ_;
  SimTK::State scratch_;  // queries
  Vector held_;           // the torques in the integrator's state [N·m]
  double elapsed_ = 0.0;  // time since set_state [s], for messages (Simbody's clock restarts every step)
};

class SimbodyPlugin final : public Plugin {
 public:
  std::vector<EngineEntry> engines() const override {
    std::vector<std::string> names;
    for (const Variant& v : variants()) names.push_back(v.name);
    return {{"simbody", default_variant(), names,
             "Simbody " + library_version() +
                 " (reduced coordinates, Pin mobilizers; fixed-step and "
                 "error-controlled integrators)"}};
  }
  std::unique_ptr<Engine> create(const std::string&, const Arm& arm,
                                 const EngineConfig& config) const override {
    return std::make_unique<SimbodyEngine>(arm, config);
  }
};

}  // namespace
}  // namespace crossdyn::simbody

CROSSDYN_DEFINE_PLUGIN(crossdyn::simbody::SimbodyPlugin)
