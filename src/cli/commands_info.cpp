// crossdyn engines | export: what is available, and engine-native models.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/engine_args.hpp"
#include "engine/registry.hpp"
#include "model/model_file.hpp"
#include "results/engine_json.hpp"

namespace crossdyn::cli {
namespace {

using nlohmann::ordered_json;

// Everything `crossdyn engines` reports, read from engines built on the
// default arm (info and capabilities are what the adapter itself says).
ordered_json describe_engines() {
  const Registry& registry = Registry::instance();
  ordered_json engines = ordered_json::array();
  for (const LoadedEngine& e : registry.engines()) {
    ordered_json variants = ordered_json::array();
    for (const std::string& v : e.entry.variants) {
      ordered_json jv{{"id", e.entry.name + ":" + v}};
      try {
        EngineConfig config;
        config.variant = v;
        // Probe on the default arm; variants limited to fewer links (the
        // handout's 2-link model) are probed on its first two links.
        Arm arm = default_arm();
        std::unique_ptr<Engine> engine;
        try {
          engine = e.plugin->create(e.entry.name, arm, config);
        } catch (const Unsupported&) {
          arm.links.resize(2);
          engine = e.plugin->create(e.entry.name, arm, config);
          jv["probed_on"] = "first two links of the default arm";
        }
        const ordered_json info = results::to_json(engine->info());
        for (auto it = info.begin(); it != info.end(); ++it)
          if (it.key() != "id") jv[it.key()] = it.value();
        jv["capabilities"] = results::to_json(engine->capabilities());
      } catch (const std::exception& ex) {
        jv["error"] = ex.what();
      }
      variants.push_back(jv);
    }
    engines.push_back({{"name", e.entry.name},
                       {"default_variant", e.entry.default_variant},
                       {"summary", e.entry.summary},
                       {"plugin", e.plugin_path},
                       {"variants", variants}});
  }
  ordered_json problems = registry.problems();
  return {{"engines", engines}, {"plugin_problems", problems}};
}

void print_table(const ordered_json& all) {
  std::cout
      << "engine id                          library / version                        precision coords   "
         "integrator           "
         "inverse  forward  mass     bias     energy   tip      jacobian\n";
  for (const auto& e : all["engines"])
    for (const auto& v : e["variants"]) {
      std::string id = v["id"].get<std::string>();
      if (v["id"] == e["name"].get<std::string>() + ":" + e["default_variant"].get<std::string>()) id += " *";
      std::printf("%-34s ", id.c_str());
      if (v.contains("error")) {
        std::printf("cannot build: %s\n", v["error"].get<std::string>().c_str());
        continue;
      }
      // A version taken from the headers at build time (the library offers
      // no run-time query) is marked so.
      const std::string lib = v["library"].get<std::string>() + " " + v["version"].get<std::string>() +
                              (v.value("version_source", "library") == "build" ? " (build)" : "");
      std::printf("%-40s %-9s %-8s %-20s", lib.c_str(), v["precision"].get<std::string>().c_str(),
                  v["coordinates"].get<std::string>().c_str(),
                  v["integrator"].get<std::string>().substr(0, 20).c_str());
      for (const char* c : {"inverse_dynamics", "forward_dynamics", "mass_matrix", "bias", "energy",
                            "tip_position", "tip_jacobian"})
        std::printf(" %-8s", v["capabilities"][c]["support"].get<std::string>().c_str());
      std::printf("\n");
    }
  std::cout << "(* default variant; (build): version from the headers the adapter was built with, the "
               "library offers no run-time query;\n `crossdyn engines --json` gives reasons, settings and "
               "defaults)\n";
  for (const auto& p : all["plugin_problems"])
    std::cerr << "crossdyn: plugin problem: " << p.get<std::string>() << "\n";
}

}  // namespace

void add_engines(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("engines", "list every engine id this build can run, with capabilities");
  cmd->add_flag("--json", *json, "machine-readable output");
  cmd->callback([json] {
    const ordered_json all = describe_engines();
    if (*json)
      std::cout << all.dump(2) << "\n";
    else
      print_table(all);
  });
}

void add_export(CLI::App& app) {
  struct Args {
    std::string model, format;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("export", "write the engine-native model (e.g. MJCF) on stdout");
  cmd->add_option("--model,-m", args->model, "model file (YAML)")->required();
  cmd->add_option("--format,-f", args->format, "native format, e.g. mjcf")->required();
  cmd->callback([args] {
    const Arm arm = load_arm_file(args->model);
    std::vector<std::string> known;
    for (const LoadedEngine& e : Registry::instance().engines())
      for (const std::string& f : e.plugin->export_formats()) {
        if (f == args->format) {
          std::cout << e.plugin->export_model(f, arm);
          return;
        }
        known.push_back(f);
      }
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    throw InputError("--format '" + args->format +
                     "': no engine exports it (available: " + (list.empty() ? "none" : list) + ")");
  });
}

}  // namespace crossdyn::cli
