// The adapter contract: what one physics engine offers crossdyn.
//
// Every engine, the analytic reference included, is an `Engine`. The public
// methods are non-virtual: they check sizes, finiteness and capability once,
// here, and then call the adapter's protected `do_*` hooks, so every adapter
// refuses bad input the same way (the conformance suite checks it).
//
// Units: q [rad], qd [rad/s], qdd [rad/s²], tau [N·m], energies [J],
// lengths [m], dt [s]. Vectors have dimension arm.dof(), joint order base to
// tip. Joint coordinates and frames follow include/crossdyn/arm.hpp; points,
// Jacobians and vectors are expressed in the world frame.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "crossdyn/arm.hpp"

namespace crossdyn {

// Bad input from a user: a file, a value, a size (CLI exit status 2).
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The engine cannot honestly do what was asked (CLI exit status 2).
struct Unsupported : std::runtime_error {
  using std::runtime_error::runtime_error;
};
// The engine itself failed (an error callback fired, a step diverged).
struct EngineError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// How an engine offers one quantity.
enum class Support {
  native,   // computed by the engine's own routine for it
  derived,  // computed exactly from other engine routines (say how in `how`)
  none,     // not offered; `how` says why
};

inline const char* to_string(Support s) {
  switch (s) {
    case Support::native: return "native";
    case Support::derived: return "derived";
    case Support::none: return "none";
  }
  return "?";
}

struct Capability {
  Support support = Support::none;
  std::string how;  // for derived: the method; for none: the reason
  bool offered() const { return support != Support::none; }
};

struct Capabilities {
  Capability inverse_dynamics;  // tau(q, qd, qdd), damping included
  Capability forward_dynamics;  // qdd(q, qd, tau), damping included
  Capability mass_matrix;       // M(q)
  Capability bias;              // C(q, qd) qd + G(q), damping excluded
  Capability energy;            // T and U of the current state
  Capability joint_separation;  // largest joint-anchor gap (maximal coords)
  Capability tip_position;      // p_{N+1}(q), the tip of the last link
  Capability tip_jacobian;      // 6 x N geometric Jacobian of the tip
};

// One setting that changes the physics, for the defaults audit.
struct Setting {
  std::string name;            // e.g. "linear_damping"
  std::string value;           // what crossdyn used
  std::string engine_default;  // what the engine does if left alone
  std::string note;            // why crossdyn changed it, or what it means
  // Decided by value, not spelling: the two are split at blanks, and tokens
  // that both read as numbers compare as numbers ("0 0 0" equals "0" when
  // every value token equals the one default token; "1e-10" equals "1.0e-10").
  bool overridden() const { return !same_value(value, engine_default); }

  static bool same_value(const std::string& a, const std::string& b) {
    const std::vector<std::string> x = tokens(a), y = tokens(b);
    if (x.empty() || y.empty()) return x.empty() && y.empty();
    if (x.size() != y.size() && x.size() != 1 && y.size() != 1) return false;
    const std::size_t n = std::max(x.size(), y.size());  // a single token stands for every entry
    for (std::size_t i = 0; i < n; ++i)
      if (!same_token(x[x.size() == 1 ? 0 : i], y[y.size() == 1 ? 0 : i])) return false;
    return true;
  }

 private:
  static std::vector<std::string> tokens(const std::string& s) {
    std::istringstream in(s);
    std::vector<std::string> t;
    for (std::string w; in >> w;) t.push_back(w);
    return t;
  }
  static bool same_token(const std::string& a, const std::string& b) {
    if (a == b) return true;
    char* end_a = nullptr;
    char* end_b = nullptr;
    const double x = std::strtod(a.c_str(), &end_a), y = std::strtod(b.c_str(), &end_b);
    return end_a != a.c_str() && *end_a == '\0' && end_b != b.c_str() && *end_b == '\0' && x == y;
  }
};

struct EngineInfo {
  std::string name;     // engine name, e.g. "mujoco"
  std::string variant;  // e.g. "rk4"
  std::string library;  // e.g. "MuJoCo"
  std::string version;  // the engine library's version
  // Where `version` comes from: "library" (asked of the loaded library at
  // run time) or "build" (the headers the adapter was compiled against,
  // when the library offers no run-time query).
  std::string version_source = "library";
  std::string precision;     // "float64" or "float32"
  std::string coordinates;   // "reduced" or "maximal"
  std::string integrator;    // e.g. "semi-implicit Euler"
  int integrator_order = 0;  // expected global order of the stepper (1, 4, ...)
  // The analytic integrator that reproduces this engine's stepper exactly
  // ("euler": semi-implicit Euler, "rk4": classic RK4), or empty when none
  // does (velocity-level constraint solvers, implicit schemes). The harness
  // uses it to compare like with like (integrator_matched).
  std::string matched_integrator;
  std::vector<Setting> settings;
  std::string id() const { return name + ":" + variant; }
};

struct Energy {
  double kinetic = 0.0;    // T [J]
  double potential = 0.0;  // U [J], zero at the height of the base
  double total() const { return kinetic + potential; }
};

// What an adapter is built with besides the arm.
struct EngineConfig {
  std::string variant;                         // empty: the engine's default
  double dt = 1e-3;                            // step [s], > 0
  std::map<std::string, std::string> options;  // engine-specific, validated
};

// Reads engine options by name; anything left unread is a typo and
// `finish()` names it. Adapters use it so that no option is ignored silently.
class OptionReader {
 public:
  OptionReader(std::string engine, std::map<std::string, std::string> options)
      : engine_(std::move(engine)), left_(std::move(options)) {}

  double number(const std::string& key, double fallback) {
    auto it = left_.find(key);
    if (it == left_.end()) return fallback;
    const std::string text = it->second;
    left_.erase(it);
    try {
      std::size_t used = 0;
      const double v = std::stod(text, &used);
      if (used == text.size() && std::isfinite(v)) return v;
    } catch (const std::exception&) {
    }
    throw InputError(engine_ + ": option " + key + "='" + text + "' is not a finite number");
  }
  int integer(const std::string& key, int fallback) {
    const double v = number(key, fallback);
    if (v != static_cast<double>(static_cast<int>(v)))
      throw InputError(engine_ + ": option " + key + " must be an integer");
    return static_cast<int>(v);
  }
  std::string text(const std::string& key, const std::string& fallback) {
    auto it = left_.find(key);
    if (it == left_.end()) return fallback;
    std::string v = it->second;
    left_.erase(it);
    return v;
  }
  void finish() const {
    if (left_.empty()) return;
    throw InputError(engine_ + ": unknown option '" + left_.begin()->first + "'");
  }

 private:
  std::string engine_;
  std::map<std::string, std::string> left_;
};

class Engine {
 public:
  using Vector = Eigen::VectorXd;
  using Matrix = Eigen::MatrixXd;

  virtual ~Engine() = default;
  Engine(const Engine&) = delete;
  Engine& operator=(const Engine&) = delete;

  virtual EngineInfo info() const = 0;
  // Fixed for the engine's life: the public methods below ask once, at
  // their first call, and keep the answer (building Capabilities allocates
  // its `how` strings; asking per call cost DART's inverse dynamics 79 ns,
  // bench/run_all.sh). An engine is used from one thread at a time.
  virtual Capabilities capabilities() const = 0;

  int dof() const { return arm_.dof(); }
  double dt() const { return dt_; }
  const Arm& arm() const { return arm_; }

  // State in joint coordinates.
  void set_state(const Vector& q, const Vector& qd) {
    check("set_state", "q", q);
    check("set_state", "qd", qd);
    do_set_state(q, qd);
  }
  Vector q() const { return do_q(); }
  Vector qd() const { return do_qd(); }

  // Advance by dt with joint torques tau held constant over the step.
  void step(const Vector& tau) {
    check("step", "tau", tau);
    do_step(tau);
  }

  // Does not change the engine's state (adapters restore what they touch).
  Vector inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) {
    require(&Capabilities::inverse_dynamics, "inverse dynamics");
    check("inverse_dynamics", "q", q);
    check("inverse_dynamics", "qd", qd);
    check("inverse_dynamics", "qdd", qdd);
    return do_inverse_dynamics(q, qd, qdd);
  }
  Vector forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) {
    require(&Capabilities::forward_dynamics, "forward dynamics");
    check("forward_dynamics", "q", q);
    check("forward_dynamics", "qd", qd);
    check("forward_dynamics", "tau", tau);
    return do_forward_dynamics(q, qd, tau);
  }
  Matrix mass_matrix(const Vector& q) {
    require(&Capabilities::mass_matrix, "mass matrix");
    check("mass_matrix", "q", q);
    return do_mass_matrix(q);
  }
  Vector bias(const Vector& q, const Vector& qd) {
    require(&Capabilities::bias, "bias");
    check("bias", "q", q);
    check("bias", "qd", qd);
    return do_bias(q, qd);
  }
  // Energy of the current state, as the engine itself computes it.
  Energy energy() {
    require(&Capabilities::energy, "energy");
    return do_energy();
  }
  // Largest distance between the two bodies' copies of a joint anchor [m].
  double joint_separation() {
    require(&Capabilities::joint_separation, "joint separation");
    return do_joint_separation();
  }
  // The tip p_{N+1}: the far end of the last link's centre line, world
  // frame [m], at joint angles q (does not change the engine's state).
  Eigen::Vector3d tip_position(const Vector& q) {
    require(&Capabilities::tip_position, "tip position");
    check("tip_position", "q", q);
    const Eigen::Vector3d p = do_tip_position(q);
    if (!p.allFinite()) throw EngineError(info().id() + ": tip_position returned a non-finite point");
    return p;
  }
  // Geometric Jacobian of the tip, 6 x N, world frame: column j is
  // (z_j × (p_{N+1} − p_j), z_j) — linear rows [m/rad] first, then angular
  // rows [1] — so that (v_tip, ω_N) = J(q) qd.
  Matrix tip_jacobian(const Vector& q) {
    require(&Capabilities::tip_jacobian, "tip Jacobian");
    check("tip_jacobian", "q", q);
    Matrix J = do_tip_jacobian(q);
    if (J.rows() != 6 || J.cols() != dof())
      throw EngineError(info().id() + ": tip_jacobian returned " + std::to_string(J.rows()) + " x " +
                        std::to_string(J.cols()) + ", expected 6 x " + std::to_string(dof()));
    return J;
  }

 protected:
  Engine(const Arm& arm, const EngineConfig& config) : arm_(arm), dt_(config.dt) {
    if (!(config.dt > 0.0) || !std::isfinite(config.dt))
      throw InputError("dt must be a finite number > 0 s (got " + std::to_string(config.dt) + ")");
    if (arm.links.empty()) throw InputError("the arm has no links");
  }

  virtual void do_set_state(const Vector& q, const Vector& qd) = 0;
  virtual Vector do_q() const = 0;
  virtual Vector do_qd() const = 0;
  virtual void do_step(const Vector& tau) = 0;
  virtual Vector do_inverse_dynamics(const Vector&, const Vector&, const Vector&) { return {}; }
  virtual Vector do_forward_dynamics(const Vector&, const Vector&, const Vector&) { return {}; }
  virtual Matrix do_mass_matrix(const Vector&) { return {}; }
  virtual Vector do_bias(const Vector&, const Vector&) { return {}; }
  virtual Energy do_energy() { return {}; }
  virtual double do_joint_separation() { return 0.0; }
  virtual Eigen::Vector3d do_tip_position(const Vector&) { return Eigen::Vector3d::Constant(NAN); }
  virtual Matrix do_tip_jacobian(const Vector&) { return {}; }

 private:
  void check(const char* what, const char* name, const Vector& v) const {
    if (v.size() != dof())
      throw InputError(std::string(what) + ": " + name + " has " + std::to_string(v.size()) +
                       " entries, the arm has " + std::to_string(dof()) + " joints");
    if (!v.allFinite()) throw InputError(std::string(what) + ": " + name + " is not finite");
  }
  void require(Capability Capabilities::*which, const char* what) const {
    if (!capabilities_) capabilities_ = capabilities();
    const Capability& c = (*capabilities_).*which;
    if (!c.offered()) throw Unsupported(info().id() + " offers no " + what + ": " + c.how);
  }

  Arm arm_;
  double dt_;
  mutable std::optional<Capabilities> capabilities_;  // capabilities(), asked at the first require
};

// For engines and formulations that hold only in the plane (every joint
// about +z): refuses a spatial arm with a clear "unsupported" message, never
// a wrong number.
inline void require_planar(const Arm& arm, const std::string& who) {
  if (arm.is_planar()) return;
  for (int i = 0; i < arm.dof(); ++i)
    if (!arm.links[i].axis_is_z())
      throw Unsupported(who + " supports planar arms only (every joint about +z); joint " +
                        std::to_string(i + 1) + " of '" + arm.name + "' turns about another axis");
}

// What an adapter plugin exports. One plugin may offer several engines
// (bullet and bullet-rigid share a library build).
struct EngineEntry {
  std::string name;                   // engine name, unique across plugins
  std::string default_variant;        // used for a bare NAME
  std::vector<std::string> variants;  // every accepted variant
  std::string summary;                // one line for `crossdyn engines`
};

class Plugin {
 public:
  virtual ~Plugin() = default;
  virtual std::vector<EngineEntry> engines() const = 0;
  // config.variant is never empty here: the registry fills in the default.
  virtual std::unique_ptr<Engine> create(const std::string& name, const Arm& arm,
                                         const EngineConfig& config) const = 0;

  // Engine-native model files this plugin can write (e.g. "mjcf"), and the
  // text of one for `arm`. Throws InputError for a format not listed.
  virtual std::vector<std::string> export_formats() const { return {}; }
  virtual std::string export_model(const std::string& format, const Arm& /*arm*/) const {
    throw InputError("no engine exports format '" + format + "'");
  }
};

// Bump when anything above (or in arm.hpp) changes layout or meaning.
// 3: joint axes (Link::axis), tip position and Jacobian capabilities,
//    EngineInfo::version_source, Setting::overridden by value.
// 4: Engine keeps capabilities() after its first use (a member, and
//    capabilities() must not change over an engine's life).
inline constexpr int kPluginAbiVersion = 4;

}  // namespace crossdyn

// Every plugin defines exactly this symbol (use CROSSDYN_DEFINE_PLUGIN).
// `abi_version` receives kPluginAbiVersion as the plugin was compiled.
#define CROSSDYN_PLUGIN_SYMBOL "crossdyn_plugin_v1"
using crossdyn_plugin_fn = const crossdyn::Plugin* (*)(int* abi_version);

#define CROSSDYN_DEFINE_PLUGIN(PluginClass)                                                     \
  extern "C" __attribute__((visibility("default"))) const crossdyn::Plugin* crossdyn_plugin_v1( \
      int* abi_version) {                                                                       \
    static const PluginClass plugin;                                                            \
    *abi_version = crossdyn::kPluginAbiVersion;                                                 \
    return &plugin;                                                                             \
  }
