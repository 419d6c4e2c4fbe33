// crossdyn validate: run a suite, print engine x check, write results.json
// and JUnit, exit 0 (all pass) / 1 (some check failed) / 2 (bad input).
#include <unistd.h>

#include <cstdlib>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "harness/run_suite.hpp"
#include "io/files.hpp"
#include "results/junit.hpp"

namespace crossdyn::cli {

std::string g_command_line;

void add_validate(CLI::App& app) {
  struct Args {
    std::string suite, out, junit, shard;
    int jobs = 0, shard_count = 0;
    bool allow_missing = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("validate", "run a validation suite: pass/fail per engine and check");
  cmd->add_option("suite", args->suite, "suite file (YAML, see docs/suites.md)")->required();
  cmd->add_option("--out", args->out, "directory for results.json");
  cmd->add_option("--junit", args->junit, "JUnit XML file (one testcase per engine x check)");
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
    harness::RunOptions options;
    options.jobs = args->jobs;
    options.allow_missing = args->allow_missing;
    options.progress = ::isatty(STDERR_FILENO);
    options.command_line = g_command_line;
    options.shard = shard;
    const results::Json results = harness::run_suite(suite, options);
    if (!args->out.empty()) io::write_file_atomic(args->out + "/results.json", results.dump(1) + "\n");
    if (!args->junit.empty()) {
      std::ostringstream xml;
      results::write_junit(results, xml);
      io::write_file_atomic(args->junit, xml.str());
    }
    results::write_table(results, std::cout);
    if (harness::any_failed(results)) g_exit_status = 1;
  });
}

}  // namespace crossdyn::cli
