// crossdyn report: HTML and Markdown with plots from a results document
// (format crossdyn-results/2, results/document.hpp). Reads results only: never runs an engine.
#pragma once

#include <string>

#include "report/content.hpp"

namespace crossdyn::report {

// Reads and checks a results.json. Throws InputError naming `path` if it is
// unreadable, not JSON, or not a crossdyn results document.
Json load_results(const std::string& path);

// Throws InputError (naming `source`) unless `results` has the shape report needs.
void check_results(const Json& results, const std::string& source);

// Writes into `dir`: index.html (self-contained), report.md, plots/*.svg and
// *.gp, data/*.csv, results.json. `gnuplot` is the executable (find_gnuplot()).
// Replaces the .svg/.gp/.csv files a previous report left in plots/ and data/.
void write_report(const Json& results, const std::string& dir, const RenderInfo& info,
                  const std::string& gnuplot);

}  // namespace crossdyn::report
