// The arm as plain data: what every engine adapter builds from.
//
// Conventions (see docs/conventions.md, all SI):
//  - joint 1 sits at the world origin; at q = 0 every link frame is parallel
//    to the world frame and every link lies along world +x;
//  - joint i is revolute about its axis k_i, given in link i's own frame
//    (default +z: the planar arm, moving in the world x-y plane);
//    frames R_0 = I, R_i = R_{i-1} Rot(k_i, q_i); joint i+1 sits at
//    p_{i+1} = p_i + R_i (a_i, 0, 0);
//  - q_i is the angle of link i relative to link i-1, right-handed about
//    k_i (counter-clockwise about +z for a planar arm); tau_i is the torque
//    about z_i = R_i k_i on link i from link i-1;
//  - link i is a uniform solid cuboid, `length` a along its own x axis,
//    `width` w along y, `height` h along z; joint i is at its proximal end and
//    its centre of mass at a/2 along x.
//
// This header depends on the standard library only, so an out-of-tree
// adapter compiles against it alone.
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace crossdyn {

// One link of the chain.
struct Link {
  double length = 0.0;   // a [m], along the link's x axis
  double width = 0.0;    // w [m], along the link's y axis
  double height = 0.0;   // h [m], along the link's z axis
  double mass = 0.0;     // m [kg]
  double damping = 0.0;  // viscous damping of joint i [N·m·s/rad]
  // Unit axis k_i of joint i in link i's frame (= the world frame at q = 0).
  std::array<double, 3> axis{0.0, 0.0, 1.0};

  // True when the joint turns about +z exactly, as in a planar arm.
  bool axis_is_z() const { return axis[0] == 0.0 && axis[1] == 0.0 && axis[2] == 1.0; }

  // Principal moments about the centre of mass [kg·m²], link frame.
  double ixx() const { return mass * (width * width + height * height) / 12.0; }
  double iyy() const { return mass * (length * length + height * height) / 12.0; }
  double izz() const { return mass * (length * length + width * width) / 12.0; }
};

// The whole arm, base to tip.
struct Arm {
  std::string name;                                // for messages and reports
  std::array<double, 3> gravity{0.0, -9.81, 0.0};  // [m/s²], world frame
  std::vector<Link> links;                         // 1..kMaxLinks, base to tip

  static constexpr int kMaxLinks = 64;

  int dof() const { return static_cast<int>(links.size()); }

  // Every joint about +z: the planar arm of the contract, moving in the
  // world x-y plane (the handout's closed forms hold only for these).
  bool is_planar() const {
    for (const Link& l : links)
      if (!l.axis_is_z()) return false;
    return true;
  }

  bool has_damping() const {
    for (const Link& l : links)
      if (l.damping != 0.0) return true;
    return false;
  }

  // Potential energy of the arm pointing straight up [J]:
  // sum_i m_i |g| (a_1 + ... + a_{i-1} + a_i/2). The denominator of every
  // relative energy drift, so figures from different arms compare.
  double energy_scale() const {
    const double g = std::sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
    double reach = 0.0;  // distance from the base to joint i [m]
    double scale = 0.0;
    for (const Link& l : links) {
      scale += l.mass * g * (reach + 0.5 * l.length);
      reach += l.length;
    }
    return scale;
  }

  // Same, for arms without gravity: a kinetic scale is needed instead, so the
  // harness falls back to sum_i m_i a_i² (1 rad/s)² [J]. Never zero for a
  // valid arm.
  double energy_scale_or_kinetic() const {
    const double s = energy_scale();
    if (s > 0.0) return s;
    double k = 0.0;
    for (const Link& l : links) k += l.mass * l.length * l.length;
    return k;
  }
};

}  // namespace crossdyn
