// The `crossdyn` subcommands. Each add_* registers one subcommand on the app;
// its callback throws InputError / Unsupported / EngineError, which main()
// turns into the contract's exit status and a single message on stderr.
#pragma once

#include <CLI/CLI.hpp>

namespace crossdyn::cli {

void add_inverse(CLI::App& app);
void add_forward(CLI::App& app);
void add_simulate(CLI::App& app);
void add_engines(CLI::App& app);
void add_export(CLI::App& app);
void add_validate(CLI::App& app);
void add_report(CLI::App& app);
void add_conformance(CLI::App& app);
void add_merge(CLI::App& app);
void add_model(CLI::App& app);
void add_diff(CLI::App& app);

// The command line as typed, for the results' provenance block.
extern std::string g_command_line;

// Set by a subcommand that wants a non-zero exit without an error (validate).
inline int g_exit_status = 0;

}  // namespace crossdyn::cli
