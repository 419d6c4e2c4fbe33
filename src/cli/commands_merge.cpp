// crossdyn merge: the results.json of every shard of a sharded run
// (`crossdyn validate SUITE --shard K/N`) joined into the one the unsharded
// run writes, with its JUnit, table and report (docs/scaling.md). Exit 0
// (all pass) / 1 (some check failed) / 2 (bad input), as validate.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "crossdyn/engine.hpp"
#include "harness/run_suite.hpp"
#include "harness/shard.hpp"
#include "io/files.hpp"
#include "report/gnuplot.hpp"
#include "report/report.hpp"
#include "results/junit.hpp"

namespace crossdyn::cli {
namespace {

namespace fs = std::filesystem;

// A results.json, or a directory holding one (a shard's --out).
results::Json load_document(const std::string& arg, std::string& name) {
  name = fs::is_directory(arg) ? (fs::path(arg) / "results.json").string() : arg;
  std::ifstream in(name);
  if (!in) throw InputError(name + ": cannot read (give a shard's --out directory or its results.json)");
  std::stringstream text;
  text << in.rdbuf();
  try {
    return results::Json::parse(text.str());
  } catch (const results::Json::parse_error& e) {
    throw InputError(name + ": not JSON: " + e.what());
  }
}

}  // namespace

void add_merge(CLI::App& app) {
  struct Args {
    std::vector<std::string> inputs;
    std::string out, junit, report;
    bool strip = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "join the results of every shard of `validate --shard K/N` into one results.json");
  cmd->add_option("results", args->inputs, "each shard's --out directory (or its results.json), any order")
      ->required();
  cmd->add_option("--out", args->out, "directory for the merged results.json")->required();
  cmd->add_option("--junit", args->junit, "JUnit XML file of the merged results");
  cmd->add_option("--report", args->report,
                  "write the comparison report of the merged results to this directory");
  cmd->add_flag("--strip-volatile", args->strip,
                "write results.json without its volatile fields (docs/results-format.md), to compare two "
                "runs with cmp; one unsharded results.json is merged as shard 1/1");
  cmd->callback([args] {
    std::vector<results::Json> docs;
    std::vector<std::string> names;
    for (const std::string& in : args->inputs) {
      names.emplace_back();
      docs.push_back(load_document(in, names.back()));
    }
    std::string gnuplot;
    if (!args->report.empty()) gnuplot = report::find_gnuplot();  // before the work, not after
    results::Json merged = harness::merge_shards(docs, names);
    if (args->strip) merged = results::strip_volatile(merged);
    io::write_file_atomic(args->out + "/results.json", merged.dump(1) + "\n");
    if (!args->junit.empty()) {
      std::ostringstream xml;
      results::write_junit(merged, xml);
      io::write_file_atomic(args->junit, xml.str());
    }
    if (!args->report.empty()) {
      report::RenderInfo info;
      info.report_command = g_command_line;
      info.results_source = args->out + "/results.json";
      info.gnuplot_version = report::gnuplot_version(gnuplot);
      report::write_report(merged, args->report, info, gnuplot);
    }
    results::write_table(merged, std::cout);
    if (harness::any_failed(merged)) g_exit_status = 1;
  });
}

}  // namespace crossdyn::cli
