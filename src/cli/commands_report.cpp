// crossdyn report: run a suite (or read a results.json) and write the
// comparison report. Exit 0 whatever the checks say (that is validate's job),
// 2 on bad input.
#include <unistd.h>

#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "crossdyn/engine.hpp"
#include "harness/run_suite.hpp"
#include "report/gnuplot.hpp"
#include "report/report.hpp"

namespace crossdyn::cli {

void add_report(CLI::App& app) {
  struct Args {
    std::string suite, out, results;
    int jobs = 0;
    bool allow_missing = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "report", "write the comparison report: HTML and Markdown with plots, CSV data and results.json");
  cmd->add_option("suite", args->suite, "suite file (YAML) to run; not run when --results is given");
  cmd->add_option("--out", args->out, "report directory (index.html, report.md, plots/, data/, results.json)")
      ->required();
  cmd->add_option("--results", args->results, "render this results.json instead of running the suite");
  cmd->add_option("--jobs,-j", args->jobs, "parallel jobs (default: the suite's, else one per core)");
  cmd->add_flag("--allow-missing", args->allow_missing,
                "engines this crossdyn was built without are reported, not failed");
  cmd->callback([args] {
    if (args->suite.empty() && args->results.empty())
      throw InputError("report: give a SUITE file to run, or --results FILE to render");
    report::RenderInfo info;
    info.report_command = g_command_line;
    results::Json results;
    std::string gnuplot;
    if (!args->results.empty()) {
      results = report::load_results(args->results);  // bad input first: it names the file
      gnuplot = report::find_gnuplot();
      info.results_source = args->results;
      const std::string recorded = results["provenance"].value("suite_file", "");
      namespace fs = std::filesystem;
      if (!args->suite.empty() && fs::path(recorded).filename() != fs::path(args->suite).filename())
        std::cerr << "crossdyn: note: " << args->results << " comes from suite " << recorded << ", not "
                  << args->suite << "; rendering the results as they are\n";
    } else {
      const harness::Suite suite = harness::load_suite(args->suite);
      gnuplot = report::find_gnuplot();  // before a long run, not after
      harness::RunOptions options;
      options.jobs = args->jobs;
      options.allow_missing = args->allow_missing;
      options.progress = ::isatty(STDERR_FILENO);
      options.command_line = g_command_line;
      results = harness::run_suite(suite, options);
      info.results_source = "this run";
    }
    info.gnuplot_version = report::gnuplot_version(gnuplot);
    report::write_report(results, args->out, info, gnuplot);
    std::cerr << "crossdyn: report written to " << args->out << "/index.html and " << args->out
              << "/report.md\n";
  });
}

}  // namespace crossdyn::cli
