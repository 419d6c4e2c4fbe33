// From one scenario of the results to its plots and the CSVs they draw.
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

// `model` is the results' model block (for the energy scale in captions);
// `engines` the labels of the results' engines, whose order gives each engine
// its colour in every plot.
ScenarioFigures scenario_figures(const Json& scenario, const Json& model,
                                 const std::vector<std::string>& engines, Names& names);

}  // namespace crossdyn::report
