// `crossdyn engines` and `crossdyn export` against the contract.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "support/run_command.hpp"

namespace crossdyn::testing {
namespace {

using ::testing::HasSubstr;

TEST(CliEngines, JsonListsEveryVariantWithVersionPrecisionCoordinatesAndCapabilities) {
  const CommandResult r = run_crossdyn("engines --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto all = nlohmann::json::parse(r.out);
  ASSERT_FALSE(all["engines"].empty());
  bool analytic = false;
  for (const auto& e : all["engines"]) {
    if (e["name"] == "analytic") {
      analytic = true;
      EXPECT_EQ(e["variants"].size(), 6u);
      EXPECT_EQ(e["default_variant"], "lagrange");
    }
    for (const auto& v : e["variants"]) {
      ASSERT_FALSE(v.contains("error")) << v["id"] << ": " << v["error"];
      for (const char* key :
           {"library", "version", "version_source", "precision", "coordinates", "integrator", "settings"})
        EXPECT_TRUE(v.contains(key)) << v["id"] << " lacks " << key;
      EXPECT_TRUE(v["version_source"] == "library" || v["version_source"] == "build") << v["id"];
      for (const char* cap : {"inverse_dynamics", "forward_dynamics", "mass_matrix", "bias", "energy",
                              "joint_separation", "tip_position", "tip_jacobian"}) {
        const std::string support = v["capabilities"][cap]["support"];
        EXPECT_TRUE(support == "native" || support == "derived" || support == "none")
            << v["id"] << " " << cap;
        if (support != "native") {
          EXPECT_TRUE(v["capabilities"][cap].contains("how")) << v["id"] << " " << cap;
        }
      }
    }
  }
  EXPECT_TRUE(analytic);
  EXPECT_TRUE(all["plugin_problems"].empty()) << all["plugin_problems"];
}

TEST(CliExport, MjcfEqualsTheCommittedModel) {
  const CommandResult list = run_crossdyn("engines --json");
  if (list.out.find("\"mujoco\"") == std::string::npos) GTEST_SKIP() << "the MuJoCo adapter is not built";
  const CommandResult r =
      run_crossdyn("export --model " + std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml --format mjcf");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, slurp(std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.xml"))
      << "regenerate: ./build/crossdyn export --model models/arm3.yaml --format mjcf > models/arm3.xml";
}

TEST(CliExport, UnknownFormatExitsTwo) {
  const CommandResult r =
      run_crossdyn("export --model " + std::string(CROSSDYN_SOURCE_DIR) + "/models/arm3.yaml --format urdf");
  EXPECT_EQ(r.status, 2);
  EXPECT_THAT(r.err, HasSubstr("--format 'urdf': no engine exports it"));
}

}  // namespace
}  // namespace crossdyn::testing
