// A test engine whose motion and energy are prescribed in closed form
// (tests/harness/prescribed.hpp), so that every trajectory metric the
// harness computes from it has a value known by hand. It integrates
// nothing: the state at step k is a formula of t = k dt. Never installed;
// tests load it through CROSSDYN_PLUGIN_PATH.
#include <cmath>

#include "crossdyn/engine.hpp"
#include "harness/prescribed.hpp"

namespace {

namespace p = crossdyn::testing::prescribed;
using crossdyn::Arm;
using crossdyn::Capability;
using crossdyn::EngineConfig;
using crossdyn::Support;
using Vector = Eigen::VectorXd;

class PrescribedEngine final : public crossdyn::Engine {
 public:
  PrescribedEngine(const Arm& arm, const EngineConfig& config)
      : Engine(arm, config), variant_(config.variant) {
    crossdyn::require_planar(arm, "prescribed");  // the closed forms are for the planar arm
    if (arm.dof() < 2)
      throw crossdyn::InputError("prescribed: needs at least 2 joints (q2 carries the offset)");
    crossdyn::OptionReader(info().id(), config.options).finish();
    q0_ = qd0_ = Vector::Zero(arm.dof());
  }
  crossdyn::EngineInfo info() const override {
    crossdyn::EngineInfo i;
    i.name = "prescribed";
    i.variant = variant_;
    i.library = "test plugin";
    i.version = "0";
    i.precision = "float64";
    i.coordinates = "reduced";
    i.integrator = "none (closed-form motion)";
    i.integrator_order = p::kDeclaredOrder;
    i.matched_integrator = "euler";
    return i;
  }
  crossdyn::Capabilities capabilities() const override {
    const Capability none{Support::none, "test plugin: prescribed motion only"};
    const Capability closed_form{Support::native, "prescribed in closed form"};
    crossdyn::Capabilities c;
    c.inverse_dynamics = c.forward_dynamics = c.mass_matrix = c.bias = c.joint_separation = c.tip_position =
        c.tip_jacobian = none;
    c.energy = variant_ == "spin" ? Capability{Support::none, "spin: left to the harness (analytic energy)"}
                                  : closed_form;
    if (variant_ == "trajectory") c.joint_separation = closed_form;
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override {
    q0_ = q, qd0_ = qd;
    k_ = 0;
    work_ = 0.0;
  }
  Vector do_q() const override {
    Vector q = true_q(time());
    // trajectory and driven report joint 1 in (−π, π], as maximal-coordinate
    // engines do, and joint 2 in [0, 2π): its negative offset reads as just
    // under 2π. The harness must compare angles modulo 2π, both ways.
    if (variant_ == "trajectory" || variant_ == "driven") {
      q[0] = std::remainder(q[0], 2.0 * M_PI);
      q[1] -= 2.0 * M_PI * std::floor(q[1] / (2.0 * M_PI));
    }
    return q;
  }
  Vector do_qd() const override {
    const double t = time();
    Vector qd = qd0_;
    if (variant_ == "trajectory" || variant_ == "driven") qd[1] += p::offset_rate(t);
    if (variant_ == "spin") qd *= 1.0 - p::kMu * t;
    if (variant_ == "sweep") qd[1] -= p::sweep_rate(dt());
    return qd;
  }
  void do_step(const Vector& tau) override {
    // The work the held torque does on the prescribed motion over this step.
    work_ += tau.dot(true_q(time() + dt()) - true_q(time()));
    ++k_;
  }
  crossdyn::Energy do_energy() override {
    const double t = time();
    if (variant_ == "trajectory")
      return {p::kKinetic0 + p::kBeta * t * t, p::kPotential0 - 2.0 * p::kBeta * p::kPeak * t};
    if (variant_ == "driven") return {p::kKinetic0 + work_ + p::kRho * t, p::kPotential0};
    return {p::kKinetic0, p::kPotential0};  // sweep: constant
  }
  double do_joint_separation() override { return p::kSeparationRate * time(); }

 private:
  double time() const { return static_cast<double>(k_) * dt(); }
  // The motion before any wrapping [rad].
  Vector true_q(double t) const {
    Vector q = q0_ + qd0_ * t;
    if (variant_ == "trajectory" || variant_ == "driven") q[1] += p::offset(t);
    if (variant_ == "sweep") q[1] -= p::sweep_rate(dt()) * t;
    return q;
  }

  std::string variant_;
  Vector q0_, qd0_;
  long k_ = 0;         // steps since set_state
  double work_ = 0.0;  // [J] since set_state
};

class PrescribedPlugin final : public crossdyn::Plugin {
 public:
  std::vector<crossdyn::EngineEntry> engines() const override {
    return {{"prescribed",
             "trajectory",
             {"trajectory", "driven", "spin", "sweep"},
             "closed-form motion and energy (tests of the metrics)"}};
  }
  std::unique_ptr<crossdyn::Engine> create(const std::string&, const Arm& arm,
                                           const EngineConfig& config) const override {
    return std::make_unique<PrescribedEngine>(arm, config);
  }
};

}  // namespace

CROSSDYN_DEFINE_PLUGIN(PrescribedPlugin)
