// The conformance suite under ctest: every check of src/conformance/suite
// (the same checks and bounds `crossdyn conformance --plugin` runs on any
// plugin), for every engine variant the build produced, the analytic model
// included, on every conformance model. An unsupported capability is a skip
// carrying the engine's own reason, never a silent pass. Set
// CROSSDYN_TOLERANCE_SCALE=0 to make every numeric check fail and print its
// measured residual.
#include <gtest/gtest.h>

#include "conformance/suite.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::conformance {
namespace {

struct Case {
  std::string engine;  // canonical id
  std::string model;   // models/<model>.yaml
  std::string check;   // one of check_names()
};

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (const LoadedEngine& e : Registry::instance().engines())
    for (const std::string& v : e.entry.variants) {
      const std::string id = e.entry.name + ":" + v;
      if (deliberately_wrong(id)) continue;
      for (const std::string& model : conformance_models())
        for (const std::string& check : check_names()) cases.push_back({id, model, check});
    }
  return cases;
}

std::string case_name(const ::testing::TestParamInfo<Case>& p) {
  std::string s = p.param.engine + "_" + p.param.model + "_" + p.param.check;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.engine << " on " << c.model << ": " << c.check; }

class Conformance : public ::testing::TestWithParam<Case> {};

TEST_P(Conformance, Check) {
  const Case& c = GetParam();
  const Arm arm = load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + c.model + ".yaml");
  const Subject subject{c.engine, [&](double dt) {
                          EngineConfig config;
                          config.dt = dt;
                          return Registry::instance().create(EngineId::parse(c.engine), arm, config);
                        }};
  const CheckResult r = run_check(c.check, subject, arm);
  if (!std::isnan(r.residual)) RecordProperty("worst_residual", std::to_string(r.residual));
  if (r.status == "skip") GTEST_SKIP() << c.engine << ": " << r.detail;
  EXPECT_EQ(r.status, "pass") << c.check << ": " << r.detail;
}

INSTANTIATE_TEST_SUITE_P(Engines, Conformance, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace crossdyn::conformance
