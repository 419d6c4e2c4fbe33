#include "simbody_system.hpp"

#include <cmath>

namespace crossdyn::simbody {

using SimTK::Stage;
using SimTK::Vec3;

std::string library_version() {
  int major = 0, minor = 0, build = 0;
  SimTK_version_simbody(&major, &minor, &build);
  return std::to_string(major) + "." + std::to_string(minor) + "." + std::to_string(build);
}

SimTK::Rotation frame_with_z_along(const std::array<double, 3>& k) {
  const Vec3 z(k[0], k[1], k[2]);
  // x as close to world x as possible; world y when k is (anti)parallel to x.
  if (std::abs(k[0]) > 0.9)
    return SimTK::Rotation(SimTK::UnitVec3(z), SimTK::ZAxis, Vec3(0, 1, 0), SimTK::YAxis);
  return SimTK::Rotation(SimTK::UnitVec3(z), SimTK::ZAxis, Vec3(1, 0, 0), SimTK::XAxis);
}

namespace {

// Link i's mass properties about its body origin (its proximal end), in its
// own frame: COM at (a/2, 0, 0), the cuboid's central inertia shifted there.
SimTK::MassProperties mass_properties(const Link& l, Flaw flaw) {
  const Vec3 com(0.5 * l.length, 0, 0);
  const SimTK::Inertia central(l.ixx(), l.iyy(), l.izz());
  if (flaw == Flaw::com_at_joint) return SimTK::MassProperties(l.mass, Vec3(0), central);
  // shiftFromMassCenter takes the new point measured from the COM.
  const SimTK::Inertia about_origin =
      flaw == Flaw::unshifted_inertia ? central : central.shiftFromMassCenter(-com, l.mass);
  return SimTK::MassProperties(l.mass, com, about_origin);
}

const SimTK::Force::MobilityConstantForce& torque_element(const SimTK::GeneralForceSubsystem& forces,
                                                          SimTK::ForceIndex ix) {
  return SimTK::Force::MobilityConstantForce::downcast(forces.getForce(ix));
}

}  // namespace

ArmSystem::ArmSystem(const Arm& arm, Flaw flaw) : arm_(arm), matter_(system_), forces_(system_) {
  guarded("building the arm", [&] {
    const auto& g = arm_.gravity;
    SimTK::Force::Gravity gravity(forces_, matter_, Vec3(g[0], g[1], g[2]));
    gravity_ = gravity.getForceIndex();
    SimTK::MobilizedBodyIndex parent = matter_.Ground().getMobilizedBodyIndex();
    double parent_length = 0.0;  // joint 1 sits at the Ground origin
    for (const Link& l : arm_.links) {
      const SimTK::Rotation R = frame_with_z_along(l.axis);
      const SimTK::Transform X_PF(R, Vec3(parent_length, 0, 0));
      const SimTK::Transform X_BM(R, Vec3(0));
      SimTK::MobilizedBody::Pin pin(matter_.updMobilizedBody(parent), X_PF,
                                    SimTK::Body::Rigid(mass_properties(l, flaw)), X_BM);
      parent = pin.getMobilizedBodyIndex();
      bodies_.push_back(parent);
      torques_.push_back(SimTK::Force::MobilityConstantForce(forces_, pin, 0.0).getForceIndex());
      if (l.damping != 0.0) {
        dampers_.push_back(
            SimTK::Force::MobilityLinearDamper(forces_, pin, SimTK::MobilizerUIndex(0), l.damping)
                .getForceIndex());
        damper_joints_.push_back(static_cast<int>(bodies_.size()) - 1);
      }
      parent_length = l.length;
    }
    system_.realizeTopology();
    default_state_ = system_.getDefaultState();
    system_.realizeModel(default_state_);
  });
  if (default_state_.getNQ() != dof() || default_state_.getNU() != dof())
    throw EngineError("simbody: the built system has nq = " + std::to_string(default_state_.getNQ()) +
                      ", nu = " + std::to_string(default_state_.getNU()) + " for " + std::to_string(dof()) +
                      " joints");
}

void ArmSystem::set_joint_state(SimTK::State& s, const Vector& q, const Vector& qd) const {
  for (int i = 0; i < dof(); ++i) {
    s.updQ()[i] = q[i];
    s.updU()[i] = qd[i];
  }
}

void ArmSystem::set_torques(SimTK::State& s, const Vector& tau) const {
  for (int i = 0; i < dof(); ++i)
    torque_element(forces_, torques_[static_cast<std::size_t>(i)]).setForce(s, tau[i]);
}

Vector ArmSystem::q(const SimTK::State& s) const {
  Vector v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = s.getQ()[i];
  return v;
}

Vector ArmSystem::qd(const SimTK::State& s) const {
  Vector v(dof());
  for (int i = 0; i < dof(); ++i) v[i] = s.getU()[i];
  return v;
}

namespace {
SimTK::Vector to_simtk(const Vector& v) {
  SimTK::Vector out(static_cast<int>(v.size()));
  for (int i = 0; i < static_cast<int>(v.size()); ++i) out[i] = v[i];
  return out;
}
Vector from_simtk(const SimTK::Vector& v) {
  Vector out(v.size());
  for (int i = 0; i < v.size(); ++i) out[i] = v[i];
  return out;
}
}  // namespace

Vector ArmSystem::inverse_dynamics(SimTK::State& s, const Vector& q, const Vector& qd,
                                   const Vector& qdd) const {
  return guarded("inverse dynamics", [&] {
    set_joint_state(s, q, qd);
    set_torques(s, Vector::Zero(dof()));
    system_.realize(s, Stage::Dynamics);
    SimTK::Vector residual;
    matter_.calcResidualForceIgnoringConstraints(s, system_.getMobilityForces(s, Stage::Dynamics),
                                                 system_.getRigidBodyForces(s, Stage::Dynamics),
                                                 to_simtk(qdd), residual);
    return from_simtk(residual);
  });
}

Vector ArmSystem::forward_dynamics(SimTK::State& s, const Vector& q, const Vector& qd,
                                   const Vector& tau) const {
  return guarded("forward dynamics", [&] {
    set_joint_state(s, q, qd);
    set_torques(s, tau);
    system_.realize(s, Stage::Acceleration);
    return from_simtk(s.getUDot());
  });
}

Matrix ArmSystem::mass_matrix(SimTK::State& s, const Vector& q) const {
  return guarded("mass matrix", [&] {
    set_joint_state(s, q, Vector::Zero(dof()));
    system_.realize(s, Stage::Position);
    SimTK::Matrix M;
    matter_.calcM(s, M);
    Matrix out(dof(), dof());
    for (int i = 0; i < dof(); ++i)
      for (int j = 0; j < dof(); ++j) out(i, j) = M(i, j);
    return out;
  });
}

Vector ArmSystem::bias(SimTK::State& s, const Vector& q, const Vector& qd) const {
  return guarded("bias", [&] {
    set_joint_state(s, q, qd);
    set_torques(s, Vector::Zero(dof()));
    system_.realize(s, Stage::Dynamics);
    // Body forces are gravity's alone (the only Force acting on bodies); the
    // mobility forces (damping, applied torques) are left out, as "bias" is
    // defined without damping.
    SimTK::Vector residual;
    matter_.calcResidualForceIgnoringConstraints(
        s, SimTK::Vector(), system_.getRigidBodyForces(s, Stage::Dynamics), SimTK::Vector(), residual);
    return from_simtk(residual);
  });
}

Energy ArmSystem::energy(const SimTK::State& s) const {
  return guarded("energy", [&] {
    system_.realize(s, Stage::Dynamics);
    return Energy{system_.calcKineticEnergy(s), system_.calcPotentialEnergy(s)};
  });
}

Eigen::Vector3d ArmSystem::tip_position(SimTK::State& s, const Vector& q) const {
  return guarded("tip position", [&] {
    set_joint_state(s, q, Vector::Zero(dof()));
    system_.realize(s, Stage::Position);
    const SimTK::MobilizedBody& last = matter_.getMobilizedBody(bodies_.back());
    const Vec3 p = last.findStationLocationInGround(s, Vec3(arm_.links.back().length, 0, 0));
    return Eigen::Vector3d(p[0], p[1], p[2]);
  });
}

Matrix ArmSystem::tip_jacobian(SimTK::State& s, const Vector& q) const {
  return guarded("tip Jacobian", [&] {
    set_joint_state(s, q, Vector::Zero(dof()));
    system_.realize(s, Stage::Position);
    const Vec3 tip(arm_.links.back().length, 0, 0);
    SimTK::Matrix JS, JF;
    matter_.calcStationJacobian(s, bodies_.back(), tip, JS);  // 3 x N, Ground
    matter_.calcFrameJacobian(s, bodies_.back(), tip, JF);    // 6 x N: angular rows, then linear
    Matrix J(6, dof());
    for (int j = 0; j < dof(); ++j)
      for (int r = 0; r < 3; ++r) {
        J(r, j) = JS(r, j);
        J(3 + r, j) = JF(r, j);
      }
    return J;
  });
}

BuiltSystem ArmSystem::describe() const {
  return guarded("describing the system", [&] {
    BuiltSystem out;
    const SimTK::State& s = default_state_;
    for (SimTK::MobilizedBodyIndex ix : bodies_) {
      const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(ix);
      BuiltBody b;
      b.parent = static_cast<int>(mb.getParentMobilizedBody().getMobilizedBodyIndex());
      const SimTK::MassProperties& mp = mb.getDefaultMassProperties();
      b.mass = mp.getMass();
      const Vec3 com = mp.getMassCenter();
      const SimTK::Inertia central = mp.getInertia().shiftToMassCenter(com, mp.getMass());
      const SimTK::Mat33 I = central.toMat33();
      b.com = {com[0], com[1], com[2]};
      b.central_inertia = {I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)};
      const SimTK::Transform& X_PF = mb.getDefaultInboardFrame();
      const SimTK::Transform& X_BM = mb.getDefaultOutboardFrame();
      const Vec3 zF = X_PF.R().z(), zM = X_BM.R().z(), pM = X_BM.p();
      b.joint_in_parent = {X_PF.p()[0], X_PF.p()[1], X_PF.p()[2]};
      b.axis_in_parent = {zF[0], zF[1], zF[2]};
      b.axis_in_body = {zM[0], zM[1], zM[2]};
      b.body_origin_in_m = {-pM[0], -pM[1], -pM[2]};
      b.mobilizer = SimTK::MobilizedBody::Pin::isInstanceOf(mb) ? "Pin" : "other";
      b.nq = mb.getNumQ(s);
      b.nu = mb.getNumU(s);
      out.bodies.push_back(b);
    }
    out.nq = s.getNQ();
    out.nu = s.getNU();
    out.constraints = matter_.getNumConstraints();
    const auto& gravity = SimTK::Force::Gravity::downcast(forces_.getForce(gravity_));
    const Vec3 g = gravity.getDefaultGravityVector();
    out.gravity = {g[0], g[1], g[2]};
    out.gravity_zero_height = gravity.getDefaultZeroHeight();
    out.damping.assign(static_cast<std::size_t>(dof()), 0.0);
    for (std::size_t k = 0; k < dampers_.size(); ++k) {
      const auto& d = SimTK::Force::MobilityLinearDamper::downcast(forces_.getForce(dampers_[k]));
      out.damping[static_cast<std::size_t>(damper_joints_[k])] = d.getDefaultDamping();
    }
    out.force_elements = forces_.getNumForces();
    return out;
  });
}

}  // namespace crossdyn::simbody
