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
// each joint's axis k_i exactly as in the contract (planar or spatial): each
// hinge is about k_i in its own body's frame, every body frame is parallel
// to its parent's at q = 0, and MuJoCo composes body orientations as
// R_i = R_{i-1} Rot(k_i, q_i).
//
// The tip p_{N+1} is a site at (a_N, 0, 0) in the last body: its position is
// site_xpos after mj_kinematics, its Jacobian mj_jacSite's (after
// mj_kinematics and mj_comPos, which fill the cdof and subtree_com it reads).
//
// Queries (inverse/forward dynamics, mass matrix, bias, energy, tip) run on a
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
    OptionReader options("mujoco", config.options);
    options.finish();  // no engine options yet: anything given is a typo
    MjcfOptions mjcf;
    mjcf.timestep = config.dt;
    mjcf.integrator = variant_.mjcf;
    mjcf.tip_site = true;
    model_ = load_mjcf(make_mjcf(arm, mjcf));
    if (model_->nq != arm.dof() || model_->nv != arm.dof())
      throw EngineError("mujoco: the compiled model has nq=" + std::to_string(model_->nq) + ", nv=" +
                        std::to_string(model_->nv) + " for " + std::to_string(arm.dof()) + " joints");
    if (model_->nu != 0 || model_->na != 0 || model_->nmocap != 0)
      throw EngineError(
          "mujoco: the compiled model has actuators or mocap bodies (load_scratch assumes none)");
    tip_site_ = mj_name2id(model_.get(), mjOBJ_SITE, kTipSite);
    if (tip_site_ < 0 || model_->site_bodyid[tip_site_] != arm.dof())
      throw EngineError("mujoco: the compiled model has no tip site on the last body");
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
    i.version_source = "library";  // mj_version() of the loaded libmujoco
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
    const std::string gravity_note =
        arm().is_planar() ? "m/s², from the model; the arm moves in the x-y plane"
                          : "m/s², world frame, from the model (a spatial arm: joints about their own axes)";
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
         gravity_note},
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
    c.tip_position = {Support::native,
                      "site_xpos of a site at (a_N, 0, 0) on the last body, after mj_kinematics"};
    c.tip_jacobian = {Support::native,
                      "mj_jacSite (jacp rows 0-2, jacr rows 3-5) after mj_kinematics, mj_comPos"};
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
    // Read in place: copy_out would allocate two vectors per step (bench/run_all.sh).
    const Eigen::Map<const Vector> qpos(d->qpos, dof()), qvel(d->qvel, dof());
    if (bad_count(d) != bad_before || !qpos.allFinite() || !qvel.allFinite())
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
  Eigen::Vector3d do_tip_position(const Vector& q) override {
    mjData* d = load_scratch(q, Vector::Zero(dof()));
    trapped("mujoco: mj_kinematics", [&] { mj_kinematics(model_.get(), d); });
    return Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * tip_site_);
  }
  Matrix do_tip_jacobian(const Vector& q) override {
    mjData* d = load_scratch(q, Vector::Zero(dof()));
    // MuJoCo's Jacobians are 3 x nv, row-major: translation (jacp) and
    // rotation (jacr) of the point fixed to the site's body.
    using Rows = Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>;
    Rows jacp(3, dof()), jacr(3, dof());
    trapped("mujoco: mj_jacSite", [&] {
      mj_kinematics(model_.get(), d);
      mj_comPos(model_.get(), d);  // cdof and subtree_com, which mj_jac reads
      mj_jacSite(model_.get(), d, jacp.data(), jacr.data(), tip_site_);
    });
    Matrix J(6, dof());
    J << jacp, jacr;  // linear rows [m/rad] first, then angular [1]
    return J;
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

  // The scratch data loaded with a state; forces, accelerations and warnings
  // cleared. What a query reads of mjData is qpos, qvel, qacc (inverse, set
  // by the caller), qfrc_applied (forward, set by the caller) and, never
  // written by the adapter, xfrc_applied (zero); the model has no actuators,
  // activations or mocap bodies (checked in the constructor) and no
  // constraints. So the scratch is not mj_resetData'd per query: that clears
  // the whole arena, 30 of the 31 µs an inverse took (bench/run_all.sh).
  // Only a MuJoCo error longjmp'd out of an earlier query (it leaves MuJoCo's
  // stack marked, pstack != 0) still resets it all.
  mjData* load_scratch(const Vector& q, const Vector& qd) {
    mjData* d = scratch_.get();
    if (d->pstack != 0) trapped("mujoco: mj_resetData", [&] { mj_resetData(model_.get(), d); });
    copy_in(d->qpos, q);
    copy_in(d->qvel, qd);
    mju_zero(d->qacc, dof());
    mju_zero(d->qfrc_applied, dof());
    for (mjWarningStat& w : d->warning) w = mjWarningStat{};  // MuJoCo prints a warning the first time only
    return d;
  }

  static int bad_count(const mjData* d) {
    return d->warning[mjWARN_BADQPOS].number + d->warning[mjWARN_BADQVEL].number +
           d->warning[mjWARN_BADQACC].number;
  }

  const VariantInfo& variant_;
  ModelPtr model_;
  int tip_site_ = -1;  // site id of the tip p_{N+1}
  DataPtr data_;       // the stepping state
  DataPtr scratch_;    // queries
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
    return make_mjcf(arm);  // dt 1e-3 s, MuJoCo's default integrator (Euler), no tip site
  }
};

}  // namespace
}  // namespace crossdyn::mujoco

CROSSDYN_DEFINE_PLUGIN(crossdyn::mujoco::MujocoPlugin)
