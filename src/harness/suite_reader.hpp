// Reading a suite file: every error names the file, the line and the field
// ("s.yaml:12: scenarios.swing.q0: 2 values, the arm has 3 joints"). The
// suite parser (suite.cpp) reads the common keys with a Reader; each scenario
// unit (src/harness/scenarios/) reads its own keys through a ScenarioInput.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "crossdyn/arm.hpp"
#include "harness/references.hpp"

namespace crossdyn::harness {

// One model of a suite.
struct SuiteModel {
  std::string name;  // the arm's name (its `name:`, else the file's stem); unique in the suite
  std::string file;  // resolved relative to the suite file
  Arm arm;
};

// Typed reads of YAML nodes; each failure is an InputError "source:line: field: what".
struct Reader {
  std::string source;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& field, const std::string& what) const;
  // `map` must be a mapping whose keys are all in `allowed`.
  void keys(const YAML::Node& map, const std::string& where, const std::set<std::string>& allowed) const;
  double number(const YAML::Node& n, const std::string& field) const;
  double positive(const YAML::Node& n, const std::string& field) const;
  // A whole number in lo..hi (both at most 1e9, so the int is exact).
  int whole(const YAML::Node& n, const std::string& field, int lo, int hi) const;
  std::vector<double> numbers(const YAML::Node& n, const std::string& field) const;
  std::string text(const YAML::Node& n, const std::string& field) const;
};

// The suite key `reference: {precision: double | long double | quad,
// tolerance: T}`; either may be left out (ReferenceSettings' defaults). A
// tolerance below 16 unit roundoffs of its precision cannot be met and is
// refused, naming the line.
ReferenceSettings read_reference_settings(const Reader& r, const YAML::Node& n);

// One joint vector per model [unit of the key]: from a plain list, which must
// fit every model, or from a mapping keyed by model name.
struct JointValues {
  std::map<std::string, std::vector<double>> by_model;
  bool empty() const { return by_model.empty(); }
  const std::vector<double>& of(const SuiteModel& m) const;
  Eigen::VectorXd vector(const SuiteModel& m) const;
};

// The keys of one scenario entry, as its unit reads them. Every key a unit
// asks about is an allowed key; a key in the entry that no read asked about
// is an error (`finish`), so a typo never passes silently. Fields in
// messages are "scenarios.NAME.KEY".
class ScenarioInput {
 public:
  ScenarioInput(const Reader& reader, const YAML::Node& entry, std::string where, std::string at,
                std::vector<const SuiteModel*> models);

  // The models this scenario runs on.
  const std::vector<const SuiteModel*>& models() const { return models_; }
  const std::string& name() const { return at_; }  // "scenarios.NAME", for messages

  bool has(const std::string& key);
  double number(const std::string& key, double fallback);
  double positive(const std::string& key, double fallback);
  int count(const std::string& key, int fallback);                              // a positive integer
  std::uint64_t seed(const std::string& key, std::uint64_t fallback);           // an integer >= 0
  std::vector<double> positives(const std::string& key, std::size_t at_least);  // required
  std::string text(const std::string& key, const std::string& fallback);
  // One value per joint for every model. Absent: every entry `fill` if
  // given, else a "missing" error.
  JointValues joints(const std::string& key, const double* fill);
  JointValues joints(const std::string& key) { return joints(key, nullptr); }
  JointValues joints(const std::string& key, double fill) { return joints(key, &fill); }

  // An error at `key` (its line if present, else the entry's).
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  // Throws for the first key of the entry that no read asked about.
  void finish() const;
  // Keys that the suite parser reads itself (name, type, engines, ...).
  void allow(const std::set<std::string>& keys) { asked_.insert(keys.begin(), keys.end()); }

 private:
  YAML::Node node(const std::string& key);
  std::string field(const std::string& key) const { return at_ + "." + key; }

  const Reader& reader_;
  const YAML::Node entry_;  // const: a lookup never inserts a key
  std::string where_, at_;
  std::vector<const SuiteModel*> models_;
  std::set<std::string> asked_;
};

}  // namespace crossdyn::harness
