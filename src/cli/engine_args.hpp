// Options shared by the subcommands that run one engine on one model.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>
#include <vector>

#include "crossdyn/engine.hpp"

namespace crossdyn::cli {

struct EngineArgs {
  std::string model;
  std::string engine = "analytic";
  double dt = 1e-3;                  // [s]
  std::vector<std::string> options;  // "key=value"

  // --model, --engine, --option (and --dt when with_dt).
  void add_to(CLI::App& cmd, bool with_dt);
  // Loads the model and creates the engine; throws InputError.
  std::unique_ptr<Engine> create(Arm& arm_out) const;
};

// Parses "a,b,c" into n finite numbers; names `what` in the error.
Eigen::VectorXd parse_vector(const std::string& text, int n, const std::string& what);

}  // namespace crossdyn::cli
