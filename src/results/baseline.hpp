// Regressions against an earlier results document (a baseline): each check
// and each metric compared by ratio, new / old. Every checkable metric is
// bounded above (errors, drifts, residuals, |order error|), so larger is
// worse for all of them. Volatile fields (the clock's, results::
// strip_volatile) are never compared. Below its floor a value is compared
// as the floor, so round-off against round-off is no regression:
//  - the round-off floor: 16 ulp at 1 (16 DBL_EPSILON = 3.6e-15; 16
//    FLT_EPSILON = 1.9e-6 for a float32 engine), the size of a rounding
//    error of a quantity of order one (the arm's metres, radians, relative
//    figures);
//  - for a metric the reference resolves (metric_info resolved_by), 3x the
//    reference's own error, in either run: the band where a check is
//    "unresolved" because the reference cannot tell the engine from exact.
#pragma once

#include <ostream>
#include <string>

#include "results/engine_json.hpp"

namespace crossdyn::results {

// Adds to every check with a number in both documents
//   "baseline": {"value", "floor", "ratio", "change": "worse|better|same"}
// and to every ok run, "baseline_ratios": {metric: ratio} for each of its
// non-volatile numeric metrics the baseline has too. A check whose ratio is
// above `factor` fails (a pass or unresolved becomes "fail", its reason
// says by how much); the summary is recounted. `source` names the baseline
// in messages. Throws InputError if `baseline` is not a results document.
void apply_baseline(Json& results, const Json& baseline, double factor, const std::string& source);

// What changed from OLD to NEW: every check whose status changed or whose
// ratio is outside [1/1.01, 1.01], worst first.
struct Change {
  std::string engine, model, scenario, metric, old_status, new_status;
  Json old_value, new_value;
  double ratio = 1;  // new / old, each at least its floor
};
std::vector<Change> diff_checks(const Json& old_results, const Json& new_results);

// A fixed-width table of the changes (stdout), and the same as Markdown.
void write_diff_table(const std::vector<Change>& changes, std::ostream& out);
void write_diff_markdown(const std::vector<Change>& changes, const Json& old_results, const Json& new_results,
                         std::ostream& out);

// A short Markdown summary of a run for a CI job summary or a pull-request
// comment: counts, failed checks (with their baseline ratios), the largest
// regressions and improvements against the baseline when there was one.
void write_summary_markdown(const Json& results, std::ostream& out);

}  // namespace crossdyn::results
