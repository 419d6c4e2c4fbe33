// Plugins that are wrong in one way each (tests/reliability/odd_plugin.cpp,
// CMake's corrupt and truncated .so), in one directory beside a good one: `crossdyn
// engines` gives each its one-line reason and still loads the rest (the
// in-tree engines, `good`, and the first `twin`).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "crossdyn/engine.hpp"
#include "support/run_command.hpp"

namespace crossdyn {
namespace {

using crossdyn::testing::run_crossdyn;
using ::testing::HasSubstr;

// The problems of `file` ("PATH/file: reason"), from `crossdyn engines --json`.
std::vector<std::string> problems_of(const nlohmann::json& all, const std::string& file) {
  std::vector<std::string> out;
  for (const auto& p : all["plugin_problems"])
    if (p.get<std::string>().find("/" + file + ": ") != std::string::npos) out.push_back(p);
  return out;
}

class OddPlugins : public ::testing::Test {
 protected:
  // Both runs once for the suite. Their status is checked in each test's
  // SetUp, not here: a failed assertion in SetUpTestSuite makes gtest skip
  // the tests, and ctest counts a skip as no failure (a crossdyn dying of
  // SIGBUS passed that way once).
  static void SetUpTestSuite() {
    json_ = run_crossdyn_env("engines --json");
    table_ = run_crossdyn_env("engines");
    if (json_.status == 0) all_ = nlohmann::json::parse(json_.out);
  }
  void SetUp() override {
    ASSERT_EQ(json_.status, 0) << "crossdyn engines --json: " << json_.err;
    ASSERT_EQ(table_.status, 0) << "crossdyn engines: " << table_.err;
  }
  static crossdyn::testing::CommandResult run_crossdyn_env(const std::string& args) {
    // run_crossdyn puts the executable first; the variable goes through env.
    ::setenv("CROSSDYN_PLUGIN_PATH", CROSSDYN_ODD_PLUGIN_DIR, 1);
    auto r = run_crossdyn(args);
    ::unsetenv("CROSSDYN_PLUGIN_PATH");
    return r;
  }
  static crossdyn::testing::CommandResult json_, table_;
  static nlohmann::json all_;

  // The one problem of `file`, also printed by the plain table on stderr.
  static std::string only_problem(const std::string& file) {
    const auto ps = problems_of(all_, file);
    EXPECT_EQ(ps.size(), 1u) << file << ": " << all_["plugin_problems"].dump();
    if (ps.empty()) return "";
    EXPECT_EQ(ps[0].find('\n'), std::string::npos) << "not one line: " << ps[0];
    EXPECT_THAT(table_.err, HasSubstr("crossdyn: plugin problem: " + ps[0]));
    return ps[0];
  }
  static bool loaded(const std::string& name, const std::string& file) {
    for (const auto& e : all_["engines"])
      if (e["name"] == name) return e["plugin"].get<std::string>().find(file) != std::string::npos;
    return false;
  }
};
crossdyn::testing::CommandResult OddPlugins::json_, OddPlugins::table_;
nlohmann::json OddPlugins::all_;

TEST_F(OddPlugins, CorruptLibraryIsRefusedWithTheLoaderReason) {
  EXPECT_THAT(only_problem("crossdyn-corrupt.so"), HasSubstr("cannot load"));
}

// A real plugin cut after 4 kB faulted inside dlopen (SIGBUS, status 135)
// before the registry checked the ELF headers (src/engine/elf_check.hpp).
TEST_F(OddPlugins, TruncatedLibraryIsRefusedBeforeTheLoaderTouchesIt) {
  const std::string why = only_problem("crossdyn-truncated.so");
  EXPECT_THAT(why, HasSubstr("cannot load: truncated: the file has 4096 bytes but loadable segment"));
  EXPECT_EQ(table_.status, 0) << "the registry survives it";
}

TEST_F(OddPlugins, LibraryWithoutTheFactoryIsNotAPlugin) {
  EXPECT_THAT(only_problem("crossdyn-no-symbol.so"), HasSubstr("no crossdyn_plugin_v1 symbol"));
}

TEST_F(OddPlugins, PluginForAnotherAbiIsRefused) {
  EXPECT_THAT(only_problem("crossdyn-other-abi.so"),
              HasSubstr("plugin ABI " + std::to_string(kPluginAbiVersion + 1) + ", crossdyn expects " +
                        std::to_string(kPluginAbiVersion)));
  EXPECT_FALSE(loaded("otherabi", "other-abi"));
}

TEST_F(OddPlugins, SecondPluginClaimingAnEngineNameIsIgnored) {
  EXPECT_THAT(only_problem("crossdyn-twin-b.so"), HasSubstr("engine 'twin' already provided by"));
  EXPECT_TRUE(loaded("twin", "crossdyn-twin-a.so")) << "the first claim wins (files load in name order)";
  EXPECT_TRUE(problems_of(all_, "crossdyn-twin-a.so").empty());
}

TEST_F(OddPlugins, TheOthersStillLoad) {
  EXPECT_TRUE(loaded("good", "crossdyn-good.so"));
  EXPECT_TRUE(loaded("analytic", "crossdyn-analytic.so"));
  EXPECT_EQ(all_["plugin_problems"].size(), 5u) << all_["plugin_problems"].dump();
  EXPECT_THAT(table_.out, HasSubstr("good:still"));
  EXPECT_THAT(table_.out, HasSubstr("twin:still"));
  EXPECT_EQ(table_.status, 0);
}

}  // namespace
}  // namespace crossdyn
