// toychain: a minimal, complete engine behind the crossdyn adapter contract,
// in its own repository. It is a real (small) engine: world-frame recursive
// Newton–Euler for inverse dynamics, the mass matrix from unit-acceleration
// passes, an LDLT solve for forward dynamics, and semi-implicit Euler
// stepping. It compiles against the installed crossdyn headers alone
// (crossdyn/engine.hpp, Eigen, the standard library).
//
// Conventions are crossdyn's (include/crossdyn/arm.hpp): link frames
// R_0 = I, R_i = R_{i-1} Rot(k_i, q_i); joint i+1 at p_i + R_i (a_i, 0, 0);
// centre of mass at p_i + R_i (a_i/2, 0, 0); SI units; world frame.
//
// Option `inertia_scale` (default 1) multiplies every link's rotational
// inertia: a deliberate modelling error for showing that crossdyn's
// conformance run catches one.
#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <vector>

#include "crossdyn/engine.hpp"

namespace toychain {
namespace {

using crossdyn::Arm;
using crossdyn::Capabilities;
using crossdyn::EngineConfig;
using crossdyn::EngineInfo;
using crossdyn::Support;
using Vector = Eigen::VectorXd;
using Matrix = Eigen::MatrixXd;
using V3 = Eigen::Vector3d;
using M3 = Eigen::Matrix3d;

// Pose and motion of every link at (q, qd, qdd), world frame.
struct Link {
  M3 R;         // link frame in the world
  V3 p, c, z;   // joint position, centre of mass [m], joint axis (unit)
  V3 w, dw;     // angular velocity [rad/s] and acceleration [rad/s²]
  V3 v_c, a_c;  // centre-of-mass velocity [m/s] and acceleration [m/s²]
  M3 I;         // inertia about the centre of mass, world frame [kg·m²]
};

class Chain {
 public:
  Chain(const Arm& arm, double inertia_scale) : arm_(arm) {
    for (const crossdyn::Link& l : arm.links)
      body_inertia_.push_back(inertia_scale * V3(l.ixx(), l.iyy(), l.izz()).asDiagonal().toDenseMatrix());
  }

  // Base to tip. The tip p_{N+1} is returned through `tip`.
  std::vector<Link> kinematics(const Vector& q, const Vector& qd, const Vector& qdd,
                               V3* tip = nullptr) const {
    std::vector<Link> out(arm_.links.size());
    M3 R = M3::Identity();
    V3 p = V3::Zero(), v_p = V3::Zero(), a_p = V3::Zero(), w = V3::Zero(), dw = V3::Zero();
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto& k = arm_.links[i].axis;
      const V3 axis(k[0], k[1], k[2]);
      const V3 z = R * axis;  // fixed in link i-1, so dz/dt = w_{i-1} x z
      const int j = static_cast<int>(i);
      dw = dw + z * qdd[j] + w.cross(z * qd[j]);
      w = w + z * qd[j];
      R = R * Eigen::AngleAxisd(q[j], axis).toRotationMatrix();
      const double a = arm_.links[i].length;
      const V3 rc = R * V3(0.5 * a, 0, 0), r = R * V3(a, 0, 0);
      Link& L = out[i];
      L.R = R, L.p = p, L.z = z, L.w = w, L.dw = dw;
      L.c = p + rc;
      L.v_c = v_p + w.cross(rc);
      L.a_c = a_p + dw.cross(rc) + w.cross(w.cross(rc));
      L.I = R * body_inertia_[i] * R.transpose();
      a_p = a_p + dw.cross(r) + w.cross(w.cross(r));
      v_p = v_p + w.cross(r);
      p = p + r;
    }
    if (tip) *tip = p;
    return out;
  }

  // Joint torques for (q, qd, qdd), with gravity g and joint damping.
  Vector inverse(const Vector& q, const Vector& qd, const Vector& qdd, const V3& g, bool damping) const {
    const std::vector<Link> L = kinematics(q, qd, qdd);
    const int n = static_cast<int>(L.size());
    Vector tau(n);
    V3 f_child = V3::Zero(), n_child = V3::Zero(), p_child = V3::Zero();
    for (int i = n - 1; i >= 0; --i) {
      const double m = arm_.links[i].mass;
      const V3 inertial = m * (L[i].a_c - g);
      // Moment about joint i of everything link i needs, its child included.
      const V3 moment = L[i].I * L[i].dw + L[i].w.cross(L[i].I * L[i].w) + (L[i].c - L[i].p).cross(inertial) +
                        n_child + (i + 1 < n ? (p_child - L[i].p).cross(f_child) : V3::Zero());
      tau[i] = L[i].z.dot(moment) + (damping ? arm_.links[i].damping * qd[i] : 0.0);
      f_child = inertial + f_child;
      n_child = moment;
      p_child = L[i].p;
    }
    return tau;
  }

  Matrix mass_matrix(const Vector& q) const {
    const int n = static_cast<int>(q.size());
    const Vector zero = Vector::Zero(n);
    Matrix M(n, n);
    for (int j = 0; j < n; ++j) M.col(j) = inverse(q, zero, Vector::Unit(n, j), V3::Zero(), false);
    return M;
  }

  const Arm& arm() const { return arm_; }

 private:
  Arm arm_;
  std::vector<M3> body_inertia_;  // diag(Ixx, Iyy, Izz) in the link frame, scaled
};

class ToyChainEngine final : public crossdyn::Engine {
 public:
  ToyChainEngine(const Arm& arm, const EngineConfig& config)
      : Engine(arm, config),
        chain_(arm, read_scale(config)),
        g_(arm.gravity[0], arm.gravity[1], arm.gravity[2]) {
    q_ = qd_ = Vector::Zero(arm.dof());
  }

  EngineInfo info() const override {
    EngineInfo i;
    i.name = "toychain";
    i.variant = "euler";
    i.library = "toychain (examples/out-of-tree-adapter)";
    i.version = "1.0";
    i.version_source = "build";  // the engine is compiled into the plugin
    i.precision = "float64";
    i.coordinates = "reduced";
    i.integrator = "semi-implicit Euler";
    i.integrator_order = 1;
    i.matched_integrator = "euler";  // qd += h qdd(q, qd), then q += h qd
    i.settings = {{"inertia_scale", std::to_string(scale_), "1", "a deliberate modelling error when != 1"}};
    return i;
  }

  Capabilities capabilities() const override {
    Capabilities c;
    c.inverse_dynamics = {Support::native, "world-frame recursive Newton-Euler"};
    c.mass_matrix = {Support::derived, "n unit-acceleration Newton-Euler passes without gravity"};
    c.forward_dynamics = {Support::derived, "LDLT of the mass matrix"};
    c.bias = {Support::derived, "Newton-Euler with qdd = 0, damping excluded"};
    c.energy = {Support::native, "from link velocities and heights"};
    c.joint_separation = {Support::none, "reduced coordinates: joints cannot separate"};
    c.tip_position = {Support::native, "forward kinematics"};
    c.tip_jacobian = {Support::native, "columns (z_j x (p_tip - p_j), z_j)"};
    return c;
  }

 protected:
  void do_set_state(const Vector& q, const Vector& qd) override { q_ = q, qd_ = qd; }
  Vector do_q() const override { return q_; }
  Vector do_qd() const override { return qd_; }
  void do_step(const Vector& tau) override {
    qd_ += dt() * do_forward_dynamics(q_, qd_, tau);
    q_ += dt() * qd_;
    if (!q_.allFinite() || !qd_.allFinite()) throw crossdyn::EngineError("toychain: the state diverged");
  }
  Vector do_inverse_dynamics(const Vector& q, const Vector& qd, const Vector& qdd) override {
    return chain_.inverse(q, qd, qdd, g_, true);
  }
  Vector do_forward_dynamics(const Vector& q, const Vector& qd, const Vector& tau) override {
    const Vector rhs = tau - chain_.inverse(q, qd, Vector::Zero(dof()), g_, true);
    return chain_.mass_matrix(q).ldlt().solve(rhs);
  }
  Matrix do_mass_matrix(const Vector& q) override { return chain_.mass_matrix(q); }
  Vector do_bias(const Vector& q, const Vector& qd) override {
    return chain_.inverse(q, qd, Vector::Zero(dof()), g_, false);
  }
  crossdyn::Energy do_energy() override {
    crossdyn::Energy e;
    const std::vector<Link> L = chain_.kinematics(q_, qd_, Vector::Zero(dof()));
    for (std::size_t i = 0; i < L.size(); ++i) {
      const double m = arm().links[i].mass;
      e.kinetic += 0.5 * m * L[i].v_c.squaredNorm() + 0.5 * L[i].w.dot(L[i].I * L[i].w);
      e.potential -= m * g_.dot(L[i].c);
    }
    return e;
  }
  Eigen::Vector3d do_tip_position(const Vector& q) override {
    V3 tip;
    chain_.kinematics(q, Vector::Zero(dof()), Vector::Zero(dof()), &tip);
    return tip;
  }
  Matrix do_tip_jacobian(const Vector& q) override {
    V3 tip;
    const std::vector<Link> L = chain_.kinematics(q, Vector::Zero(dof()), Vector::Zero(dof()), &tip);
    Matrix J(6, dof());
    for (int j = 0; j < dof(); ++j) {
      J.block<3, 1>(0, j) = L[j].z.cross(tip - L[j].p);
      J.block<3, 1>(3, j) = L[j].z;
    }
    return J;
  }

 private:
  double read_scale(const EngineConfig& config) {
    crossdyn::OptionReader options("toychain", config.options);
    scale_ = options.number("inertia_scale", 1.0);
    options.finish();
    if (!(scale_ > 0.0)) throw crossdyn::InputError("toychain: inertia_scale must be > 0");
    return scale_;
  }

  double scale_ = 1.0;
  Chain chain_;
  V3 g_;
  Vector q_, qd_;
};

class ToyChainPlugin final : public crossdyn::Plugin {
 public:
  std::vector<crossdyn::EngineEntry> engines() const override {
    return {{"toychain", "euler", {"euler"}, "a minimal Newton-Euler engine built out of crossdyn's tree"}};
  }
  std::unique_ptr<crossdyn::Engine> create(const std::string&, const Arm& arm,
                                           const EngineConfig& config) const override {
    return std::make_unique<ToyChainEngine>(arm, config);
  }
};

}  // namespace
}  // namespace toychain

CROSSDYN_DEFINE_PLUGIN(toychain::ToyChainPlugin)
