// The handout's closed-form equations of motion, corrected (see
// docs/derivation.md), written out term by term for 2 and 3 links. They are
// tested equal to the general Lagrangian to round-off, and they are what
// `analytic:closed` computes.
//
// Notation: r_i = a_i/2, I_i = Izz_i, s2 = sin q2, c12 = cos(q1 + q2), ...
// Gravity may point anywhere in the x-y plane.
#pragma once

#include <Eigen/Core>

#include "crossdyn/arm.hpp"

namespace crossdyn::analytic {

struct EquationsOfMotion {
  Eigen::MatrixXd M;  // mass matrix H [kg·m²]
  Eigen::VectorXd h;  // velocity terms C(q, qd) qd [N·m]
  Eigen::VectorXd G;  // gravity terms ∂U/∂q [N·m]
};

// Throws Unsupported for a spatial arm (these formulas hold only in the
// plane) and InputError unless arm.dof() is 2 or 3.
EquationsOfMotion closed_form(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

// The 2-link equations exactly as the handout prints them, mistakes kept:
// H11 has ½ a2² for ¼ a2², tau1's velocity terms are −m2 s2 q̇1q̇2 and
// −½ m2 a1 a2 s1 q̇2², and tau2's is −½ m2 a1 a2 s1 q̇1 q̇2. Gravity is taken
// as g = −gravity_y (the handout's U = m g y). Throws Unsupported for a
// spatial arm and InputError unless 2 links.
EquationsOfMotion handout_printed(const Arm& arm, const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

}  // namespace crossdyn::analytic
