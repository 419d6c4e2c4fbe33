#include "analytic/closed_form.hpp"

#include <cmath>

#include "crossdyn/engine.hpp"

namespace crossdyn::analytic {
namespace {

// ∂U/∂q for U = −Σ m g·p: the closed forms write p_c through the sums
// K1 c1 + K2 c12 + ..., so G_k = −(gx ∂x/∂q_k + gy ∂y/∂q_k) with
// ∂(c)/∂q = −s and ∂(s)/∂q = c.
double gravity_term(const Arm& arm, double x_partial, double y_partial) {
  return -(arm.gravity[0] * x_partial + arm.gravity[1] * y_partial);
}

EquationsOfMotion two_link(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Link &l1 = arm.links[0], &l2 = arm.links[1];
  const double m1 = l1.mass, m2 = l2.mass, a1 = l1.length, a2 = l2.length;
  const double I1 = l1.izz(), I2 = l2.izz();
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]);
  const double c2 = std::cos(q[1]), s2 = std::sin(q[1]);
  const double c12 = std::cos(q[0] + q[1]), s12 = std::sin(q[0] + q[1]);
  const double qd1 = qd[0], qd2 = qd[1];

  EquationsOfMotion e{Eigen::MatrixXd(2, 2), Eigen::VectorXd(2), Eigen::VectorXd(2)};
  // H11 = ¼ m1 a1² + I1 + m2 (a1² + ¼ a2² + a1 a2 c2) + I2   (handout: ½ a2²)
  e.M(0, 0) = 0.25 * m1 * a1 * a1 + I1 + m2 * (a1 * a1 + 0.25 * a2 * a2 + a1 * a2 * c2) + I2;
  // H12 = m2 (¼ a2² + ½ a1 a2 c2) + I2
  e.M(0, 1) = e.M(1, 0) = m2 * (0.25 * a2 * a2 + 0.5 * a1 * a2 * c2) + I2;
  // H22 = ¼ m2 a2² + I2
  e.M(1, 1) = 0.25 * m2 * a2 * a2 + I2;
  // tau1: − m2 a1 a2 s2 q̇1 q̇2 − ½ m2 a1 a2 s2 q̇2²   (handout: − m2 s2, and s1)
  e.h[0] = -m2 * a1 * a2 * s2 * qd1 * qd2 - 0.5 * m2 * a1 * a2 * s2 * qd2 * qd2;
  // tau2: + ½ m2 a1 a2 s2 q̇1²   (handout: − ½ m2 a1 a2 s1 q̇1 q̇2; ∂T/∂θ2 dropped)
  e.h[1] = 0.5 * m2 * a1 * a2 * s2 * qd1 * qd1;
  // U = −g·(m1 p1 + m2 p2), p1 = ½ a1 (c1, s1), p2 = a1 (c1, s1) + ½ a2 (c12, s12).
  const double K1 = 0.5 * m1 * a1 + m2 * a1, K2 = 0.5 * m2 * a2;
  e.G[0] = gravity_term(arm, -K1 * s1 - K2 * s12, K1 * c1 + K2 * c12);
  e.G[1] = gravity_term(arm, -K2 * s12, K2 * c12);
  return e;
}

EquationsOfMotion three_link(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const Link &l1 = arm.links[0], &l2 = arm.links[1], &l3 = arm.links[2];
  const double m1 = l1.mass, m2 = l2.mass, m3 = l3.mass;
  const double a1 = l1.length, a2 = l2.length;
  const double r1 = 0.5 * l1.length, r2 = 0.5 * l2.length, r3 = 0.5 * l3.length;
  const double I1 = l1.izz(), I2 = l2.izz(), I3 = l3.izz();
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s2 = std::sin(q[1]), c2 = std::cos(q[1]);
  const double s3 = std::sin(q[2]), c3 = std::cos(q[2]);
  const double s23 = std::sin(q[1] + q[2]), c23 = std::cos(q[1] + q[2]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  const double s123 = std::sin(q[0] + q[1] + q[2]), c123 = std::cos(q[0] + q[1] + q[2]);
  const double qd1 = qd[0], qd2 = qd[1], qd3 = qd[2];

  // The three coupling coefficients of the 3-link chain [kg·m²]:
  // A multiplies c2 (links 1-2), B multiplies c23 (links 1-3), D c3 (links 2-3).
  const double A = m2 * a1 * r2 + m3 * a1 * a2;
  const double B = m3 * a1 * r3;
  const double D = m3 * a2 * r3;

  EquationsOfMotion e{Eigen::MatrixXd(3, 3), Eigen::VectorXd(3), Eigen::VectorXd(3)};
  e.M(0, 0) = I1 + I2 + I3 + m1 * r1 * r1 + m2 * (a1 * a1 + r2 * r2) + m3 * (a1 * a1 + a2 * a2 + r3 * r3) +
              2 * A * c2 + 2 * B * c23 + 2 * D * c3;
  e.M(0, 1) = I2 + I3 + m2 * r2 * r2 + m3 * (a2 * a2 + r3 * r3) + A * c2 + B * c23 + 2 * D * c3;
  e.M(0, 2) = I3 + m3 * r3 * r3 + B * c23 + D * c3;
  e.M(1, 1) = I2 + I3 + m2 * r2 * r2 + m3 * (a2 * a2 + r3 * r3) + 2 * D * c3;
  e.M(1, 2) = I3 + m3 * r3 * r3 + D * c3;
  e.M(2, 2) = I3 + m3 * r3 * r3;
  e.M(1, 0) = e.M(0, 1);
  e.M(2, 0) = e.M(0, 2);
  e.M(2, 1) = e.M(1, 2);

  // Velocity terms from the Christoffel symbols of M (docs/derivation.md).
  e.h[0] = -A * s2 * qd2 * (2 * qd1 + qd2) - B * s23 * (qd2 + qd3) * (2 * qd1 + qd2 + qd3) -
           D * s3 * qd3 * (2 * qd1 + 2 * qd2 + qd3);
  e.h[1] = (A * s2 + B * s23) * qd1 * qd1 - D * s3 * qd3 * (2 * qd1 + 2 * qd2 + qd3);
  e.h[2] = B * s23 * qd1 * qd1 + D * s3 * (qd1 + qd2) * (qd1 + qd2);

  // Centres of mass: K1 (c1, s1) + K2 (c12, s12) + K3 (c123, s123) summed over links.
  const double K1 = m1 * r1 + (m2 + m3) * a1, K2 = m2 * r2 + m3 * a2, K3 = m3 * r3;
  e.G[0] = gravity_term(arm, -K1 * s1 - K2 * s12 - K3 * s123, K1 * c1 + K2 * c12 + K3 * c123);
  e.G[1] = gravity_term(arm, -K2 * s12 - K3 * s123, K2 * c12 + K3 * c123);
  e.G[2] = gravity_term(arm, -K3 * s123, K3 * c123);
  return e;
}

}  // namespace

EquationsOfMotion closed_form(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  require_planar(arm, "the handout's closed form");
  if (arm.dof() == 2) return two_link(arm, q, qd);
  if (arm.dof() == 3) return three_link(arm, q, qd);
  throw InputError("closed-form equations exist for 2 and 3 links only; the arm has " +
                   std::to_string(arm.dof()));
}

EquationsOfMotion handout_printed(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  require_planar(arm, "the handout's printed equations");
  if (arm.dof() != 2)
    throw InputError("the handout's printed equations are for 2 links; the arm has " +
                     std::to_string(arm.dof()));
  const Link &l1 = arm.links[0], &l2 = arm.links[1];
  const double m1 = l1.mass, m2 = l2.mass, a1 = l1.length, a2 = l2.length;
  const double I1 = l1.izz(), I2 = l2.izz();
  const double g = -arm.gravity[1];
  const double c1 = std::cos(q[0]), s1 = std::sin(q[0]), c2 = std::cos(q[1]);
  const double s2 = std::sin(q[1]), c12 = std::cos(q[0] + q[1]);
  const double qd1 = qd[0], qd2 = qd[1];

  EquationsOfMotion e{Eigen::MatrixXd(2, 2), Eigen::VectorXd(2), Eigen::VectorXd(2)};
  e.M(0, 0) = 0.25 * m1 * a1 * a1 + I1 + m2 * (a1 * a1 + 0.5 * a2 * a2 + a1 * a2 * c2) + I2;
  e.M(0, 1) = e.M(1, 0) = m2 * (0.25 * a2 * a2 + 0.5 * a1 * a2 * c2) + I2;
  e.M(1, 1) = 0.25 * m2 * a2 * a2 + I2;
  e.h[0] = -m2 * s2 * qd1 * qd2 - 0.5 * m2 * a1 * a2 * s1 * qd2 * qd2;
  e.h[1] = -0.5 * m2 * a1 * a2 * s1 * qd1 * qd2;
  e.G[0] = 0.5 * m1 * a1 * g * c1 + m2 * g * (0.5 * a2 * c12 + a1 * c1);
  e.G[1] = 0.5 * m2 * a2 * g * c12;
  return e;
}

}  // namespace crossdyn::analytic
