// The analytic model as an engine, so the harness never special-cases the
// reference. Variants choose the formulation of the dynamics and the
// integrator (docs/engines.md, "analytic"):
//
//   lagrange  Lagrangian (src/analytic/lagrangian), adaptive RKF78 (default)
//   euler     fast dynamics (src/analytic/fast_dynamics: M by composite rigid
//             bodies, bias by Newton–Euler, Cholesky), semi-implicit Euler
//             (MuJoCo's and Bullet's scheme)
//   rk4       fast dynamics, classic RK4 (MuJoCo's and Bullet's RK4)
//   rnea      recursive Newton–Euler, adaptive RKF78
//   closed    the handout's closed form, corrected (2 and 3 links, planar only)
//   handout   the handout's 2-link equations as printed, mistakes kept (planar only)
//
// Every variant takes planar and spatial arms (any joint axes) except closed
// and handout, which refuse a spatial arm as Unsupported. Tip position,
// Jacobian and energy come from the Lagrangian for every variant but rnea
// (energy from the link velocities); the fast steppers' inverse dynamics, M
// and bias are the fast model's own, so the conformance suite holds them to
// the Lagrangian like any engine.
//
// Options: integrator=euler|rk4|rkf78 (overrides the variant's),
//          abs_tol, rel_tol (RKF78 error control, default 1e-13 each),
//          substeps=N (RKF78 steps at most dt/N; the harness halves the step
//          to estimate the reference's own error).
#include <cmath>

#include "analytic/closed_form.hpp"
#include "analytic/fast_dynamics.hpp"
#include "analytic/integrators.hpp"
#include "analytic/lagrangian.hpp"
#include "analytic/newton_euler.hpp"
#include "crossdyn/engine.hpp"
#include "crossdyn/version.hpp"

namespace crossdyn {
namespace {

using analytic::Lagrangian;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

enum class Formulation { lagrange, fast, rnea, closed, handout };
enum class Integrator { euler, rk4, rkf78 };

// Tolerances of the reference integrator: 1e-13 per step on angles of order
// 1 rad keeps the accumulated error of a 2 s run near 1e-12 (measured by the
// harness against a 1e-15 run and reported as the reference's own error).
constexpr double kDefaultTolerance = 1e-13;

class AnalyticEngine final : public Engine {
 public:
  AnalyticEngine(const Arm& arm, const EngineConfig& config)
      : Engine(arm, config), model_(arm), fast_(arm), variant_(config.variant) {
    OptionReader options("analytic", config.options);
    Integrator default_integrator = Integrator::rkf78;
    if (variant_ == "euler") default_integrator = Integrator::euler, formulation_ = Formulation::fast;
    if (variant_ == "rk4") default_integrator = Integrator::rk4, formulation_ = Formulation::fast;
    if (variant_ == "rnea") formulation_ = Formulation::rnea;
    if (variant_ == "closed") formulation_ = Formulation::closed;
    if (variant_ == "handout") formulation_ = Formulation::handout;
    const std::string integrator = options.text("integrator", "");
    if (integrator.empty())
      integrator_ = default_integrator;
    else if (integrator == "euler")
      integrator_ = Integrator::euler;
    else if (integrator == "rk4")
      integrator_ = Integrator::rk4;
    else if (integrator == "rkf78")
      integrator_ = Integrator::rkf78;
    else
      throw InputError("analytic: option integrator='" + integrator + "' (use euler, rk4 or rkf78)");
    abs_tol_ = options.number("abs_tol", kDefaultTolerance);
    rel_tol_ = options.number("rel_tol", kDefaultTolerance);
    if (!(abs_tol_ > 0.0) || !(rel_tol_ > 0.0)) throw InputError("analytic: abs_tol and rel_tol must be > 0");
    substeps_ = options.integer("substeps", 1);
    if (substeps_ < 1) throw InputError("analytic: substeps must be >= 1");
    options.finish();
    // The handout's formulas hold only in the plane; the Lagrangian and
    // Newton-Euler formulations take any joint axes.
    if (formulation_ == Formulation::closed || formulation_ == Formulation::handout)
      require_planar(arm, "analytic:" + variant_ + " (the handout's planar equations)");
    if (formulation_ == Formulation::closed && arm.dof() != 2 && arm.dof() != 3)
      throw Unsupported("analytic:closed covers 2 and 3 links; the arm has " + std::to_string(arm.dof()));
    if (formulation_ == Formulation::handout && arm.dof() != 2)
      throw Unsupported("analytic:handout is the handout's 2-link model; the arm has " +
                        std::to_string(arm.dof()));
    q_ = qd_ = Vector::Zero(arm.dof());
  }

  EngineInfo info() const override {
    EngineInfo i;
    i.name = "analytic";
    i.variant = variant_;
    i.library = "crossdyn analytic model";
    i.version = kVersion;
    i.version_source = "build";  // crossdyn's own commit, fixed when the plugin was built
    i.precision = "float64";
    i.coordinates = "reduced";
    switch (integrator_) {
      case Integrator::euler:
        i.integrator = "semi-implicit Euler";
        i.matched_integrator = "euler";
        i.integrator_order = 1;
        break;
      case Integrator::rk4:
        i.integrator = "classic RK4";
        i.matched_integrator = "rk4";
        i.integrator_order = 4;
        break;
      case Integrator::rkf78:
        i.integrator = "adaptive Runge-Kutta-Fehlberg 7(8)";
        i.integrator_order = 8;
        break;
    }
    const char* formulation[] = {
        "Lagrangian (Christoffel symbols)", "composite rigid bodies, Newton-Euler bias, Cholesky",
        "recursive Newton-Euler", "closed form (handout, corrected)", "handout as printed (known mistakes)"};
    i.settings.push_back({"formulation", formulation[static_cast<int>(formulation_)],
                          formulation[static_cast<int>(formulation_)], ""});
    if (integrator_ == Integrator::rkf78) {
      i.settings.push_back(
          {"abs_tol", format(abs_tol_), format(kDefaultTolerance), "per-step error control"});
      i.settings.push_back(
          {"rel_tol", format(rel_tol_), format(kDefaultTolerance), "per-step error control"});
      i.settings.push_back(
          {"substeps", std::to_string(substeps_), "1", "RKF78 steps are at most dt/substeps"});
    }
    return i;
  }

  Capabilities capabilities() const override {
    Capabilities c;
    const Capability native{Support::native, ""};
    c.inverse_dynamics = c.forward_dynamics = c.mass_matrix = c.bias = c.energy = native;
    if (formulation_ == Formulation::rnea) {
      c.forward_dynamics = {Support::derived, "M from n unit-acceleration Newton-Euler passes, LDLT"};
      c.mass_matrix = {Support::derived, "n unit-acceleration Newton-Euler passes"};
      c.bias = {Support::derived, "Newton-Euler pass with qdd = 0, damping removed"};
    }
    c.joint_separation = {Support::none, "reduced coordinates: joints cannot separate"};
    c.tip_position = c.tip_jacobian = native;  // the Lagrangian's forward kinematics, every formulation
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override { q_ = q, qd_ = qd; }
  Vector do_q() const override { return q_; }
  Vector do_qd() const override { return qd_; }

  void do_step(const Vector& tau) override {
    const analytic::Acceleration f = [&](const Vector& q, const Vector& qd) { return accel(q, qd, tau); };
    switch (integrator_) {
      case Integrator::euler: analytic::semi_implicit_euler_step(f, q_, qd_, dt()); break;
      case Integrator::rk4: analytic::rk4_step(f, q_, qd_, dt()); break;
      case Integrator::rkf78:
        analytic::adaptive_rkf78(f, q_, qd_, dt(), abs_tol_, rel_tol_, dt() / substeps_);
        break;
    }
    if (!q_.allFinite() || !qd_.allFinite()) throw EngineError("analytic: the state diverged");
  }

  Vector do_inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) override {
    switch (formulation_) {
      case Formulation::lagrange: return model_.inverse_dynamics(q, qd, qdd);
      case Formulation::fast: return fast_.inverse(q, qd, qdd);
      case Formulation::rnea: return analytic::newton_euler_inverse(arm(), q, qd, qdd);
      default: {
        const analytic::EquationsOfMotion e = closed(q, qd);
        return e.M * qdd + e.h + e.G + model_.damping_torque(qd);
      }
    }
  }
  Vector do_forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) override {
    return accel(q, qd, tau);
  }
  Matrix do_mass_matrix(const Vector& q) override {
    const Vector zero = Vector::Zero(dof());
    switch (formulation_) {
      case Formulation::lagrange: return model_.mass_matrix(q);
      case Formulation::fast: return fast_.mass_matrix(q);
      case Formulation::rnea: {
        Arm still = arm();
        still.gravity = {0.0, 0.0, 0.0};
        Matrix M(dof(), dof());
        for (int j = 0; j < dof(); ++j)
          M.col(j) = analytic::newton_euler_inverse(still, q, zero, Vector::Unit(dof(), j));
        return M;
      }
      default: return closed(q, zero).M;
    }
  }
  Vector do_bias(const Vector& q, const Vector& qd) override {
    switch (formulation_) {
      case Formulation::lagrange: return model_.bias(q, qd);
      case Formulation::fast: return fast_.bias(q, qd);
      case Formulation::rnea:
        return analytic::newton_euler_inverse(arm(), q, qd, Vector::Zero(dof())) - model_.damping_torque(qd);
      default: {
        const analytic::EquationsOfMotion e = closed(q, qd);
        return e.h + e.G;
      }
    }
  }
  Energy do_energy() override {
    return formulation_ == Formulation::rnea ? analytic::link_energy(arm(), q_, qd_) : model_.energy(q_, qd_);
  }
  Eigen::Vector3d do_tip_position(const Vector& q) override { return model_.tip_position(q); }
  Matrix do_tip_jacobian(const Vector& q) override { return model_.tip_jacobian(q); }

 private:
  static std::string format(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
  }

  analytic::EquationsOfMotion closed(const Vector& q, const Vector& qd) const {
    return formulation_ == Formulation::handout ? analytic::handout_printed(arm(), q, qd)
                                                : analytic::closed_form(arm(), q, qd);
  }

  Vector accel(const Vector& q, const Vector& qd, const Vector& tau) {
    switch (formulation_) {
      case Formulation::lagrange: return model_.forward_dynamics(q, qd, tau);
      case Formulation::fast: return fast_.forward(q, qd, tau);
      case Formulation::rnea: return analytic::newton_euler_forward(arm(), q, qd, tau);
      default: {
        const analytic::EquationsOfMotion e = closed(q, qd);
        return e.M.ldlt().solve(tau - e.h - e.G - model_.damping_torque(qd));
      }
    }
  }

  Lagrangian model_;
  analytic::FastDynamics fast_;  // workspace reused by every call: one per engine
  std::string variant_;
  Formulation formulation_ = Formulation::lagrange;
  Integrator integrator_ = Integrator::rkf78;
  double abs_tol_ = kDefaultTolerance, rel_tol_ = kDefaultTolerance;
  int substeps_ = 1;
  Vector q_, qd_;
};

class AnalyticPlugin final : public Plugin {
 public:
  std::vector<EngineEntry> engines() const override {
    return {{"analytic",
             "lagrange",
             {"lagrange", "euler", "rk4", "rnea", "closed", "handout"},
             "crossdyn's analytic Lagrangian model (the reference)"}};
  }
  std::unique_ptr<Engine> create(const std::string&, const Arm& arm,
                                 const EngineConfig& config) const override {
    return std::make_unique<AnalyticEngine>(arm, config);
  }
};

}  // namespace
}  // namespace crossdyn

CROSSDYN_DEFINE_PLUGIN(crossdyn::AnalyticPlugin)
