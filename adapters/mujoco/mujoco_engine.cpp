// MuJoCo 2.2 as a crossdyn engine (docs/engines.md).
//
// The arm is compiled from generated MJCF (mjcf.cpp). Variants pick MuJoCo's
// integrator; the model is otherwise identical:
//
//   euler     semi-implicit Euler, MuJoCo's default (joint damping, if any,
//             is integrated implicitly by MuJoCo's Euler)
//   rk4       classic 4th-order Runge-Kutta
//   implicit  implicit in velocity (2.2: with the Coriolis/centrifugal
//             derivatives; `implicitfast` does not exist yet)
//
// Joint coordinates: q = qpos, qd = qvel, both relative joint angles about
// +z exactly as in the contract, since each hinge is about its body's z axis
// and every body frame is parallel to its parent's at q = 0.
//
// Queries (inverse/forward dynamics, mass matrix, bias, energy) run on a
// second mjData, so they never change the stepping state (qpos, qvel, time,
// warm starts) of the first.
#include <cstdio>

#include "crossdyn/engine.hpp"
#include "mjcf.hpp"
#include "mujoco_support.hpp"

namespace crossdyn::mujoco {
namespace {

using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;

struct VariantInfo {
  const char* variant;
  const char* mjcf;  // <option integrator=...>
  const char* description;
  int order;  // global order of the stepper
};

constexpr VariantInfo kVariants[] = {
    {"euler", "Euler", "semi-implicit Euler (MuJoCo mjINT_EULER; implicit in joint damping)", 1},
    {"rk4", "RK4", "classic 4th-order Runge-Kutta (MuJoCo mjINT_RK4)", 4},
    {"implicit", "implicit", "implicit-in-velocity Euler (MuJoCo mjINT_IMPLICIT)", 1},
};

const VariantInfo& find_variant(const std::string& name) {
  for (const VariantInfo& v : kVariants)
    if (name == v.variant) return v;
  throw InputError("mujoco: unknown variant '" + name + "' (use euler, rk4 or implicit)");
}

std::string join_damping(const Arm& arm) {
  std::string s;
  for (const Link& l : arm.links) {
    // Appended piece by piece: `const char* + std::string` here trips GCC
    // 12's -Wrestrict false positive at -O3.
    if (!s.empty()) s += ' ';
    s += format_exact(l.damping);
  }
  return s;
}

class MujocoEngine final : public Engine {
 public:
  MujocoEngine(const Arm& arm, const EngineConfig& config)
      : Engine(arm, config), variant_(find_variant(config.variant)) {
    require_planar(arm, "mujoco (this adapter version)");
    OptionReader options("mujoco", config.options);
    options.finish();  // no engine options yet: anything given is a typo
    model_ = load_mjcf(make_mjcf(arm, {config.dt, variant_.mjcf}));
    if (model_->nq != arm.dof() || model_->nv != arm.dof())
      throw EngineError("mujoco: the compiled model has nq=" + std::to_string(model_->nq) + ", nv=" +
                        std::to_string(model_->nv) + " for " + std::to_string(arm.dof()) + " joints");
    data_ = make_data(model_.get());
    scratch_ = make_data(model_.get());
    // Start from rest at q = 0 with consistent derived quantities.
    trapped("mujoco: mj_forward", [&] { mj_forward(model_.get(), data_.get()); });
  }

  EngineInfo info() const override {
    EngineInfo i;
    i.name = "mujoco";
    i.variant = variant_.variant;
    i.library = "MuJoCo";
    i.version = library_version();
    i.precision = sizeof(mjtNum) == 8 ? "float64" : "float32";
    i.coordinates = "reduced";
    i.integrator = variant_.description;
    i.integrator_order = variant_.order;
    // MuJoCo's Euler integrates joint damping implicitly ((M + h D) qdd = ...),
    // which analytic:euler does not: matched only for an undamped arm.
    // Its RK4 treats damping like any other force, as analytic:rk4 does.
    if (variant_.variant == std::string("rk4")) i.matched_integrator = "rk4";
    if (variant_.variant == std::string("euler") && !arm().has_damping()) i.matched_integrator = "euler";
    const auto& g = arm().gravity;
    i.settings = {
        {"integrator", variant_.mjcf, "Euler", "from the engine variant"},
        {"timestep", format_exact(dt()), "0.002", "s, from --dt"},
        {"contacts", "disabled", "enabled",
         "the analytic arm has no contacts; adjacent links would collide at every joint"},
        {"energy", "enabled", "disabled", "<flag energy>: d->energy is computed only when enabled"},
        {"joint_damping", join_damping(arm()), "0", "N·m·s/rad per joint, from the model's links"},
        {"armature", "0", "0", "kg·m², rotor inertia added to M's diagonal: none in the contract"},
        {"frictionloss", "0", "0", "N·m, dry joint friction: none in the contract"},
        {"joint_limits", "none", "none", "hinges are unlimited"},
        {"gravity", format_exact(g[0]) + " " + format_exact(g[1]) + " " + format_exact(g[2]), "0 0 -9.81",
         "m/s², from the model; the arm moves in the x-y plane"},
        {"inertiafromgeom", "false", "auto",
         "mass and inertia from <inertial> only; geoms are visual and carry no mass"},
    };
    return i;
  }

  Capabilities capabilities() const override {
    Capabilities c;
    c.inverse_dynamics = {Support::native, "mj_inverse: qfrc_inverse (damping included via qfrc_passive)"};
    c.forward_dynamics = {Support::native, "mj_forward: qacc with qfrc_applied = tau"};
    c.mass_matrix = {Support::native, "mj_fullM of qM after mj_forward"};
    c.bias = {Support::native, "qfrc_bias after mj_forward"};
    c.energy = {Support::native, "d->energy after mj_forward (<flag energy=\"enable\"/>)"};
    c.joint_separation = {Support::none, "reduced coordinates: joints cannot separate"};
    c.tip_position = c.tip_jacobian = {Support::none, "not built yet for ABI 3 in this adapter"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override {
    copy_in(data_->qpos, q);
    copy_in(data_->qvel, qd);
    trapped("mujoco: mj_forward", [&] { mj_forward(model_.get(), data_.get()); });
  }
  Vector do_q() const override { return copy_out(data_->qpos); }
  Vector do_qd() const override { return copy_out(data_->qvel); }

  void do_step(const Vector& tau) override {
    mjData* d = data_.get();
    copy_in(d->qfrc_applied, tau);  // generalized force on each hinge [N·m]
    const int bad_before = bad_count(d);
    const double t0 = d->time;  // [s]; MuJoCo resets time on a bad state
    trapped("mujoco: mj_step", [&] { mj_step(model_.get(), d); });
    // MuJoCo answers a non-finite state with a warning and mj_resetData:
    // never pass that off as a trajectory.
    if (bad_count(d) != bad_before || !copy_out(d->qpos).allFinite() || !copy_out(d->qvel).allFinite())
      throw EngineError("mujoco: the state diverged in the step from t = " + format_exact(t0) +
                        " s (MuJoCo: " + last_warning() + ")");
  }

  Vector do_inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) override {
    mjData* d = load_scratch(q, qd);
    copy_in(d->qacc, qdd);
    // qfrc_inverse = M qacc + qfrc_bias - qfrc_passive, qfrc_passive = -D qd.
    trapped("mujoco: mj_inverse", [&] { mj_inverse(model_.get(), d); });
    return copy_out(d->qfrc_inverse);
  }
  Vector do_forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) override {
    mjData* d = load_scratch(q, qd);
    copy_in(d->qfrc_applied, tau);
    trapped("mujoco: mj_forward", [&] { mj_forward(model_.get(), d); });
    return copy_out(d->qacc);
  }
  Matrix do_mass_matrix(const Vector& q) override {
    mjData* d = load_scratch(q, Vector::Zero(dof()));
    trapped("mujoco: mj_forward", [&] { mj_forward(model_.get(), d); });
    // qM is MuJoCo's sparse lower triangle; mj_fullM expands it (row-major).
    Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(dof(), dof());
    trapped("mujoco: mj_fullM", [&] { mj_fullM(model_.get(), M.data(), d->qM); });
    return M;
  }
  Vector do_bias(const Vector& q, const Vector& qd) override {
    mjData* d = load_scratch(q, qd);
    trapped("mujoco: mj_forward", [&] { mj_forward(model_.get(), d); });
    return copy_out(d->qfrc_bias);  // C qd + G; damping is in qfrc_passive
  }
  Energy do_energy() override {
    // After mj_step d->energy still describes the state before the step, so
    // recompute it for the current state on the scratch data.
    mjData* d = load_scratch(copy_out(data_->qpos), copy_out(data_->qvel));
    trapped("mujoco: mj_forward", [&] { mj_forward(model_.get(), d); });
    // energy[0] = -sum m g·x_com (zero at the base height), energy[1] = T.
    return {d->energy[1], d->energy[0]};
  }

 private:
  void copy_in(mjtNum* dst, const Vector& v) const {
    for (int i = 0; i < dof(); ++i) dst[i] = v[i];
  }
  Vector copy_out(const mjtNum* src) const { return Eigen::Map<const Vector>(src, dof()); }

  // The scratch data reset and loaded with a state; forces cleared.
  mjData* load_scratch(const Vector& q, const Vector& qd) {
    mjData* d = scratch_.get();
    trapped("mujoco: mj_resetData", [&] { mj_resetData(model_.get(), d); });
    copy_in(d->qpos, q);
    copy_in(d->qvel, qd);
    return d;
  }

  static int bad_count(const mjData* d) {
    return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
           d->warning[mjWARN_BADQACC].number;
  }

  const VariantInfo& variant_;
  ModelPtr model_;
  DataPtr data_;     // the stepping state
  DataPtr scratch_;  // queries
};

class MujocoPlugin final : public Plugin {
 public:
  std::vector<EngineEntry> engines() const override {
    return {{"mujoco",
             "euler",
             {"euler", "rk4", "implicit"},
             "MuJoCo " + library_version() + " (reduced coordinates, generated MJCF)"}};
  }
  std::unique_ptr<Engine> create(const std::string&, const Arm& arm,
                                 const EngineConfig& config) const override {
    return std::make_unique<MujocoEngine>(arm, config);
  }
  std::vector<std::string> export_formats() const override { return {"mjcf"}; }
  std::string export_model(const std::string& format, const Arm& arm) const override {
    if (format != "mjcf") throw InputError("mujoco: cannot export format '" + format + "' (only mjcf)");
    return make_mjcf(arm);  // dt 1e-3 s, MuJoCo's default integrator (Euler)
  }
};

}  // namespace
}  // namespace crossdyn::mujoco

CROSSDYN_DEFINE_PLUGIN(crossdyn::mujoco::MujocoPlugin)
