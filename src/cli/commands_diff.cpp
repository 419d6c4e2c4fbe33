// crossdyn diff OLD NEW: what changed between two results documents, as a
// table (stdout) and, with --markdown FILE, a Markdown summary. Exit 0
// whatever changed, 2 on bad input.
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli/commands.hpp"
#include "io/files.hpp"
#include "report/report.hpp"
#include "results/baseline.hpp"
#include "results/document.hpp"

namespace crossdyn::cli {

void add_diff(CLI::App& app) {
  struct Args {
    std::string old_file, new_file, markdown;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd =
      app.add_subcommand("diff", "what changed between two results.json: checks by ratio new/old");
  cmd->add_option("old", args->old_file, "the earlier results.json")->required();
  cmd->add_option("new", args->new_file, "the later results.json")->required();
  cmd->add_option("--markdown", args->markdown, "also write the changes as Markdown here");
  cmd->callback([args] {
    // Volatile fields (the clock's) never enter a comparison.
    const results::Json old_r = results::strip_volatile(report::load_results(args->old_file));
    const results::Json new_r = results::strip_volatile(report::load_results(args->new_file));
    const auto changes = results::diff_checks(old_r, new_r);
    results::write_diff_table(changes, std::cout);
    if (!args->markdown.empty()) {
      std::ostringstream md;
      results::write_diff_markdown(changes, old_r, new_r, md);
      io::write_file_atomic(args->markdown, md.str());
    }
  });
}

}  // namespace crossdyn::cli
