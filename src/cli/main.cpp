// crossdyn: cross-validates physics engines against an analytic model.
// Exit status (docs/conventions.md): 0 success, 1 a validation check failed,
// 2 bad input or usage, with one message on stderr.
#include <exception>
#include <iostream>

#include "cli/commands.hpp"
#include "crossdyn/engine.hpp"
#include "crossdyn/version.hpp"

int main(int argc, char** argv) {
  CLI::App app{"crossdyn: cross-validates physics engines against an analytic model"};
  app.set_version_flag("--version", std::string("crossdyn ") + crossdyn::kVersion);
  app.require_subcommand(1);
  crossdyn::cli::add_engines(app);
  crossdyn::cli::add_inverse(app);
  crossdyn::cli::add_forward(app);
  crossdyn::cli::add_simulate(app);
  crossdyn::cli::add_export(app);
  crossdyn::cli::add_validate(app);
  crossdyn::cli::add_report(app);
  crossdyn::cli::add_conformance(app);
  crossdyn::cli::add_merge(app);
  crossdyn::cli::add_model(app);
  crossdyn::cli::add_diff(app);
  for (int i = 0; i < argc; ++i) crossdyn::cli::g_command_line += (i ? " " : "") + std::string(argv[i]);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "crossdyn: " << e.what() << " (see crossdyn --help)\n";
    return 2;
  } catch (const crossdyn::InputError& e) {
    std::cerr << "crossdyn: " << e.what() << "\n";
    return 2;
  } catch (const crossdyn::Unsupported& e) {
    std::cerr << "crossdyn: " << e.what() << "\n";
    return 2;
  } catch (const crossdyn::EngineError& e) {
    std::cerr << "crossdyn: engine error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "crossdyn: " << e.what() << "\n";
    return 2;
  }
  return crossdyn::cli::g_exit_status;
}
