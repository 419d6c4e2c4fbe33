#include "analytic/newton_euler.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace crossdyn::analytic {
namespace {

using V2 = Eigen::Vector2d;

// z component of the planar cross product a × b.
double cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

struct LinkMotion {
  V2 joint;      // position of joint i [m]
  V2 com;        // centre of mass [m]
  V2 axis;       // unit vector along the link (its x axis)
  double omega;  // φ̇_i [rad/s]
  double alpha;  // φ̈_i [rad/s²]
  V2 v_com;      // velocity of the centre of mass [m/s]
  V2 a_com;      // acceleration of the centre of mass [m/s²]
};

// Forward pass, base to tip: positions, velocities and accelerations.
std::vector<LinkMotion> forward_pass(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd) {
  std::vector<LinkMotion> links(arm.links.size());
  V2 joint = V2::Zero(), v_joint = V2::Zero(), a_joint = V2::Zero();
  double phi = 0.0, omega = 0.0, alpha = 0.0;
  for (std::size_t i = 0; i < links.size(); ++i) {
    phi += q[i];
    omega += qd[i];
    alpha += qdd[i];
    const V2 e(std::cos(phi), std::sin(phi));  // along the link
    const V2 n(-e.y(), e.x());                 // e rotated by +90°
    const double a = arm.links[i].length;
    // A point at distance r along a link rotating at (ω, α):
    // v = v_joint + ω r n, a = a_joint + α r n − ω² r e.
    auto vel = [&](double r) {
      V2 v = v_joint + omega * r * n;
      return v;
    };
    auto acc = [&](double r) {
      V2 ac = a_joint + alpha * r * n - omega * omega * r * e;
      return ac;
    };
    links[i] = {joint, joint + 0.5 * a * e, e, omega, alpha, vel(0.5 * a), acc(0.5 * a)};
    joint += a * e;
    v_joint = vel(a);
    a_joint = acc(a);
  }
  return links;
}

}  // namespace

Eigen::VectorXd newton_euler_inverse(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& qdd) {
  const std::vector<LinkMotion> links = forward_pass(arm, q, qd, qdd);
  const V2 g(arm.gravity[0], arm.gravity[1]);
  const int n = arm.dof();
  Eigen::VectorXd tau(n);
  // Backward pass, tip to base: f is the force link i−1 exerts on link i at
  // joint i, m the moment about +z it exerts there (tau_i is m, less damping).
  V2 f_child = V2::Zero();
  double m_child = 0.0;
  V2 child_joint = V2::Zero();
  for (int i = n - 1; i >= 0; --i) {
    const Link& l = arm.links[i];
    const LinkMotion& k = links[i];
    const V2 inertial = l.mass * (k.a_com - g);  // m (a − g): net force needed
    const V2 f = inertial + f_child;
    // Euler's equation about the centre of mass c, with f = m(a − g) + f_child
    // substituted, gives the moment at joint o_i:
    // m_i = Izz α + m_child + (c − o_i) × m(a − g) + (o_{i+1} − o_i) × f_child.
    const double m = l.izz() * k.alpha + cross(k.com - k.joint, inertial) + m_child +
                     (i + 1 < n ? cross(child_joint - k.joint, f_child) : 0.0);
    tau[i] = m + l.damping * qd[i];
    f_child = f;
    m_child = m;
    child_joint = k.joint;
  }
  return tau;
}

Eigen::VectorXd newton_euler_forward(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                                     const Eigen::VectorXd& tau) {
  const int n = arm.dof();
  Arm still = arm;  // no gravity, no damping: inverse dynamics is then M qdd
  still.gravity = {0.0, 0.0, 0.0};
  for (Link& l : still.links) l.damping = 0.0;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd M(n, n);
  for (int j = 0; j < n; ++j) M.col(j) = newton_euler_inverse(still, q, zero, Eigen::VectorXd::Unit(n, j));
  const Eigen::VectorXd bias_and_damping = newton_euler_inverse(arm, q, qd, zero);
  return M.ldlt().solve(tau - bias_and_damping);
}

Energy link_energy(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(arm.dof());
  const std::vector<LinkMotion> links = forward_pass(arm, q, qd, zero);
  const V2 g(arm.gravity[0], arm.gravity[1]);
  Energy e;
  for (std::size_t i = 0; i < links.size(); ++i) {
    const Link& l = arm.links[i];
    e.kinetic +=
        0.5 * l.mass * links[i].v_com.squaredNorm() + 0.5 * l.izz() * links[i].omega * links[i].omega;
    e.potential -= l.mass * g.dot(links[i].com);
  }
  return e;
}

}  // namespace crossdyn::analytic
