// The conformance suite under ctest: every check of src/conformance/suite
// (the same checks and bounds `crossdyn conformance --plugin` runs on any
// plugin), for every engine variant the build produced, the analytic model
// included, on every conformance model. An unsupported capability is a skip
// carrying the engine's own reason, never a silent pass. Set
// CROSSDYN_TOLERANCE_SCALE=0 to make every numeric check fail and print its
// measured residual.
#include <fmt/core.h>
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

// Disagreements that are the engine's, measured and explained: the suite
// must keep reporting them (the check has to fail here; if it ever passes,
// drop the entry). dWorldQuickStep's default 20 SOR iterations do not
// converge on spatial chains with light links: one step from rest is off by
// 2.6e-2 (arm3d) and 0.42 (arm4_oblique) against the bound 2e-3 (200
// iterations: 8.4e-3, 5.3e-2; 2000: 7.0e-7, 2.4e-7, a pass; 20000:
// dWorldStep's 7.1e-9, 2.4e-7, the CFM bias). docs/engines.md, ode;
// tests/engines/ode/test_ode_spatial_figures.cpp.
// bullet-rigid's default 10 sequential-impulse iterations likewise: 5.1e-3
// (arm3d) and 0.386 (arm4_oblique); converged (more iterations, erp 0) it
// leaves only an O(dt^4) term of the position update, 5.7e-11 and 6.3e-10
// at dt 1e-3. docs/engines.md, bullet; tests/engines/bullet/rigid_spatial_test.cpp.
bool known_disagreement(const Case& c) {
  const bool maximal_default_solver = c.engine == "ode:quickstep" || c.engine.rfind("bullet-rigid", 0) == 0;
  return maximal_default_solver && c.check == "one_step" && (c.model == "arm3d" || c.model == "arm4_oblique");
}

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
  if (!std::isnan(r.residual))
    RecordProperty("worst_residual",
                   fmt::format("{:.3g}", r.residual));  // to_string would print 1e-15 as 0.000000
  if (r.status == "skip") GTEST_SKIP() << c.engine << ": " << r.detail;
  EXPECT_EQ(r.status, known_disagreement(c) ? "fail" : "pass") << c.check << ": " << r.detail;
}

INSTANTIATE_TEST_SUITE_P(Engines, Conformance, ::testing::ValuesIn(all_cases()), case_name);

}  // namespace
}  // namespace crossdyn::conformance
