// The report's content, from the results document alone: setup, defaults
// audit, summary, per-scenario tables and figures, reproducibility.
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

// `figures[i]` are the plots of results["scenarios"][i].
Document build_document(const Json& results, const std::vector<ScenarioFigures>& figures,
                        const RenderInfo& info);

}  // namespace crossdyn::report
