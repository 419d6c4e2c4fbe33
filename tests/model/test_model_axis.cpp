// Joint axes in model files (contract, "Spatial arms"): one test per rule,
// each asserting that the message names file:line: links[i].axis, plus the
// committed spatial models and one bad axis through the CLI (exit status 2).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "crossdyn/engine.hpp"
#include "model/model_file.hpp"
#include "support/run_command.hpp"

namespace crossdyn {
namespace {

using ::testing::HasSubstr;
using Axis = std::array<double, 3>;

// Line 4 is links[0], line 5 links[1]; `AXIS` is replaced in links[1].
const char* kTemplate = R"(name: spatial
gravity: [0.0, -9.81, 0.0]
links:
  - {length: 1.0, width: 0.10, height: 0.05, mass: 2.0}
  - {length: 0.8, width: 0.08, height: 0.05, mass: 1.5, axis: AXIS}
)";

std::string with_axis(const std::string& axis) {
  std::string s = kTemplate;
  return s.replace(s.find("AXIS"), 4, axis);
}

Arm parse(const std::string& axis) { return parse_arm_yaml(with_axis(axis), "m.yaml", "m"); }

std::string axis_error_of(const std::string& axis) {
  try {
    parse(axis);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

double norm(const Axis& k) { return std::sqrt(k[0] * k[0] + k[1] * k[1] + k[2] * k[2]); }

TEST(ModelAxis, DefaultsToZSoAnArmWithoutAxesIsPlanar) {
  const Arm a = parse_arm_yaml("links:\n  - {length: 1, width: 0.1, height: 0.1, mass: 1}\n", "m.yaml", "m");
  EXPECT_EQ(a.links[0].axis, (Axis{0.0, 0.0, 1.0}));
  EXPECT_TRUE(a.is_planar());
  EXPECT_TRUE(load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml").is_planar());
}

TEST(ModelAxis, NamedAxesAreStoredExactly) {
  EXPECT_EQ(parse("x").links[1].axis, (Axis{1.0, 0.0, 0.0}));
  EXPECT_EQ(parse("y").links[1].axis, (Axis{0.0, 1.0, 0.0}));
  EXPECT_EQ(parse("z").links[1].axis, (Axis{0.0, 0.0, 1.0}));
  EXPECT_TRUE(parse("z").is_planar());
  EXPECT_FALSE(parse("x").is_planar());
  // The other link keeps its default.
  EXPECT_EQ(parse("x").links[0].axis, (Axis{0.0, 0.0, 1.0}));
}

TEST(ModelAxis, UnitVectorIsAcceptedAndScaledToLengthOne) {
  const Axis k = parse("[0.48, 0.6, 0.64]").links[1].axis;
  EXPECT_NEAR(k[0], 0.48, 1e-16);
  EXPECT_NEAR(k[1], 0.6, 1e-16);
  EXPECT_NEAR(k[2], 0.64, 1e-16);
  EXPECT_NEAR(norm(k), 1.0, 2.3e-16);  // one ulp of 1 either side
  // A coordinate vector written as a list is stored exactly, sign included.
  EXPECT_EQ(parse("[0, 0, 1]").links[1].axis, (Axis{0.0, 0.0, 1.0}));
  EXPECT_EQ(parse("[0, -1, 0]").links[1].axis, (Axis{0.0, -1.0, 0.0}));
}

TEST(ModelAxis, LengthWithin1e9OfOneIsAcceptedAndNormalised) {
  EXPECT_EQ(parse("[0, 0, 1.0000000005]").links[1].axis, (Axis{0.0, 0.0, 1.0}));
  EXPECT_EQ(parse("[0, 0, 0.9999999995]").links[1].axis, (Axis{0.0, 0.0, 1.0}));
}

TEST(ModelAxis, LengthMoreThan1e9FromOne) {
  EXPECT_THAT(axis_error_of("[1, 1, 0]"), HasSubstr("m.yaml:5: links[1].axis: must be a unit vector"));
  EXPECT_THAT(axis_error_of("[1, 1, 0]"), HasSubstr("1.4142135623730951"));
  EXPECT_THAT(axis_error_of("[0, 0, 1.000000002]"),
              HasSubstr("m.yaml:5: links[1].axis: must be a unit vector"));
}

TEST(ModelAxis, ZeroVector) {
  EXPECT_THAT(axis_error_of("[0, 0, 0]"),
              HasSubstr("m.yaml:5: links[1].axis: the zero vector has no direction"));
}

TEST(ModelAxis, UnknownName) {
  EXPECT_THAT(axis_error_of("w"), HasSubstr("m.yaml:5: links[1].axis: unknown axis 'w'"));
  EXPECT_THAT(axis_error_of("X"),
              HasSubstr("m.yaml:5: links[1].axis: unknown axis 'X'"));  // names are lower case
  EXPECT_THAT(axis_error_of("1"), HasSubstr("m.yaml:5: links[1].axis: unknown axis '1'"));
}

TEST(ModelAxis, NotThreeNumbers) {
  EXPECT_THAT(axis_error_of("[0, 1]"), HasSubstr("m.yaml:5: links[1].axis: a vector needs 3 numbers"));
  EXPECT_THAT(axis_error_of("[0, 0, 1, 0]"), HasSubstr("m.yaml:5: links[1].axis: a vector needs 3 numbers"));
  EXPECT_THAT(axis_error_of("[0, up, 0]"),
              HasSubstr("m.yaml:5: links[1].axis: component 2 'up' is not a number"));
  EXPECT_THAT(axis_error_of("[0, [1], 0]"),
              HasSubstr("m.yaml:5: links[1].axis: component 2 must be a number"));
}

TEST(ModelAxis, NotFinite) {
  EXPECT_THAT(axis_error_of("[0, .nan, 1]"),
              HasSubstr("m.yaml:5: links[1].axis: component 2 must be finite"));
  EXPECT_THAT(axis_error_of("[.inf, 0, 0]"),
              HasSubstr("m.yaml:5: links[1].axis: component 1 must be finite"));
  EXPECT_THAT(axis_error_of("[0, 0, -.inf]"),
              HasSubstr("m.yaml:5: links[1].axis: component 3 must be finite"));
}

TEST(ModelAxis, NeitherAScalarNorAList) {
  EXPECT_THAT(axis_error_of("{x: 1}"),
              HasSubstr("m.yaml:5: links[1].axis: must be x, y, z or a unit vector"));
  EXPECT_THAT(axis_error_of("~"), HasSubstr("m.yaml:5: links[1].axis: must be x, y, z or a unit vector"));
}

TEST(ModelAxis, ValidateArmChecksAxesOfArmsBuiltInCode) {
  Arm arm = default_arm();
  arm.links[2].axis = {0.0, 0.0, 0.0};
  EXPECT_THROW(
      {
        try {
          validate_arm(arm, "code");
        } catch (const InputError& e) {
          EXPECT_THAT(e.what(), HasSubstr("code: links[2].axis: must be a unit vector"));
          throw;
        }
      },
      InputError);
  arm.links[2].axis = {0.0, NAN, 1.0};
  EXPECT_THROW(validate_arm(arm, "code"), InputError);
  arm.links[2].axis = {0.6, 0.8, 0.0};
  EXPECT_NO_THROW(validate_arm(arm, "code"));
}

TEST(ModelAxis, CommittedArm3dIsTheContractsArm) {
  const Arm a = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3d.yaml");
  EXPECT_EQ(a.name, "arm3d");
  EXPECT_EQ(a.gravity, (Axis{0.0, -9.81, 0.0}));
  ASSERT_EQ(a.dof(), 3);
  const double want[3][4] = {{1.0, 0.10, 0.05, 2.0}, {0.8, 0.08, 0.05, 1.5}, {0.6, 0.06, 0.04, 1.0}};
  const Axis axes[3] = {{0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}};
  for (int i = 0; i < 3; ++i) {
    const Link& l = a.links[i];
    EXPECT_EQ(l.length, want[i][0]);
    EXPECT_EQ(l.width, want[i][1]);
    EXPECT_EQ(l.height, want[i][2]);
    EXPECT_EQ(l.mass, want[i][3]);
    EXPECT_EQ(l.damping, 0.0);
    EXPECT_EQ(l.axis, axes[i]);
  }
  EXPECT_FALSE(a.is_planar());
}

TEST(ModelAxis, CommittedObliqueArmHasUnitObliqueAxesAndFlatLinks) {
  const Arm a = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm4_oblique.yaml");
  ASSERT_EQ(a.dof(), 4);
  int oblique = 0;
  for (const Link& l : a.links) {
    EXPECT_NEAR(norm(l.axis), 1.0, 2.3e-16);
    EXPECT_NE(l.width, l.height);  // so Ixx, Iyy and Izz all differ
    oblique += l.axis[0] != 0.0 && l.axis[1] != 0.0 && l.axis[2] != 0.0;
  }
  EXPECT_EQ(oblique, 2);
  EXPECT_NEAR(a.links[3].axis[1], -3.0 / 7.0, 1e-16);
}

TEST(ModelAxis, BadAxisThroughTheCliExitsTwoNamingFileLineAndField) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / ("crossdyn-axis-" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(path) << with_axis("[1, 1, 0]");
  const testing::CommandResult r =
      testing::run_crossdyn("inverse --model " + path.string() + " --engine analytic --input -",
                            "q1,q2,qd1,qd2,qdd1,qdd2\n0,0,0,0,0,0\n");
  fs::remove(path);
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr(path.string() + ":5: links[1].axis: must be a unit vector"));
  EXPECT_EQ(r.out, "");
}

}  // namespace
}  // namespace crossdyn
