// From one scenario entry of the results to its plots and the CSVs they
// draw. The entry says which figures it offers ("figures": plot specs,
// docs/results-format.md); this draws any of them without knowing which
// scenario type wrote it.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "report/document.hpp"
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
  // Arm-motion animations (animation.hpp): the figure and its SVG text.
  std::vector<std::pair<Figure, std::string>> animations;
};

// File stems already taken, so that two names that sanitize alike stay apart.
class Names {
 public:
  std::string unique(const std::string& wanted);

 private:
  std::set<std::string> used_;
};

// No plot draws more than this many engines: beyond it the colours stop
// being told apart, so a figure becomes small multiples.
constexpr std::size_t kMaxCurves = 6;

// The results' engines in families, each drawn as one panel of a figure
// when there are more than kMaxCurves engines: single precision, maximal
// coordinates, reduced coordinates of order >= 3, reduced of order <= 2
// (the same family lines up with the same colours in every figure). A
// family larger than kMaxCurves is cut into even parts; families that fit
// together in kMaxCurves are merged. With kMaxCurves engines or fewer,
// one panel holds all.
struct EngineGroups {
  std::vector<std::string> panels;                        // panel titles, in order
  std::vector<std::pair<std::string, int>> engine_panel;  // engine label -> panel
  std::vector<std::pair<std::string, int>> engine_color;  // engine label -> colour in its panel
  int panel_of(const std::string& engine) const;
  int color_of(const std::string& engine) const;
};
EngineGroups engine_groups(const Json& engines);

// `label` heads each plot title ("free_swing", or "free_swing on arm2");
// `stem` prefixes its files. Every ok run's series are written as one CSV
// (data/STEM__ENGINE.csv). A figure spec gives one plot per engine family
// with data (Plot::figure, Plot::panel). A relative-energy-drift plot is
// left out when the entry also plots a work-energy residual: there the
// energy changes by the work done, so its "drift" measures nothing.
ScenarioFigures scenario_figures(const Json& scenario, const std::string& label, const std::string& stem,
                                 const EngineGroups& groups, Names& names);

}  // namespace crossdyn::report
