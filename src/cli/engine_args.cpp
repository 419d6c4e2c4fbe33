#include "cli/engine_args.hpp"

#include <cmath>
#include <sstream>

#include "engine/registry.hpp"
#include "model/model_file.hpp"

namespace crossdyn::cli {

void EngineArgs::add_to(CLI::App& cmd, bool with_dt) {
  cmd.add_option("--model,-m", model, "model file (YAML, see docs/conventions.md)")->required();
  cmd.add_option("--engine,-e", engine, "engine id NAME[:VARIANT] (see `crossdyn engines`)")
      ->capture_default_str();
  cmd.add_option("--option,-o", options, "engine option KEY=VALUE (repeatable)");
  if (with_dt) cmd.add_option("--dt", dt, "time step [s]")->capture_default_str();
}

std::unique_ptr<Engine> EngineArgs::create(Arm& arm_out) const {
  arm_out = load_arm_file(model);
  EngineConfig config;
  config.dt = dt;
  for (const std::string& kv : options) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--option '" + kv + "' must be KEY=VALUE");
    config.options[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return Registry::instance().create(EngineId::parse(engine), arm_out, config);
}

Eigen::VectorXd parse_vector(const std::string& text, int n, const std::string& what) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string cell;
  while (std::getline(in, cell, ',')) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(cell, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != cell.size() || !std::isfinite(v))
      throw InputError(what + ": '" + cell + "' is not a finite number");
    values.push_back(v);
  }
  if (static_cast<int>(values.size()) != n)
    throw InputError(what + ": " + std::to_string(values.size()) + " values, the arm has " +
                     std::to_string(n) + " joints");
  return Eigen::Map<Eigen::VectorXd>(values.data(), n);
}

}  // namespace crossdyn::cli
