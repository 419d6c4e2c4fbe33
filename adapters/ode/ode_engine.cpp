// The Open Dynamics Engine (ODE 0.16, double precision) as a crossdyn engine.
//
// Maximal coordinates: one rigid body per link, its origin at the link's
// centre of mass, chained by hinge joints about world +z. Joint i attaches
// (link i, link i-1), joint 1 attaches (link 1, static world), so that
// dJointGetHingeAngle (body 1 relative to body 2) is q_i and
// dJointAddHingeTorque (pushes body 1 positively) applies tau_i.
//
// Variants:
//   step       dWorldStep: the constraint LCP solved exactly (default)
//   quickstep  dWorldQuickStep: projected SOR Gauss-Seidel, fixed iterations
//
// Options (engine default in brackets, read from a fresh ODE world):
//   erp=E         world error reduction parameter [0.2]
//   cfm=C         world constraint force mixing [1e-10]
//   iterations=N  quickstep only: SOR iterations [20]
//   sor_w=W       quickstep only: SOR over-relaxation [1.3]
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
// (see capabilities()).
//
// ODE reports failures through its error, debug and message handlers, whose
// defaults abort or print. The handlers installed here throw EngineError.
// ODE is compiled as C++ (with unwind tables), so the exception unwinds
// through ODE's frames back to the caller; the engine's state after such an
// exception is not trusted (the engine refuses further steps).
#include <ode/ode.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include "crossdyn/engine.hpp"

#if !defined(dDOUBLE) || defined(dSINGLE)
#error "crossdyn's ODE adapter needs ODE's double-precision headers (dDOUBLE)"
#endif

namespace crossdyn {
namespace {

using Vector = Eigen::VectorXd;

// ---------------------------------------------------------------------------
// Error handling and one-time initialisation.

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

std::string format_number(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  // Shortest form that reads back the same, for the settings table.
  for (int digits = 1; digits <= 17; ++digits) {
    char shorter[40];
    std::snprintf(shorter, sizeof shorter, "%.*g", digits, x);
    if (std::strtod(shorter, nullptr) == x) return shorter;
  }
  return buf;
}

// The library's version: ode/version.h of the headers compiled against
// (ODE has no run-time version call); pkg-config's at configure time as a
// fallback.
std::string ode_version() {
#if defined(dODE_VERSION)
  return dODE_VERSION;
#elif defined(CROSSDYN_ODE_PKG_VERSION)
  return CROSSDYN_ODE_PKG_VERSION;
#else
  return "0.16.x";
#endif
}

// dInitODE2 once per process, handlers installed first. The check of the
// library's precision happens here too: headers and library must agree.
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

// ---------------------------------------------------------------------------
// RAII. Destruction order matters: joints and bodies belong to the world, so
// they go first (members are declared world, bodies, joint group).

struct WorldDeleter {
  void operator()(dxWorld* w) const { dWorldDestroy(w); }
};
using World = std::unique_ptr<dxWorld, WorldDeleter>;

struct BodyDeleter {
  void operator()(dxBody* b) const { dBodyDestroy(b); }
};
using Body = std::unique_ptr<dxBody, BodyDeleter>;

// The hinges are created in this group and destroyed with it
// (dJointDestroy ignores a joint that belongs to a group).
struct JointGroupDeleter {
  void operator()(dxJointGroup* g) const { dJointGroupDestroy(g); }
};
using JointGroup = std::unique_ptr<dxJointGroup, JointGroupDeleter>;

// A hinge owned by a JointGroup: a typed, non-owning handle.
struct Hinge {
  dJointID id = nullptr;
};

// What ODE does when left alone, read from a fresh world, so the settings
// table reports the library's defaults rather than the documentation's.
struct OdeDefaults {
  double erp = 0.0, cfm = 0.0;
  dVector3 gravity{};
  int iterations = 0;
  double sor_w = 0.0;
  double linear_damping = 0.0, angular_damping = 0.0;
  double max_angular_speed = 0.0;
  int auto_disable = 0;
  int gyroscopic = 0, finite_rotation = 0;

  static OdeDefaults read() {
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
    d.gyroscopic = dBodyGetGyroscopicMode(b.get());
    d.finite_rotation = dBodyGetFiniteRotationMode(b.get());
    return d;
  }
};

const OdeDefaults& ode_defaults() {
  static const OdeDefaults d = OdeDefaults::read();
  return d;
}

// ---------------------------------------------------------------------------
// Planar kinematics of the arm from joint coordinates.

struct LinkState {
  double phi = 0.0;                 // absolute angle q_1 + ... + q_i [rad]
  double omega = 0.0;               // its rate [rad/s]
  std::array<double, 2> joint{};    // joint i position (proximal end) [m]
  std::array<double, 2> com{};      // centre of mass [m]
  std::array<double, 2> com_vel{};  // centre-of-mass velocity [m/s]
};

std::vector<LinkState> link_states(const Arm& arm, const Vector& q, const Vector& qd) {
  std::vector<LinkState> out(arm.links.size());
  double phi = 0.0, omega = 0.0;
  std::array<double, 2> p{0.0, 0.0}, v{0.0, 0.0};  // joint i position, velocity
  for (std::size_t i = 0; i < arm.links.size(); ++i) {
    const double a = arm.links[i].length;
    phi += q[static_cast<Eigen::Index>(i)];
    omega += qd[static_cast<Eigen::Index>(i)];
    const double c = std::cos(phi), s = std::sin(phi);
    LinkState& l = out[i];
    l.phi = phi;
    l.omega = omega;
    l.joint = p;
    // r = (a/2)(c, s); v_c = v_joint + omega z x r = v_joint + omega (-r_y, r_x)
    l.com = {p[0] + 0.5 * a * c, p[1] + 0.5 * a * s};
    l.com_vel = {v[0] - omega * 0.5 * a * s, v[1] + omega * 0.5 * a * c};
    p = {p[0] + a * c, p[1] + a * s};
    v = {v[0] - omega * a * s, v[1] + omega * a * c};
  }
  return out;
}

// ---------------------------------------------------------------------------

enum class Stepper { step, quickstep };

class OdeEngine final : public Engine {
 public:
  OdeEngine(const Arm& arm, const EngineConfig& config) : Engine(arm, config), variant_(config.variant) {
    require_planar(arm, "ode (this adapter version)");
    init_ode_once();
    const OdeDefaults& d = ode_defaults();
    if (variant_ == "quickstep")
      stepper_ = Stepper::quickstep;
    else if (variant_ != "step")
      throw InputError("ode: unknown variant '" + variant_ + "' (use step or quickstep)");

    OptionReader options("ode", config.options);
    erp_ = options.number("erp", d.erp);
    cfm_ = options.number("cfm", d.cfm);
    if (!(erp_ >= 0.0 && erp_ <= 1.0)) throw InputError("ode: option erp must be in [0, 1]");
    if (!(cfm_ >= 0.0)) throw InputError("ode: option cfm must be >= 0");
    iterations_ = d.iterations;
    sor_w_ = d.sor_w;
    if (stepper_ == Stepper::quickstep) {
      iterations_ = options.integer("iterations", d.iterations);
      sor_w_ = options.number("sor_w", d.sor_w);
      if (iterations_ < 1) throw InputError("ode: option iterations must be >= 1");
      if (!(sor_w_ > 0.0 && sor_w_ < 2.0)) throw InputError("ode: option sor_w must be in (0, 2)");
    } else {
      for (const char* key : {"iterations", "sor_w"})
        if (config.options.count(key))
          throw InputError(std::string("ode: option ") + key + " applies to ode:quickstep only");
    }
    options.finish();

    build();
    q_ref_ = Vector::Zero(dof());
  }

  EngineInfo info() const override {
    const OdeDefaults& d = ode_defaults();
    EngineInfo i;
    i.name = "ode";
    i.variant = variant_;
    i.library = "Open Dynamics Engine";
    i.version = ode_version();
    i.precision = "float64";
    i.coordinates = "maximal";
    if (stepper_ == Stepper::step)
      i.integrator = "semi-implicit Euler, velocity-level constraints, exact LCP (dWorldStep)";
    else
      i.integrator = "semi-implicit Euler, velocity-level constraints, SOR-LCP " +
                     std::to_string(iterations_) + " iterations (dWorldQuickStep)";
    i.integrator_order = 1;
    auto num = format_number;
    i.settings = {
        {"erp", num(erp_), num(d.erp), "world error reduction: fraction of joint error corrected per step"},
        {"cfm", num(cfm_), num(d.cfm),
         "world constraint force mixing: softens joints, biases accelerations ~CFM/dt"},
        {"gravity", num(arm().gravity[0]) + "," + num(arm().gravity[1]) + "," + num(arm().gravity[2]),
         num(d.gravity[0]) + "," + num(d.gravity[1]) + "," + num(d.gravity[2]), "from the model"},
        {"linear_damping", num(0.0), num(d.linear_damping), "world and body damping kept off"},
        {"angular_damping", num(0.0), num(d.angular_damping), "world and body damping kept off"},
        {"joint_damping", arm().has_damping() ? "hinge torque -d*qd" : "none (model has none)", "none",
         "model joint damping applied as explicit hinge torque -d_i*qd_i, qd at the start of the step"},
        {"auto_disable", "0", std::to_string(d.auto_disable), "bodies never put to sleep"},
        {"max_angular_speed", num(dInfinity), num(d.max_angular_speed), "no clamp on body angular speed"},
        {"gyroscopic_mode", "1", std::to_string(d.gyroscopic),
         "implicit gyroscopic term (w x Iw = 0 for planar motion about a principal axis)"},
        {"finite_rotation_mode", "0", std::to_string(d.finite_rotation),
         "infinitesimal rotation update (exact for rotation about a fixed axis)"},
        {"energy", "body states", "body states",
         "T = sum 1/2 m v^2 + 1/2 w.I w, U = -sum m g.p from body positions/velocities, not joint "
         "coordinates"},
    };
    if (stepper_ == Stepper::quickstep) {
      i.settings.push_back({"iterations", std::to_string(iterations_), std::to_string(d.iterations),
                            "dWorldQuickStep SOR iterations per step"});
      i.settings.push_back({"sor_w", num(sor_w_), num(d.sor_w), "dWorldQuickStep over-relaxation"});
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
                "from body states (T = sum 1/2 m v^2 + 1/2 w.I w, U = -sum m g.p), not joint coordinates"};
    c.joint_separation = {Support::native,
                          "largest |dJointGetHingeAnchor - dJointGetHingeAnchor2| over the hinges [m]"};
    c.tip_position = c.tip_jacobian = {Support::none, "not built yet for ABI 3 in this adapter"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override {
    if (!broken_.empty()) {
      // A step that threw may have left ODE's step memory in use: start over
      // from a fresh world rather than trust it.
      hinges_.clear();
      group_.reset();
      bodies_.clear();
      world_.reset();
      build();
      broken_.clear();
    }
    const std::vector<LinkState> links = link_states(arm(), q, qd);
    for (std::size_t i = 0; i < links.size(); ++i) {
      const LinkState& l = links[i];
      dBodyID b = bodies_[i].get();
      dBodySetPosition(b, l.com[0], l.com[1], 0.0);
      const dQuaternion rot{std::cos(0.5 * l.phi), 0.0, 0.0, std::sin(0.5 * l.phi)};  // (w, x, y, z)
      dBodySetQuaternion(b, rot);
      dBodySetLinearVel(b, l.com_vel[0], l.com_vel[1], 0.0);
      dBodySetAngularVel(b, 0.0, 0.0, l.omega);
      dBodySetForce(b, 0.0, 0.0, 0.0);
      dBodySetTorque(b, 0.0, 0.0, 0.0);
      dBodyEnable(b);
    }
    q_ref_ = q;
    rand_seed_ = kRandSeed;
    unwrap();
  }

  Vector do_q() const override { return q_ref_; }

  Vector do_qd() const override {
    Vector qd(dof());
    for (int i = 0; i < dof(); ++i) qd[i] = dJointGetHingeAngleRate(hinges_[static_cast<std::size_t>(i)].id);
    return qd;
  }

  void do_step(const Vector& tau) override {
    if (!broken_.empty()) throw EngineError("ode: an earlier step failed (" + broken_ + "); set_state first");
    try {
      for (int i = 0; i < dof(); ++i) {
        const dJointID j = hinges_[static_cast<std::size_t>(i)].id;
        const double damping = arm().links[static_cast<std::size_t>(i)].damping;
        double torque = tau[i];
        if (damping != 0.0) torque -= damping * dJointGetHingeAngleRate(j);
        dJointAddHingeTorque(j, torque);
      }
      int ok = 0;
      if (stepper_ == Stepper::step)
        ok = dWorldStep(world_.get(), dt());
      else {
        // dWorldQuickStep reorders its constraints at random with ODE's one
        // process-wide generator (dRandInt): give each engine its own seed
        // so a trajectory depends only on its own history. The lock keeps
        // engines on other threads off the generator meanwhile.
        static std::mutex rand_mutex;
        const std::lock_guard<std::mutex> lock(rand_mutex);
        dRandSetSeed(rand_seed_);
        ok = dWorldQuickStep(world_.get(), dt());
        rand_seed_ = dRandGetSeed();
      }
      if (!ok) throw EngineError("ode: the step ran out of memory");
      unwrap();
      if (!q_ref_.allFinite() || !do_qd().allFinite()) throw EngineError("ode: the state diverged");
    } catch (const EngineError& e) {
      broken_ = e.what();
      throw;
    }
  }

  Energy do_energy() override {
    Energy e;
    const auto& g = arm().gravity;
    for (const Body& body : bodies_) {
      dBodyID b = body.get();
      dMass m;
      dBodyGetMass(b, &m);
      const dReal* p = dBodyGetPosition(b);
      const dReal* v = dBodyGetLinearVel(b);
      const dReal* w = dBodyGetAngularVel(b);
      const dReal* R = dBodyGetRotation(b);  // 3x4 row-major
      // Body-frame angular velocity wb = R^T w; rotational T = 1/2 wb.I wb.
      double wb[3];
      for (int c = 0; c < 3; ++c) wb[c] = R[0 * 4 + c] * w[0] + R[1 * 4 + c] * w[1] + R[2 * 4 + c] * w[2];
      double rot = 0.0;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) rot += wb[r] * m.I[r * 4 + c] * wb[c];
      e.kinetic += 0.5 * m.mass * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]) + 0.5 * rot;
      e.potential -= m.mass * (g[0] * p[0] + g[1] * p[1] + g[2] * p[2]);
    }
    return e;
  }

  double do_joint_separation() override {
    double worst = 0.0;
    for (const Hinge& h : hinges_) {
      dVector3 a1, a2;
      dJointGetHingeAnchor(h.id, a1);
      dJointGetHingeAnchor2(h.id, a2);
      worst =
          std::max(worst, std::sqrt((a1[0] - a2[0]) * (a1[0] - a2[0]) + (a1[1] - a2[1]) * (a1[1] - a2[1]) +
                                    (a1[2] - a2[2]) * (a1[2] - a2[2])));
    }
    return worst;
  }

 private:
  // The arm at q = 0: every body's origin at its link's centre of mass on
  // the x axis, identity rotation; each hinge's zero angle is captured here.
  void build() {
    world_.reset(dWorldCreate());
    dWorldID w = world_.get();
    dWorldSetGravity(w, arm().gravity[0], arm().gravity[1], arm().gravity[2]);
    dWorldSetERP(w, erp_);
    dWorldSetCFM(w, cfm_);
    dWorldSetDamping(w, 0.0, 0.0);
    dWorldSetAutoDisableFlag(w, 0);
    dWorldSetMaxAngularSpeed(w, dInfinity);
    dWorldSetQuickStepNumIterations(w, iterations_);
    dWorldSetQuickStepW(w, sor_w_);

    group_.reset(dJointGroupCreate(0));
    double x = 0.0;  // joint i on the x axis
    for (const Link& link : arm().links) {
      Body body(dBodyCreate(w));
      dBodyID b = body.get();
      dMass m;
      dMassSetBoxTotal(&m, link.mass, link.length, link.width, link.height);
      dBodySetMass(b, &m);
      dBodySetPosition(b, x + 0.5 * link.length, 0.0, 0.0);
      dBodySetAutoDisableFlag(b, 0);
      dBodySetDamping(b, 0.0, 0.0);
      dBodySetMaxAngularSpeed(b, dInfinity);
      dBodySetGyroscopicMode(b, 1);
      dBodySetFiniteRotationMode(b, 0);

      Hinge h{dJointCreateHinge(w, group_.get())};
      dJointAttach(h.id, b, bodies_.empty() ? nullptr : bodies_.back().get());  // (child, parent)
      dJointSetHingeAnchor(h.id, x, 0.0, 0.0);
      dJointSetHingeAxis(h.id, 0.0, 0.0, 1.0);
      hinges_.push_back(h);
      bodies_.push_back(std::move(body));
      x += link.length;
    }
  }

  // ODE's hinge angle lies in (-pi, pi]: keep q continuous by taking the
  // 2 pi branch nearest the previous value.
  void unwrap() {
    for (int i = 0; i < dof(); ++i) {
      const double angle = dJointGetHingeAngle(hinges_[static_cast<std::size_t>(i)].id);
      q_ref_[i] += std::remainder(angle - q_ref_[i], 2.0 * std::numbers::pi);
    }
  }

  std::string variant_;
  Stepper stepper_ = Stepper::step;
  double erp_ = 0.0, cfm_ = 0.0, sor_w_ = 0.0;
  int iterations_ = 0;

  // Declaration order is destruction order reversed: the joint group and the
  // bodies go before the world that owns them.
  World world_;
  std::vector<Body> bodies_;
  JointGroup group_;
  std::vector<Hinge> hinges_;

  static constexpr unsigned long kRandSeed = 0;  // ODE's own initial seed
  unsigned long rand_seed_ = kRandSeed;          // quickstep's generator state

  Vector q_ref_;        // unwrapped joint angles [rad]
  std::string broken_;  // why the last step failed, empty if it did not
};

class OdePlugin final : public Plugin {
 public:
  std::vector<EngineEntry> engines() const override {
    return {
        {"ode", "step", {"step", "quickstep"}, "Open Dynamics Engine, maximal coordinates, hinge joints"}};
  }
  std::unique_ptr<Engine> create(const std::string&, const Arm& arm,
                                 const EngineConfig& config) const override {
    return std::make_unique<OdeEngine>(arm, config);
  }
};

}  // namespace
}  // namespace crossdyn

CROSSDYN_DEFINE_PLUGIN(crossdyn::OdePlugin)
