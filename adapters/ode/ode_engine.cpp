// The Open Dynamics Engine (ODE 0.16, double precision) as a crossdyn engine.
//
// Maximal coordinates: one rigid body per link, its origin at the link's
// centre of mass, chained by hinges about each joint's axis, planar or
// spatial (ode_arm.hpp: built at q = 0, then posed by the contract's frames,
// frames.hpp). Joint i attaches (link i, link i-1), joint 1 attaches
// (link 1, static world), so that dJointGetHingeAngle (body 1 relative to
// body 2) is q_i and dJointAddHingeTorque (pushes body 1 positively) applies
// tau_i, whatever the axis.
//
// Variants:
//   step       dWorldStep: the constraint LCP solved exactly (default)
//   quickstep  dWorldQuickStep: projected SOR Gauss-Seidel, fixed iterations
//
// Options (engine default in brackets, read from a fresh ODE world):
//   erp=E          world error reduction parameter [0.2]
//   cfm=C          world constraint force mixing [1e-10]
//   gyroscopic=0|1 every body's gyroscopic mode [1]
//   iterations=N   quickstep only: SOR iterations [20]
//   sor_w=W        quickstep only: SOR over-relaxation [1.3]
//
// dWorldQuickStep reorders constraints at random using ODE's process-wide
// generator; each engine keeps its own seed (reset to 0 by set_state) and
// swaps it in around its steps, so runs are reproducible whatever else ran
// in the process (a mutex guards the global generator across threads).
//
// Joint damping of the model (d_i) is applied as an explicit hinge torque
// -d_i qd_i evaluated at the start of each step; ODE's own world and body
// damping stay at 0. Energy is computed from the body states (positions,
// rotations, velocities), not from joint coordinates, so it includes any
// joint separation. Inverse and forward dynamics, M and bias are not offered
// (see capabilities()). Tip position and Jacobian pose a second ODE world at
// the q asked for, so the stepping state is never touched.
//
// ODE's error handlers throw EngineError (ode_support.hpp); after a step
// that threw, the engine refuses further steps until set_state rebuilds it.
#include <cmath>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include "crossdyn/engine.hpp"
#include "frames.hpp"
#include "ode_arm.hpp"
#include "ode_support.hpp"

namespace crossdyn {
namespace {

using Vector = Eigen::VectorXd;
using ode::format_number;
using ode::ode_defaults;
using ode::OdeDefaults;

enum class Stepper { step, quickstep };

class OdeEngine final : public Engine {
 public:
  OdeEngine(const Arm& arm, const EngineConfig& config) : Engine(arm, config), variant_(config.variant) {
    ode::init_ode_once();
    const OdeDefaults& d = ode_defaults();
    if (variant_ == "quickstep")
      stepper_ = Stepper::quickstep;
    else if (variant_ != "step")
      throw InputError("ode: unknown variant '" + variant_ + "' (use step or quickstep)");

    OptionReader options("ode", config.options);
    settings_.erp = options.number("erp", d.erp);
    settings_.cfm = options.number("cfm", d.cfm);
    if (!(settings_.erp >= 0.0 && settings_.erp <= 1.0))
      throw InputError("ode: option erp must be in [0, 1]");
    if (!(settings_.cfm >= 0.0)) throw InputError("ode: option cfm must be >= 0");
    const int gyroscopic = options.integer("gyroscopic", d.gyroscopic);
    if (gyroscopic != 0 && gyroscopic != 1) throw InputError("ode: option gyroscopic must be 0 or 1");
    settings_.gyroscopic = gyroscopic == 1;
    settings_.iterations = d.iterations;
    settings_.sor_w = d.sor_w;
    if (stepper_ == Stepper::quickstep) {
      settings_.iterations = options.integer("iterations", d.iterations);
      settings_.sor_w = options.number("sor_w", d.sor_w);
      if (settings_.iterations < 1) throw InputError("ode: option iterations must be >= 1");
      if (!(settings_.sor_w > 0.0 && settings_.sor_w < 2.0))
        throw InputError("ode: option sor_w must be in (0, 2)");
    } else {
      for (const char* key : {"iterations", "sor_w"})
        if (config.options.count(key))
          throw InputError(std::string("ode: option ") + key + " applies to ode:quickstep only");
    }
    options.finish();

    sim_ = std::make_unique<ode::OdeArm>(arm, settings_);
    q_ref_ = Vector::Zero(dof());
  }

  EngineInfo info() const override {
    const OdeDefaults& d = ode_defaults();
    EngineInfo i;
    i.name = "ode";
    i.variant = variant_;
    i.library = "Open Dynamics Engine";
    i.version = ode::ode_version();
    i.version_source = "build";  // ODE 0.16 has no run-time version call (dGetConfiguration has none)
    i.precision = "float64";
    i.coordinates = "maximal";
    if (stepper_ == Stepper::step)
      i.integrator = "semi-implicit Euler, velocity-level constraints, exact LCP (dWorldStep)";
    else
      i.integrator = "semi-implicit Euler, velocity-level constraints, SOR-LCP " +
                     std::to_string(settings_.iterations) + " iterations (dWorldQuickStep)";
    i.integrator_order = 1;
    auto num = format_number;
    i.settings = {
        {"erp", num(settings_.erp), num(d.erp),
         "world error reduction: fraction of joint error corrected per step"},
        {"cfm", num(settings_.cfm), num(d.cfm),
         "world constraint force mixing: softens joints, biases accelerations ~CFM/dt"},
        {"gravity", num(arm().gravity[0]) + "," + num(arm().gravity[1]) + "," + num(arm().gravity[2]),
         num(d.gravity[0]) + "," + num(d.gravity[1]) + "," + num(d.gravity[2]), "from the model"},
        {"linear_damping", num(0.0), num(d.linear_damping), "world and body damping kept off"},
        {"angular_damping", num(0.0), num(d.angular_damping), "world and body damping kept off"},
        {"joint_damping", arm().has_damping() ? "hinge torque -d*qd" : "none", "none",
         "the model's joint damping (none here if the model has none) applied as an explicit hinge torque "
         "-d_i*qd_i, qd at the start of the step"},
        {"auto_disable", "0", std::to_string(d.auto_disable), "bodies never put to sleep"},
        {"max_angular_speed", num(dInfinity), num(d.max_angular_speed), "no clamp on body angular speed"},
        {"gyroscopic_mode", settings_.gyroscopic ? "1" : "0", std::to_string(d.gyroscopic),
         "per body (ODE 0.16 has no world-level switch). On: ODE adds Lacoursiere's implicit gyroscopic "
         "torque (I (I - h[L]x)^-1 - 1) L/h, -w x Iw to first order, zero for a body turning about a "
         "principal axis (planar arms). Off drops -w x Iw: on arm3d's zero-gravity spin (2 s, dt 1e-4, "
         "ode:step) on gives energy drift 5.7e-6 and L.z1 drift 8.3e-6, both first order in dt; off "
         "gives 1.1e-7 and 3.9e-3, the joints 0.18 rad off the exact motion at any dt (docs/engines.md)"},
        {"finite_rotation_mode", "0", std::to_string(d.finite_rotation),
         "first-order quaternion update q += h/2 w q, then normalised"},
        {"energy", "body states", "body states",
         "T = sum 1/2 m v^2 + 1/2 w.(R I R^T) w, U = -sum m g.x from body positions/velocities, not joint "
         "coordinates"},
    };
    if (stepper_ == Stepper::quickstep) {
      i.settings.push_back({"iterations", std::to_string(settings_.iterations), std::to_string(d.iterations),
                            "dWorldQuickStep SOR iterations per step"});
      i.settings.push_back({"sor_w", num(settings_.sor_w), num(d.sor_w), "dWorldQuickStep over-relaxation"});
      i.settings.push_back({"random_seed", "0 at set_state, per engine", "process-wide, shared",
                            "seed of the random constraint reordering (dRandSetSeed around each quickstep)"});
    }
    return i;
  }

  Capabilities capabilities() const override {
    Capabilities c;
    const std::string why =
        "ODE enforces joints at velocity level, so one step's velocity change is not the arm's "
        "acceleration once joints move (CFM also biases accelerations by about CFM/dt); validate ODE "
        "through trajectories and energy";
    c.inverse_dynamics = {Support::none, why};
    c.forward_dynamics = {Support::none, why};
    c.mass_matrix = {Support::none, "maximal coordinates: ODE forms no joint-space mass matrix; " + why};
    c.bias = {Support::none, why};
    c.energy = {Support::native,
                "from body states (T = sum 1/2 m v^2 + 1/2 w.(R I R^T) w, U = -sum m g.x), not joint "
                "coordinates"};
    c.joint_separation = {Support::native,
                          "largest |dJointGetHingeAnchor - dJointGetHingeAnchor2| over the hinges [m]"};
    c.tip_position = {Support::derived,
                      "bodies posed at q in a second ODE world; dBodyGetRelPointPos of the last body at "
                      "(a_N/2, 0, 0)"};
    c.tip_jacobian = {Support::derived,
                      "bodies posed at q in a second ODE world; column j = (z_j x (p_tip - p_j), z_j) with "
                      "p_j = dJointGetHingeAnchor, z_j = dJointGetHingeAxis (ODE's hinge geometry carried "
                      "by the posed bodies) and p_tip from dBodyGetRelPointPos"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override {
    // A step that threw may have left ODE's step memory in use: start over
    // from a fresh world rather than trust it.
    if (!broken_.empty()) {
      sim_.reset();
      sim_ = std::make_unique<ode::OdeArm>(arm(), settings_);
      broken_.clear();
    }
    sim_->pose(ode::link_frames(arm(), q, qd));
    q_ref_ = q;
    rand_seed_ = kRandSeed;
    unwrap();
  }

  Vector do_q() const override { return q_ref_; }

  Vector do_qd() const override {
    Vector qd(dof());
    for (int i = 0; i < dof(); ++i) qd[i] = sim_->hinge_rate(i);
    return qd;
  }

  void do_step(const Vector& tau) override {
    if (!broken_.empty()) throw EngineError("ode: an earlier step failed (" + broken_ + "); set_state first");
    try {
      for (int i = 0; i < dof(); ++i) {
        const double damping = arm().links[static_cast<std::size_t>(i)].damping;
        double torque = tau[i];
        if (damping != 0.0) torque -= damping * sim_->hinge_rate(i);
        sim_->add_hinge_torque(i, torque);
      }
      int ok = 0;
      if (stepper_ == Stepper::step)
        ok = dWorldStep(sim_->world(), dt());
      else {
        // dWorldQuickStep reorders its constraints at random with ODE's one
        // process-wide generator (dRandInt): give each engine its own seed
        // so a trajectory depends only on its own history. The lock keeps
        // engines on other threads off the generator meanwhile.
        static std::mutex rand_mutex;
        const std::lock_guard<std::mutex> lock(rand_mutex);
        dRandSetSeed(rand_seed_);
        ok = dWorldQuickStep(sim_->world(), dt());
        rand_seed_ = dRandGetSeed();
      }
      if (!ok) throw EngineError("ode: the step ran out of memory");
      unwrap();
      // Rates read in place: do_qd() would allocate a vector per step (bench/run_all.sh).
      bool finite = q_ref_.allFinite();
      for (int i = 0; i < dof() && finite; ++i) finite = std::isfinite(sim_->hinge_rate(i));
      if (!finite) throw EngineError("ode: the state diverged");
    } catch (const EngineError& e) {
      broken_ = e.what();
      throw;
    }
  }

  Energy do_energy() override { return sim_->energy(arm().gravity); }
  double do_joint_separation() override { return sim_->joint_separation(); }

  Eigen::Vector3d do_tip_position(const Vector& q) override { return posed_query(q).tip(); }
  Matrix do_tip_jacobian(const Vector& q) override { return posed_query(q).tip_jacobian(); }

 private:
  // The query world (built on first use) with its bodies at q, at rest.
  const ode::OdeArm& posed_query(const Vector& q) {
    if (!query_) query_ = std::make_unique<ode::OdeArm>(arm(), settings_);
    query_->pose(ode::link_frames(arm(), q, Vector::Zero(dof())));
    return *query_;
  }

  // ODE's hinge angle lies in (-pi, pi]: keep q continuous by taking the
  // 2 pi branch nearest the previous value.
  void unwrap() {
    for (int i = 0; i < dof(); ++i) {
      // remainder(x, 2 pi) is x itself for |x| <= pi (the quotient rounds to
      // 0, half to even): skip the libm call on the usual small step.
      const double turn = sim_->hinge_angle(i) - q_ref_[i];
      q_ref_[i] += std::abs(turn) <= std::numbers::pi ? turn : std::remainder(turn, 2.0 * std::numbers::pi);
    }
  }

  std::string variant_;
  Stepper stepper_ = Stepper::step;
  ode::WorldSettings settings_;

  std::unique_ptr<ode::OdeArm> sim_;    // the stepping world
  std::unique_ptr<ode::OdeArm> query_;  // posed for tip queries only, never stepped

  static constexpr unsigned long kRandSeed = 0;  // ODE's own initial seed
  unsigned long rand_seed_ = kRandSeed;          // quickstep's generator state

  Vector q_ref_;        // unwrapped joint angles [rad]
  std::string broken_;  // why the last step failed, empty if it did not
};

class OdePlugin final : public Plugin {
 public:
  std::vector<EngineEntry> engines() const override {
    return {{"ode",
             "step",
             {"step", "quickstep"},
             "Open Dynamics Engine, maximal coordinates, hinge joints (planar and spatial arms)"}};
  }
  std::unique_ptr<Engine> create(const std::string&, const Arm& arm,
                                 const EngineConfig& config) const override {
    return std::make_unique<OdeEngine>(arm, config);
  }
};

}  // namespace
}  // namespace crossdyn

CROSSDYN_DEFINE_PLUGIN(crossdyn::OdePlugin)
