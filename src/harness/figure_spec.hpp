// The figures a scenario offers, as plain data for results.json (format:
// docs/results-format.md, "figures"). The report draws them without knowing
// which scenario wrote them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "results/engine_json.hpp"

namespace crossdyn::harness {

using Json = results::Json;

// One curve per run with finite values: x and y are keys of each run's
// "series". Log y, linear x, lines, signed y unless changed by the caller.
// Labels carry units in brackets ("time t (s)").
Json curves_figure(const std::string& name, const std::string& title, const std::string& x,
                   const std::string& y, const std::string& xlabel, const std::string& ylabel,
                   const std::string& caption);

// Clustered bars: one category per (label, metric), one bar per run, the
// height the run's metric.
Json bars_figure(const std::string& name, const std::string& title,
                 const std::vector<std::pair<std::string, std::string>>& categories,
                 const std::string& xlabel, const std::string& ylabel, const std::string& caption);

// A number for a caption: 3 significant digits.
std::string caption_number(double v);
// "[a, b, c]", each as caption_number.
std::string caption_numbers(const std::vector<double>& v);

}  // namespace crossdyn::harness
