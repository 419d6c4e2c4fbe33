// From one scenario entry of the results to its plots and the CSVs they
// draw. The entry says which figures it offers ("figures": plot specs,
// docs/results-format.md); this draws any of them without knowing which
// scenario type wrote it.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "report/format.hpp"
#include "report/plots.hpp"

namespace crossdyn::report {

struct DataFile {
  std::string path;  // relative to the report directory: data/NAME.csv
  std::string text;
};

struct ScenarioFigures {
  std::vector<Plot> plots;
  std::vector<DataFile> data;
};

// File stems already taken, so that two names that sanitize alike stay apart.
class Names {
 public:
  std::string unique(const std::string& wanted);

 private:
  std::set<std::string> used_;
};

// `label` heads each plot title ("free_swing", or "free_swing on arm2");
// `stem` prefixes its files; `engines` are the labels of the results'
// engines, whose order gives each engine its colour in every plot. Every
// ok run's series are written as one CSV (data/STEM__ENGINE.csv).
ScenarioFigures scenario_figures(const Json& scenario, const std::string& label, const std::string& stem,
                                 const std::vector<std::string>& engines, Names& names);

}  // namespace crossdyn::report
