// The Simbody system the adapter builds, read back from Simbody itself
// (simbody_probe.hpp), equals the arm: one Pin per link, masses, centres of
// mass, central inertias, joint offsets, axes, gravity, damping, nothing
// else. And a deliberately unshifted inertia is caught.
#include <gtest/gtest.h>

#include "analytic/lagrangian.hpp"
#include "simbody_probe.hpp"
#include "simbody_test_support.hpp"

namespace crossdyn::test {
namespace {

using simbody::BuiltSystem;
using simbody::Flaw;

// Values pass through Simbody's Rotation, Inertia shifts and back: a few
// ulps of the largest term (measured <= 2.3e-16 kg·m² on these arms).
constexpr double kBuildTol = 1e-14;

void expect_near3(const std::array<double, 3>& got, const std::array<double, 3>& want,
                  const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(got[k], want[k], kBuildTol) << what << "[" << k << "]";
}

class BuiltSystemEqualsTheArm : public ::testing::TestWithParam<std::string> {
 protected:
  Arm arm() const {
    if (GetParam() == "oblique_damped") return oblique_damped_arm();
    return model(GetParam());
  }
};

TEST_P(BuiltSystemEqualsTheArm, BodyByBody) {
  const Arm a = arm();
  const BuiltSystem s = simbody::inspect(a);
  ASSERT_EQ(static_cast<int>(s.bodies.size()), a.dof());
  double worst_inertia = 0.0;
  for (int i = 0; i < a.dof(); ++i) {
    SCOPED_TRACE("link " + std::to_string(i + 1));
    const Link& l = a.links[i];
    const simbody::BuiltBody& b = s.bodies[i];
    EXPECT_EQ(b.parent, i);  // a chain: link i hangs from link i-1 (0 = Ground)
    EXPECT_EQ(b.mobilizer, "Pin");
    EXPECT_EQ(b.nq, 1);
    EXPECT_EQ(b.nu, 1);
    EXPECT_EQ(b.mass, l.mass);
    expect_near3(b.com, {0.5 * l.length, 0, 0}, "com");
    const std::array<double, 6> want{l.ixx(), l.iyy(), l.izz(), 0, 0, 0};
    for (int k = 0; k < 6; ++k) {
      EXPECT_NEAR(b.central_inertia[k], want[k], kBuildTol) << "inertia " << k;
      worst_inertia = std::max(worst_inertia, std::abs(b.central_inertia[k] - want[k]));
    }
    expect_near3(b.joint_in_parent, {i == 0 ? 0.0 : a.links[i - 1].length, 0, 0}, "joint offset");
    expect_near3(b.axis_in_parent, l.axis, "Pin axis in the parent");
    expect_near3(b.axis_in_body, l.axis, "Pin axis in the link");
    expect_near3(b.body_origin_in_m, {0, 0, 0}, "link origin at the joint");
  }
  RecordProperty("worst_inertia_abs", std::to_string(worst_inertia));
  EXPECT_EQ(s.nq, a.dof());
  EXPECT_EQ(s.nu, a.dof());
  EXPECT_EQ(s.constraints, 0);
  EXPECT_EQ(s.gravity, a.gravity);
  EXPECT_EQ(s.gravity_zero_height, 0.0);  // U = 0 at the base height
  int damped = 0;
  for (int i = 0; i < a.dof(); ++i) {
    EXPECT_EQ(s.damping[i], a.links[i].damping) << "joint " << i + 1;
    damped += a.links[i].damping != 0.0;
  }
  // Gravity, one torque element per joint, one damper per damped joint:
  // no other force (no stray default damping).
  EXPECT_EQ(s.force_elements, 1 + a.dof() + damped);
}

INSTANTIATE_TEST_SUITE_P(Arms, BuiltSystemEqualsTheArm,
                         ::testing::Values("arm3", "arm2", "arm3_damped", "arm3d", "arm4_oblique",
                                           "oblique_damped"));

// The deliberate mistake Simbody invites: MassProperties wants inertia about
// the body origin. Handed a cuboid's central inertia unshifted, the central
// inertia Simbody derives from it (Iyy, Izz less m (a/2)²) breaks the
// triangle inequality for every link (Iyy' + Izz' = Ixx - m a²/3 < Ixx),
// and Simbody refuses it when it realizes the topology: an EngineError.
TEST(SimbodyCatches, AnUnshiftedInertiaIsRefusedBySimbody) {
  for (const char* name : {"arm3", "arm2"}) {
    try {
      simbody::inspect(model(name), Flaw::unshifted_inertia);
      ADD_FAILURE() << name << ": Simbody accepted an inertia that is not physical";
    } catch (const EngineError& e) {
      EXPECT_NE(std::string(e.what()).find("Inertia"), std::string::npos) << e.what();
    }
  }
}

// A mistake Simbody cannot see: the centre of mass left at the joint (a
// valid body, the wrong one). The read-back and the torques catch it.
TEST(SimbodyCatches, ACentreOfMassAtTheJoint) {
  const Arm a = model("arm3");
  const BuiltSystem s = simbody::inspect(a, Flaw::com_at_joint);
  for (int i = 0; i < a.dof(); ++i) EXPECT_GT(std::abs(s.bodies[i].com[0] - 0.5 * a.links[i].length), 0.1);
  const std::vector<double> q{0.1, 0.2, 0.3}, qd{0.5, -0.7, 0.9}, qdd{1, 2, 3};
  const Vector want = analytic::Lagrangian(a).inverse_dynamics(Eigen::Map<const Vector>(q.data(), 3),
                                                               Eigen::Map<const Vector>(qd.data(), 3),
                                                               Eigen::Map<const Vector>(qdd.data(), 3));
  auto error = [&](Flaw f) {
    const std::vector<double> tau = simbody::inverse_dynamics(a, f, q, qd, qdd);
    return max_abs(Eigen::Map<const Vector>(tau.data(), 3) - want);
  };
  const double right = error(Flaw::none), wrong = error(Flaw::com_at_joint);
  std::printf("arm3: right %.2e, COM at the joint %.2e N·m\n", right, wrong);
  EXPECT_LT(right, 1e-13);  // the contract's bar
  EXPECT_GT(wrong, 1.0);    // N·m: gravity's moment arms are gone
}

}  // namespace
}  // namespace crossdyn::test
