// crossdyn model: write an N-link arm model file (docs/conventions.md) that
// the model loader reads back: planar (every joint about z) or spatial (the
// axes cycled from a list, arm3d's y, z, x by default). Deterministic
// without --seed (equal links, 2 m of arm in all); with --seed, each link's
// size and mass drawn from that seed. For the cost-against-size benchmarks
// and generated sweeps (docs/scaling.md), where models are written, not
// hand-edited.
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

#include "cli/commands.hpp"
#include "crossdyn/engine.hpp"
#include "io/files.hpp"
#include "model/model_file.hpp"

namespace crossdyn::cli {
namespace {

// Rounded to 1e-4 so the file states the model exactly in short decimals.
double round4(double v) { return std::round(v * 1e4) / 1e4; }

std::vector<std::string> axes_of(const std::string& spec) {
  if (spec == "planar") return {"z"};
  if (spec == "spatial") return {"y", "z", "x"};
  std::vector<std::string> out;
  std::stringstream in(spec);
  for (std::string a; std::getline(in, a, ',');) {
    if (a != "x" && a != "y" && a != "z")
      throw InputError("model --axis " + spec + ": '" + a +
                       "' is not x, y or z (give planar, spatial or a list such as y,z,x)");
    out.push_back(a);
  }
  if (out.empty()) throw InputError("model --axis: empty");
  return out;
}

}  // namespace

void add_model(CLI::App& app) {
  struct Args {
    int links = 0;
    std::string axis = "planar", out, name;
    long seed = -1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("model", "write an N-link arm model file (YAML) the model loader reads");
  cmd->add_option("--links,-n", args->links, "number of links (1..1000)")->required();
  cmd->add_option("--axis", args->axis,
                  "joint axes: planar (all z, the default), spatial (y, z, x cycled), or a list such as "
                  "y,z,x cycled over the links");
  cmd->add_option("--seed", args->seed, "draw each link's length, width, height and mass from this seed");
  cmd->add_option("--name", args->name, "the model's name (default armN, armNd when spatial)");
  cmd->add_option("--out,-o", args->out, "file to write (default: stdout)");
  cmd->callback([args] {
    if (args->links < 1 || args->links > 1000)
      throw InputError("model --links " + std::to_string(args->links) + ": must be in 1..1000");
    const std::vector<std::string> axes = axes_of(args->axis);
    const bool planar = axes.size() == 1 && axes[0] == "z";
    const int n = args->links;
    const std::string name =
        args->name.empty() ? "arm" + std::to_string(n) + (planar ? "" : "d") : args->name;
    std::mt19937_64 rng(static_cast<std::uint64_t>(args->seed));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::ostringstream y;
    y << "# Written by `" << g_command_line << "`.\n"
      << "# Units: length/width/height [m], mass [kg]; axes in each link's own frame.\n"
      << "name: " << name << "\n"
      << "gravity: [0.0, -9.81, 0.0]\n"
      << "links:\n";
    y.precision(10);
    const double nominal = 2.0 / n;  // 2 m of arm whatever N [m]
    for (int i = 0; i < n; ++i) {
      // Without a seed: equal cuboids, width 0.1 and height 0.05 of a 1 m
      // link scaled with the length, 2 kg per metre. With one: length
      // 0.5..1.5 x nominal, width and height 0.05..0.15 and 0.03..0.08 of
      // the length (width != height, so Ixx, Iyy, Izz all differ), density
      // 1.5..2.5 kg per metre.
      double length = nominal, width = 0.1 * nominal, height = 0.05 * nominal, mass = 2.0 * nominal;
      if (args->seed >= 0) {
        length = nominal * (0.5 + unit(rng));
        width = length * (0.05 + 0.1 * unit(rng));
        height = length * (0.03 + 0.05 * unit(rng));
        mass = length * (1.5 + unit(rng));
      }
      y << "  - {length: " << round4(length) << ", width: " << round4(std::max(width, 1e-4))
        << ", height: " << round4(std::max(height, 1e-4)) << ", mass: " << round4(std::max(mass, 1e-4))
        << ", axis: " << axes[static_cast<std::size_t>(i) % axes.size()] << "}\n";
    }
    // What we write must load: the same validation as any model file.
    parse_arm_yaml(y.str(), args->out.empty() ? "<generated>" : args->out, name);
    if (args->out.empty())
      std::cout << y.str();
    else
      io::write_file_atomic(args->out, y.str());
  });
}

}  // namespace crossdyn::cli
