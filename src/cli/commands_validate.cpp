// crossdyn validate: run a suite, print engine x check, write results.json
// and JUnit, exit 0 (all pass) / 1 (some check failed) / 2 (bad input).
// --baseline OLD/results.json fails a check more than the suite's
// baseline_factor (default 2) times worse than OLD; --summary FILE writes a
// short Markdown summary for a CI job summary or a pull-request comment.
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "harness/run_suite.hpp"
#include "io/files.hpp"
#include "report/report.hpp"
#include "results/baseline.hpp"
#include "results/causes.hpp"
#include "results/junit.hpp"

namespace crossdyn::cli {

std::string g_command_line;

void add_validate(CLI::App& app) {
  struct Args {
    std::string suite, out, junit, shard, baseline, summary;
    int jobs = 0, shard_count = 0;
    bool allow_missing = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("validate", "run a validation suite: pass/fail per engine and check");
  cmd->add_option("suite", args->suite, "suite file (YAML, see docs/suites.md)")->required();
  cmd->add_option("--out", args->out, "directory for results.json");
  cmd->add_option("--junit", args->junit, "JUnit XML file (one testcase per engine x check)");
  cmd->add_option(
      "--baseline", args->baseline,
      "an earlier results.json: every metric gets its ratio to it, and a check more than the suite's "
      "baseline_factor (default 2) times worse fails");
  cmd->add_option("--summary", args->summary,
                  "write a short Markdown summary here (CI job summary, PR comment)");
  cmd->add_option("--jobs,-j", args->jobs, "parallel jobs (default: the suite's, else one per core)");
  cmd->add_flag("--allow-missing", args->allow_missing,
                "engines this crossdyn was built without are reported, not failed (a suite entry can "
                "say `optional: true` instead)");
  cmd->add_option("--shard", args->shard,
                  "run shard K/N of the engine x scenario x model jobs, or `auto` (Slurm array, Kubernetes "
                  "indexed Job); `crossdyn merge` joins the shards (docs/scaling.md)");
  cmd->add_option("--shard-count", args->shard_count,
                  "N for --shard auto in a Kubernetes indexed Job (else $CROSSDYN_SHARD_COUNT)");
  cmd->callback([args] {
    harness::Shard shard;
    if (!args->shard.empty())
      shard =
          harness::parse_shard(args->shard, args->shard_count, [](const char* v) { return std::getenv(v); });
    const harness::Suite suite = harness::load_suite(args->suite);
    results::Json baseline;
    if (!args->baseline.empty()) baseline = report::load_results(args->baseline);  // bad input before the run
    harness::RunOptions options;
    options.jobs = args->jobs;
    options.allow_missing = args->allow_missing;
    options.progress = ::isatty(STDERR_FILENO);
    options.command_line = g_command_line;
    options.shard = shard;
    results::Json results = harness::run_suite(suite, options);
    if (!args->baseline.empty())
      results::apply_baseline(results, baseline, suite.baseline_factor, args->baseline);
    if (!args->out.empty()) io::write_file_atomic(args->out + "/results.json", results.dump(1) + "\n");
    if (!args->junit.empty()) {
      std::ostringstream xml;
      results::write_junit(results, xml);
      io::write_file_atomic(args->junit, xml.str());
    }
    if (!args->summary.empty()) {
      std::ostringstream md;
      results::write_summary_markdown(results, md);
      io::write_file_atomic(args->summary, md.str());
    }
    results::write_table(results, std::cout);
    const auto causes = results::likely_causes(results);
    if (!causes.empty()) std::cout << "\nlikely causes (from the figures above):\n";
    for (const auto& c : causes) std::cout << "  " << c.engine << " on " << c.model << ": " << c.text << "\n";
    if (harness::any_failed(results)) g_exit_status = 1;
  });
}

}  // namespace crossdyn::cli
