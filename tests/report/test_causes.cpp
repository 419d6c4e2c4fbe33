// Likely causes (issue 16): each rule against a configuration broken on
// purpose. Bullet's velocity clamp and its default damping are real runs;
// the inertia and order rules read documents with the figures such a
// failure shows (no engine option here gives one engine a wrong inertia or
// holds its forces over an RK4 step).
#include <gtest/gtest.h>

#include "results/causes.hpp"
#include "support/run_command.hpp"

using crossdyn::results::Json;
using crossdyn::testing::run_crossdyn;

namespace {

bool has(const std::vector<crossdyn::results::Cause>& causes, const std::string& engine,
         const std::string& rule) {
  for (const auto& c : causes)
    if (c.engine == engine && c.rule == rule) return true;
  return false;
}

Json check(const std::string& scenario, const std::string& metric, double measured,
           const std::string& status) {
  return {{"engine", "e"},        {"model", "arm3"},    {"scenario", scenario}, {"metric", metric},
          {"measured", measured}, {"threshold", 1e-12}, {"status", status},     {"reason", ""}};
}

Json document(Json metrics_id, Json metrics_sweep, Json checks) {
  return {{"engines", Json::array({{{"label", "e"}, {"info", {{"precision", "float64"}}}}})},
          {"scenarios",
           Json::array(
               {{{"name", "inverse_dynamics"},
                 {"model", "arm3"},
                 {"params", {{"type", "inverse_dynamics"}}},
                 {"runs", Json::array({{{"engine", "e"}, {"status", "ok"}, {"metrics", metrics_id}}})}},
                {{"name", "timestep_sweep"},
                 {"model", "arm3"},
                 {"params", {{"type", "timestep_sweep"}}},
                 {"runs", Json::array({{{"engine", "e"}, {"status", "ok"}, {"metrics", metrics_sweep}}})}}})},
          {"checks", checks}};
}

}  // namespace

TEST(LikelyCauses, BulletClampAndDampingGetTheirRules) {
  const auto r =
      run_crossdyn("validate " + std::string(CROSSDYN_SOURCE_DIR) +
                   "/tests/report/data/causes_bullet.yaml --out " + ::testing::TempDir() + "causes");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.out.find("bullet-clamped on arm3: inverse dynamics agrees"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("bullet-damped on arm3: only the velocity-dependent terms differ"), std::string::npos)
      << r.out;
  // The damped engine's torque disagrees, so the stepping rule is not its cause.
  EXPECT_EQ(r.out.find("bullet-damped on arm3: inverse dynamics agrees"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("bullet-clamped on arm3: only the velocity"), std::string::npos) << r.out;
}

TEST(LikelyCauses, InertiaWhenOnlyTheMassMatrixDiffers) {
  // The figures of arm3 with link 2's Izz 10% off in one engine: M 3e-2
  // relative, gravity exact.
  const Json doc = document(
      {{"mass_matrix_max_rel", 3e-2}, {"gravity_max_rel", 1e-16}, {"torque_max_rel", 2e-2}}, Json::object(),
      Json::array({check("inverse_dynamics", "mass_matrix_max_rel", 3e-2, "fail"),
                   check("inverse_dynamics", "gravity_max_rel", 1e-16, "pass"),
                   check("inverse_dynamics", "torque_max_rel", 2e-2, "fail")}));
  const auto causes = crossdyn::results::likely_causes(doc);
  EXPECT_TRUE(has(causes, "e", "inertia"));
  EXPECT_FALSE(has(causes, "e", "velocity-dependent force"));
  EXPECT_FALSE(has(causes, "e", "stepping"));
  // Gravity wrong too: a mass or centre of mass, not (only) an inertia.
  const Json both = document({{"mass_matrix_max_rel", 3e-2}, {"gravity_max_rel", 1e-2}}, Json::object(),
                             Json::array({check("inverse_dynamics", "mass_matrix_max_rel", 3e-2, "fail"),
                                          check("inverse_dynamics", "gravity_max_rel", 1e-2, "fail")}));
  EXPECT_FALSE(has(crossdyn::results::likely_causes(both), "e", "inertia"));
}

TEST(LikelyCauses, FirstOrderWhereFourthIsDeclared) {
  const Json doc =
      document({{"torque_max_rel", 1e-15}}, {{"convergence_order", 1.0}, {"expected_order", 4.0}},
               Json::array({check("timestep_sweep", "convergence_order_error", 3.0, "fail")}));
  EXPECT_TRUE(has(crossdyn::results::likely_causes(doc), "e", "order"));
  // Fourth order as declared: no cause, even with a failed check elsewhere.
  const Json fine =
      document({{"torque_max_rel", 1e-15}}, {{"convergence_order", 3.99}, {"expected_order", 4.0}},
               Json::array({check("timestep_sweep", "convergence_order_error", 0.2, "fail")}));
  EXPECT_FALSE(has(crossdyn::results::likely_causes(fine), "e", "order"));
}
