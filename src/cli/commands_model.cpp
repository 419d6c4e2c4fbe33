// crossdyn model: write an N-link arm model file (docs/conventions.md) that
// the model loader reads back: planar (every joint about z) or spatial (the
// axes cycled from a list, arm3d's y, z, x by default). Deterministic
// without --seed (equal links, 2 m of arm in all); with --seed, each link's
// size and mass drawn from that seed. For the cost-against-size benchmarks
// and generated sweeps (docs/scaling.md), where models are written, not
// hand-edited.
#include <iostream>

#include "cli/commands.hpp"
#include "crossdyn/engine.hpp"
#include "io/files.hpp"
#include "model/generate.hpp"
#include "model/model_file.hpp"

namespace crossdyn::cli {

void add_model(CLI::App& app) {
  struct Args {
    int links = 0;
    std::string axis = "planar", out, name;
    long seed = -1;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("model", "write an N-link arm model file (YAML) the model loader reads");
  cmd->add_option("--links,-n", args->links, "number of links (1..64, the model loader's limit)")->required();
  cmd->add_option("--axis", args->axis,
                  "joint axes: planar (all z, the default), spatial (y, z, x cycled), or a list such as "
                  "y,z,x cycled over the links");
  cmd->add_option("--seed", args->seed, "draw each link's length, width, height and mass from this seed");
  cmd->add_option("--name", args->name, "the model's name (default armN, armNd when spatial)");
  cmd->add_option("--out,-o", args->out, "file to write (default: stdout)");
  cmd->callback([args] {
    GeneratedArm g;
    g.links = args->links;
    g.axes = generated_axes(args->axis, "model --axis");
    g.seed = args->seed;
    g.name = args->name;
    const std::string yaml = generated_arm_yaml(g, "Written by `" + g_command_line + "`.");
    // What we write must load: the same validation as any model file.
    parse_arm_yaml(yaml, args->out.empty() ? "<generated>" : args->out, g.name);
    if (args->out.empty())
      std::cout << yaml;
    else
      io::write_file_atomic(args->out, yaml);
  });
}

}  // namespace crossdyn::cli
