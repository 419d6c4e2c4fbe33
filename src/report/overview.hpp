// The report's first screen: a verdict matrix (engine x scenario, each cell
// the worst verdict with its figure, linking to the details) and the choice
// of headline plots; and the defaults audit as one table, a column per
// engine. Everything from the results document alone.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "report/document.hpp"
#include "report/format.hpp"

namespace crossdyn::report {

// The heading of a scenario entry's section in the details, which the
// matrix's cells link to.
std::string scenario_heading(const Json& results, const Json& scenario);

// Engine x scenario entry (one column per scenario and model).
Table verdict_matrix(const Json& results);

// The figures the overview shows, as (scenario type, figure name), in this
// order: the inverse-dynamics terms, the free swing's trajectory error and
// energy drift, the sweep's speed against accuracy. The first model's
// entry of each type gives it; a suite without one of them shows the rest.
const std::vector<std::pair<std::string, std::string>>& headline_figures();

// Setting x engine: what crossdyn used, "(default X)" where that differs by
// value from the engine's default (highlighted); rows where some engine
// overrides come first, rows where none does at the end.
Table defaults_table(const Json& results);

}  // namespace crossdyn::report
