// The model loader follows the contract exactly: one test per rule, each
// asserting that the message names the file, the line and the field.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "crossdyn/engine.hpp"
#include "model/model_file.hpp"

namespace crossdyn {
namespace {

using ::testing::HasSubstr;

const char* kGood = R"(name: arm3
gravity: [0.0, -9.81, 0.0]
links:
  - {length: 1.0, width: 0.05, height: 0.05, mass: 2.0}
  - {length: 0.8, width: 0.05, height: 0.05, mass: 1.5}
  - {length: 0.6, width: 0.05, height: 0.05, mass: 1.0, damping: 0.0}
)";

std::string error_of(const std::string& text) {
  try {
    parse_arm_yaml(text, "m.yaml", "m");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// Replaces the first occurrence of `from` in the good model.
std::string good_with(const std::string& from, const std::string& to) {
  std::string s = kGood;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

TEST(ModelFile, CommittedDefaultArmsMatchTheContract) {
  const Arm arm3 = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml");
  const Arm expected = default_arm();
  ASSERT_EQ(arm3.dof(), 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(arm3.links[i].length, expected.links[i].length);
    EXPECT_EQ(arm3.links[i].width, expected.links[i].width);
    EXPECT_EQ(arm3.links[i].height, expected.links[i].height);
    EXPECT_EQ(arm3.links[i].mass, expected.links[i].mass);
    EXPECT_EQ(arm3.links[i].damping, 0.0);
  }
  EXPECT_EQ(arm3.gravity, expected.gravity);
  EXPECT_EQ(arm3.name, "arm3");
  const Arm arm2 = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm2.yaml");
  ASSERT_EQ(arm2.dof(), 2);
  EXPECT_EQ(arm2.links[1].length, 0.8);
  EXPECT_EQ(arm2.links[1].mass, 1.5);
}

TEST(ModelFile, NameDefaultsToTheStemAndGravityToMinusY) {
  const Arm a =
      parse_arm_yaml("links:\n  - {length: 1, width: 0.1, height: 0.1, mass: 1}\n", "x/short.yaml", "short");
  EXPECT_EQ(a.name, "short");
  EXPECT_EQ(a.gravity, (std::array<double, 3>{0.0, -9.81, 0.0}));
  EXPECT_EQ(a.links[0].damping, 0.0);
}

TEST(ModelFile, UnknownTopLevelKey) {
  EXPECT_THAT(error_of(good_with("gravity:", "gravty:")), HasSubstr("m.yaml:2: gravty: unknown key"));
}
TEST(ModelFile, UnknownLinkKey) {
  EXPECT_THAT(error_of(good_with("mass: 1.5", "mas: 1.5")), HasSubstr("m.yaml:5: links[1].mas: unknown key"));
}
TEST(ModelFile, MissingField) {
  EXPECT_THAT(error_of(good_with(", mass: 1.5", "")), HasSubstr("m.yaml:5: links[1].mass: missing"));
}
TEST(ModelFile, MissingLinks) { EXPECT_THAT(error_of("name: x\n"), HasSubstr("links: missing")); }
TEST(ModelFile, NonFiniteValue) {
  EXPECT_THAT(error_of(good_with("length: 0.8", "length: .inf")),
              HasSubstr("m.yaml:5: links[1].length: must be finite"));
  EXPECT_THAT(error_of(good_with("length: 0.8", "length: .nan")),
              HasSubstr("links[1].length: must be finite"));
  EXPECT_THAT(error_of(good_with("-9.81", ".nan")), HasSubstr("m.yaml:2: gravity[1]: must be finite"));
}
TEST(ModelFile, NotANumber) {
  EXPECT_THAT(error_of(good_with("width: 0.05", "width: thin")),
              HasSubstr("m.yaml:4: links[0].width: 'thin' is not a number"));
}
TEST(ModelFile, ZeroValue) {
  EXPECT_THAT(error_of(good_with("height: 0.05", "height: 0")),
              HasSubstr("m.yaml:4: links[0].height: must be > 0"));
}
TEST(ModelFile, NegativeValue) {
  EXPECT_THAT(error_of(good_with("mass: 2.0", "mass: -2.0")),
              HasSubstr("m.yaml:4: links[0].mass: must be > 0"));
}
TEST(ModelFile, NegativeDamping) {
  EXPECT_THAT(error_of(good_with("damping: 0.0", "damping: -0.1")),
              HasSubstr("m.yaml:6: links[2].damping: must be >= 0"));
}
TEST(ModelFile, NoLinks) {
  EXPECT_THAT(error_of("links: []\n"), HasSubstr("m.yaml:1: links: the arm needs at least 1 link"));
}
TEST(ModelFile, TooManyLinks) {
  std::string text = "links:\n";
  for (int i = 0; i < 65; ++i) text += "  - {length: 1, width: 0.1, height: 0.1, mass: 1}\n";
  EXPECT_THAT(error_of(text), HasSubstr("links: 65 links, at most 64 allowed"));
  text = "links:\n";
  for (int i = 0; i < 64; ++i) text += "  - {length: 1, width: 0.1, height: 0.1, mass: 1}\n";
  EXPECT_EQ(parse_arm_yaml(text, "m.yaml", "m").dof(), 64);
}
TEST(ModelFile, GravityNeedsThreeNumbers) {
  EXPECT_THAT(error_of(good_with("[0.0, -9.81, 0.0]", "[0.0, -9.81]")),
              HasSubstr("m.yaml:2: gravity: must be a list of 3"));
}
TEST(ModelFile, LinkMustBeAMapping) {
  EXPECT_THAT(error_of("links:\n  - 3\n"), HasSubstr("m.yaml:2: links[0]: must be a mapping"));
}
TEST(ModelFile, InvalidYaml) {
  EXPECT_THAT(error_of("links: [\n  - {length: 1\n"), HasSubstr("m.yaml:"));
  EXPECT_THAT(error_of("links: [\n  - {length: 1\n"), HasSubstr("not valid YAML"));
}
TEST(ModelFile, UnreadableFile) {
  try {
    load_arm_file("/nonexistent/arm.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/arm.yaml: cannot open model file"));
  }
}

}  // namespace
}  // namespace crossdyn
