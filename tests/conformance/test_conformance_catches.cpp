// The conformance suite can fail, and this says how small an error it sees:
// the suite's own comparisons (checks.hpp) with its own bounds
// (tolerances.hpp), run against engines built from a deliberately wrong arm
// while the analytic model keeps the right one.
#include <gtest/gtest.h>

#include <cstdio>
#include <functional>
#include <map>
#include <optional>

#include "analytic/lagrangian.hpp"
#include "conformance/checks.hpp"
#include "conformance/suite.hpp"
#include "conformance/tolerances.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::conformance {
namespace {

Arm model(const char* name) {
  return load_arm_file(std::string(CROSSDYN_SOURCE_DIR) + "/models/" + name + ".yaml");
}

std::unique_ptr<Engine> make(const std::string& id, const Arm& arm, double dt) {
  EngineConfig config;
  config.dt = dt;
  return Registry::instance().create(EngineId::parse(id), arm, config);
}

std::string test_name(const std::string& id) {
  std::string s = id;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

std::vector<std::string> default_variants() {
  std::vector<std::string> ids;
  for (const LoadedEngine& e : Registry::instance().engines())
    ids.push_back(e.entry.name + ":" + e.entry.default_variant);
  return ids;
}

// Every variant the suite holds to its bounds (analytic:handout is wrong on
// purpose and has its own test below).
std::vector<std::string> suite_variants() {
  std::vector<std::string> ids;
  for (const LoadedEngine& e : Registry::instance().engines())
    for (const std::string& v : e.entry.variants)
      if (e.entry.name + ":" + v != "analytic:handout") ids.push_back(e.entry.name + ":" + v);
  return ids;
}

// Each of the suite's model-dependent checks, evaluated for one engine built
// from `arm` against the analytic model of `nominal`: residual and bound,
// for the checks the engine offers.
struct Outcome {
  double residual = 0.0;
  double bound = 0.0;
  bool caught() const { return !(residual < bound); }
};
using Outcomes = std::map<std::string, Outcome>;

// The suite's own checks (src/conformance/suite), so these figures are
// those of `crossdyn conformance` and of ctest's conformance suite.
Outcomes run_checks(const std::string& id, const Arm& arm, const Arm& nominal) {
  const Subject subject{id, [&](double dt) { return make(id, arm, dt); }};
  Outcomes out;
  for (const char* check :
       {"inverse_dynamics", "forward_dynamics", "mass_matrix", "bias", "energy", "one_step"}) {
    const CheckResult r = run_check(check, subject, nominal);
    if (r.status != "skip") out[check] = {r.residual, r.bound};
  }
  return out;
}

// ---------------------------------------------------------------------------
// A gross error: link 3 three times as wide (Izz_3 up by a factor
// 1 + 8 w²/(a² + w²) ≈ 1.05) fails every check the engine offers that can
// see it, in every class: by orders of magnitude where the bound is
// round-off. (Bias cannot: Izz enters M as a constant, so neither C nor G
// depends on it.)

class ConformanceCatches : public ::testing::TestWithParam<std::string> {};

TEST_P(ConformanceCatches, AWrongInertiaFailsTheSuite) {
  const Arm right = model("arm3");
  Arm wrong = right;
  wrong.links[2].width *= 3.0;
  const Outcomes out = run_checks(GetParam(), wrong, right);
  const EngineClass c = engine_class(make(GetParam(), right, 1e-3)->info());
  for (const auto& [check, o] : out) {
    if (check == "bias") continue;
    const double margin = c == EngineClass::reduced_float64 ? 100.0 : 1.0;
    EXPECT_GT(o.residual, margin * o.bound) << check << " (" << to_string(c) << ")";
  }
}

// Width and height swapped on every link (Iyy <-> Izz in the link frame):
// the adapter bug a planar arm cannot see. arm3's links have square cross
// sections, so there the swap changes nothing and every check passes; on
// arm3d (width != height, joints about y, z and x) it fails every check
// that sees inertia: inverse dynamics, mass matrix and energy, wherever
// offered.
TEST_P(ConformanceCatches, ASwappedWidthAndHeightFailsOnTheSpatialArmOnly) {
  auto swapped = [](Arm a) {
    for (Link& l : a.links) std::swap(l.width, l.height);
    return a;
  };
  const Arm planar = model("arm3");
  for (const auto& [check, o] : run_checks(GetParam(), swapped(planar), planar)) {
    EXPECT_FALSE(o.caught()) << "arm3: " << check << " " << o.residual << " vs " << o.bound;
  }
  const Arm spatial = model("arm3d");
  const Outcomes out = run_checks(GetParam(), swapped(spatial), spatial);
  int caught = 0;
  for (const auto& [check, o] : out) {
    std::printf("%s arm3d %s: residual %.2g, bound %.2g\n", GetParam().c_str(), check.c_str(), o.residual,
                o.bound);
    if (check == "inverse_dynamics" || check == "mass_matrix" || check == "energy") {
      EXPECT_TRUE(o.caught()) << "arm3d: " << check << " " << o.residual << " vs " << o.bound;
    }
    caught += o.caught();
  }
  EXPECT_GE(caught, 1);
}

INSTANTIATE_TEST_SUITE_P(Engines, ConformanceCatches, ::testing::ValuesIn(default_variants()),
                         [](const auto& p) { return test_name(p.param); });

// ---------------------------------------------------------------------------
// The smallest error each bound catches. The engine gets the arm with one
// quantity scaled by (1 + eps); eps runs over the decades 1e-1 .. 1e-14. A
// check "catches eps" when it fails for that eps and every larger one on the
// grid. Printed for every suite variant (the figures of tolerances.hpp's
// closing table):
//
//   ./conformance_tests --gtest_filter='*ConformanceSensitivity*' | grep catches

struct Perturbation {
  const char* name;
  std::function<void(Arm&, double)> apply;
};

const std::vector<Perturbation>& perturbations() {
  static const std::vector<Perturbation> all = {
      {"gravity",
       [](Arm& a, double eps) {
         for (double& g : a.gravity) g *= 1.0 + eps;
       }},
      // Mass of the middle link: its M entries and its share of G.
      {"link2_mass", [](Arm& a, double eps) { a.links[1].mass *= 1.0 + eps; }},
      // Width of the last link: Izz_3 only, by 2 eps w²/(a² + w²) = 0.014 eps.
      {"link3_width", [](Arm& a, double eps) { a.links[2].width *= 1.0 + eps; }},
  };
  return all;
}

// Checks that cannot see a perturbation at all: M does not depend on g;
// Izz enters M as a constant, so the bias C qd + G does not depend on it.
bool independent(const std::string& perturbation, const std::string& check) {
  return (perturbation == "gravity" && check == "mass_matrix") ||
         (perturbation == "link3_width" && check == "bias");
}

// check -> smallest eps caught (nullopt: not even 1e-1). Scans upwards from
// 1e-14 and stops once every check has failed; each check's figure is the
// first decade at which it fails (residuals grow linearly with eps above
// the nominal one).
using Smallest = std::map<std::string, std::optional<double>>;

Smallest smallest_caught(const std::string& id, const Perturbation& p) {
  const Arm nominal = model("arm3");
  Smallest smallest;
  for (int decade = 14; decade >= 1; --decade) {
    const double eps = std::pow(10.0, -decade);
    Arm wrong = nominal;
    p.apply(wrong, eps);
    bool all_caught = true;
    for (const auto& [check, o] : run_checks(id, wrong, nominal)) {
      if (independent(p.name, check)) continue;
      auto& s = smallest[check];
      if (!s && o.caught()) s = eps;
      all_caught = all_caught && s.has_value();
    }
    if (all_caught) break;
  }
  return smallest;
}

class ConformanceSensitivity : public ::testing::TestWithParam<std::string> {};

TEST_P(ConformanceSensitivity, SmallestErrorEachCheckCatches) {
  const std::string id = GetParam();
  const EngineInfo info = make(id, model("arm3"), 1e-3)->info();
  const EngineClass c = engine_class(info);
  const Outcomes nominal = run_checks(id, model("arm3"), model("arm3"));
  std::map<std::string, Smallest> found;
  for (const Perturbation& p : perturbations()) {
    found[p.name] = smallest_caught(id, p);
    for (const auto& [check, o] : nominal) {
      char caught[32] = "n/a (independent)";
      if (!independent(p.name, check)) {
        const std::optional<double> eps = found[p.name][check];
        if (eps)
          std::snprintf(caught, sizeof caught, "%.0e", *eps);
        else
          std::snprintf(caught, sizeof caught, "none");
      }
      std::printf("%-32s %-15s %-12s %-17s catches %-17s (bound %.1e, nominal residual %.2g)\n", id.c_str(),
                  to_string(c), p.name, check.c_str(), caught, o.bound, o.residual);
      RecordProperty(std::string(p.name) + "_" + check, caught);
    }
  }
  // What the policy promises, per class.
  auto expect_catches = [&](const char* perturbation, const std::string& check, double eps) {
    const auto& s = found[perturbation];
    auto it = s.find(check);
    if (it == s.end()) return;  // not offered
    EXPECT_TRUE(it->second && *it->second <= eps)
        << id << " " << check << " misses a " << eps << " relative " << perturbation << " error";
  };
  switch (c) {
    case EngineClass::reduced_float64:
      for (const char* check : {"one_step", "inverse_dynamics", "forward_dynamics", "bias", "energy"})
        expect_catches("gravity", check, 1e-6);
      for (const char* check :
           {"one_step", "inverse_dynamics", "forward_dynamics", "mass_matrix", "energy"}) {
        expect_catches("link2_mass", check, 1e-6);
        expect_catches("link3_width", check, 1e-4);  // Izz_3 off by 1.4e-6
      }
      break;
    case EngineClass::float32:
      for (const char* check : {"one_step", "inverse_dynamics", "forward_dynamics", "bias"})
        expect_catches("gravity", check, 1e-3);
      for (const char* check : {"one_step", "inverse_dynamics", "forward_dynamics", "mass_matrix"})
        expect_catches("link2_mass", check, 1e-3);
      break;
    case EngineClass::maximal:
      // Energy of a posed state uses the arm's own g and masses: formula
      // errors show at round-off. The one-step bound is the class's solver
      // bound and misses 0.1% (see tolerances.hpp): tests/engines/ode and
      // tests/engines/bullet catch that with trajectories.
      expect_catches("gravity", "energy", 1e-6);
      expect_catches("link2_mass", "energy", 1e-6);
      expect_catches("gravity", "one_step", 1e-2);
      expect_catches("link2_mass", "one_step", 1e-2);
      break;
  }
}

INSTANTIATE_TEST_SUITE_P(Engines, ConformanceSensitivity, ::testing::ValuesIn(suite_variants()),
                         [](const auto& p) { return test_name(p.param); });

// ---------------------------------------------------------------------------
// The handout's printed 2-link equations (analytic:handout) fail the
// inverse dynamics, mass matrix and bias checks of the suite.
TEST(ConformanceCatchesHandout, PrintedEquationsFailInverseMassAndBias) {
  const Arm arm = model("arm2");
  auto engine = make("analytic:handout", arm, 1e-3);
  const analytic::Lagrangian reference(arm);
  const EngineInfo info = engine->info();
  EXPECT_GT(inverse_dynamics_residual(*engine, reference).worst,
            1e6 * dynamics_tolerance(Quantity::inverse_dynamics, info));
  EXPECT_GT(mass_matrix_residual(*engine, reference).worst,
            1e6 * dynamics_tolerance(Quantity::mass_matrix, info));
  EXPECT_GT(bias_residual(*engine, reference).worst, 1e6 * dynamics_tolerance(Quantity::bias, info));
  // ... while gravity alone (bias at qd = 0) is printed right.
  const Vector q = (Vector(2) << 0.4, 0.9).finished();
  EXPECT_LT(relative(engine->bias(q, Vector::Zero(2)), reference.gravity_torque(q)),
            dynamics_tolerance(Quantity::bias, info));
}

}  // namespace
}  // namespace crossdyn::conformance
