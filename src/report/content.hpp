// The report's content, from the results document alone: setup (engines,
// capabilities, defaults audit), summary, one section per model (its arm,
// an overview, its checks, its scenarios with tables and figures),
// reproducibility. Units, tables and figures come from what each scenario
// entry declares (metric_info, param_units, table, figures), never from
// knowing scenario types.
#pragma once

#include <string>
#include <vector>

#include "report/document.hpp"
#include "report/figures.hpp"

namespace crossdyn::report {

// What the rendering itself adds to the provenance.
struct RenderInfo {
  std::string results_source;   // where the results came from (a file, or "this run")
  std::string report_command;   // the report command line
  std::string gnuplot_version;  // the plotting tool
};

// More than one model in the results.
bool several_models(const Json& results);
// "free_swing", or "free_swing on arm2" when the results hold several models.
std::string scenario_label(const Json& results, const Json& scenario);

// `figures[i]` are the plots of results["scenarios"][i].
Document build_document(const Json& results, const std::vector<ScenarioFigures>& figures,
                        const RenderInfo& info);

}  // namespace crossdyn::report
