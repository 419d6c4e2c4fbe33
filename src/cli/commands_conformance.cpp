// crossdyn conformance: the conformance suite (src/conformance/suite) on any
// plugin, in crossdyn's tree or out of it, with the same checks and bounds
// as tests/conformance. Prints every check's residual and bound, writes
// JUnit, exits 0 (every check passed or was skipped with the engine's
// reason), 1 (some check failed), 2 (bad input: a plugin that does not
// load, an unknown engine or model).
#include <cmath>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/commands.hpp"
#include "conformance/suite.hpp"
#include "engine/registry.hpp"
#include "io/files.hpp"
#include "model/model_file.hpp"
#include "results/junit.hpp"

namespace crossdyn::cli {
namespace {

namespace fs = std::filesystem;

// The conformance models: installed at share/crossdyn/models (relative to
// bin/, so a copied prefix works), else the source tree's (a build tree).
fs::path models_dir() {
  const fs::path installed = fs::path(executable_dir()) / CROSSDYN_DATA_DIR_FROM_BIN / "models";
  std::error_code ec;
  if (fs::is_directory(installed, ec)) return installed.lexically_normal();
  return fs::path(CROSSDYN_SOURCE_DIR) / "models";
}

struct Target {
  std::string id;  // NAME:VARIANT
  const Plugin* plugin;
  std::string name;  // engine name within the plugin
};

std::map<std::string, std::string> parse_options(const std::vector<std::string>& options) {
  std::map<std::string, std::string> out;
  for (const std::string& kv : options) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--option '" + kv + "' must be KEY=VALUE");
    out[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  return out;
}

// Every variant of the engines asked for: those of --plugin files (all of
// them, or the --engine ones among them), else --engine ids from the
// registry.
std::vector<Target> targets(const std::vector<std::string>& plugins,
                            const std::vector<std::string>& engines) {
  std::vector<Target> out;
  // A variant that is wrong on purpose runs only when named exactly.
  auto wanted = [&](const std::string& name, const std::string& variant) {
    const bool wrong = conformance::deliberately_wrong(name + ":" + variant);
    if (engines.empty()) return !wrong;
    for (const std::string& e : engines) {
      const EngineId id = EngineId::parse(e);
      if (id.name == name && (id.variant == variant || (id.variant.empty() && !wrong))) return true;
    }
    return false;
  };
  for (const std::string& path : plugins) {
    const Plugin* plugin = open_plugin(path);
    for (const EngineEntry& e : plugin->engines())
      for (const std::string& v : e.variants)
        if (wanted(e.name, v)) out.push_back({e.name + ":" + v, plugin, e.name});
  }
  if (plugins.empty()) {
    if (engines.empty()) throw InputError("conformance: give --plugin PATH.so, or --engine ID");
    for (const std::string& e : engines) {
      const LoadedEngine* loaded = Registry::instance().find(EngineId::parse(e).name);
      if (!loaded) Registry::instance().canonical(EngineId::parse(e));  // throws the usual message
      for (const std::string& v : loaded->entry.variants)
        if (wanted(loaded->entry.name, v))
          out.push_back({loaded->entry.name + ":" + v, loaded->plugin, loaded->entry.name});
    }
  }
  if (out.empty()) throw InputError("conformance: no engine variant matches --engine");
  return out;
}

// The table keeps to one line per check; JUnit carries the whole reason.
std::string brief(const std::string& text) { return text.size() <= 110 ? text : text.substr(0, 107) + "..."; }

std::string format_number(double x) {
  if (std::isnan(x)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2e", x);
  return buf;
}

}  // namespace

void add_conformance(CLI::App& app) {
  struct Args {
    std::vector<std::string> plugins, engines, models, options;
    std::string junit;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "conformance", "run the conformance suite on a plugin's engines: every check's residual and bound");
  cmd->add_option("--plugin", args->plugins, "plugin file crossdyn-NAME.so (repeatable)");
  cmd->add_option("--engine", args->engines,
                  "NAME or NAME:VARIANT: only these (with --plugin), or these from the registry");
  cmd->add_option("--model", args->models,
                  "model file (repeatable; default: the conformance models arm3, arm2, arm3_damped, ...)");
  cmd->add_option("--option", args->options, "engine option KEY=VALUE (repeatable)");
  cmd->add_option("--junit", args->junit, "JUnit XML file (one testcase per engine x model x check)");
  cmd->callback([args] {
    const std::map<std::string, std::string> options = parse_options(args->options);
    std::vector<std::string> model_files = args->models;
    if (model_files.empty())
      for (const std::string& m : conformance::conformance_models())
        model_files.push_back((models_dir() / (m + ".yaml")).string());
    std::vector<Arm> arms;
    for (const std::string& f : model_files) arms.push_back(load_arm_file(f));
    const std::vector<Target> all = targets(args->plugins, args->engines);

    int pass = 0, fail = 0, skip = 0;
    std::ostringstream xml;
    std::printf("%-28s %-14s %-24s %-10s %-10s %s\n", "engine", "model", "check", "residual", "bound",
                "status");
    for (const Target& t : all)
      for (const Arm& arm : arms) {
        const conformance::Subject subject{t.id, [&](double dt) {
                                             EngineConfig config;
                                             config.variant = EngineId::parse(t.id).variant;
                                             config.dt = dt;
                                             config.options = options;
                                             return t.plugin->create(t.name, arm, config);
                                           }};
        std::ostringstream cases;
        int suite_fail = 0, suite_skip = 0, suite_n = 0;
        // An engine that refuses this arm (a planar-only engine given a
        // spatial one) says so once, not once per check.
        std::string refused;
        try {
          subject.make(1e-3);
        } catch (const Unsupported& e) {
          refused = e.what();
        } catch (const std::exception&) {
          // reported by every check below, with the message
        }
        if (!refused.empty()) {
          std::printf("%-28s %-14s %-24s %-10s %-10s skip  (%s)\n", t.id.c_str(), arm.name.c_str(),
                      "(every check)", "-", "-", brief(refused).c_str());
          ++skip;
          xml << "  <testsuite name=\"conformance." << results::xml_escape(t.id) << "."
              << results::xml_escape(arm.name) << "\" tests=\"1\" failures=\"0\" skipped=\"1\">\n"
              << "    <testcase classname=\"conformance." << results::xml_escape(t.id) << "."
              << results::xml_escape(arm.name) << "\" name=\"builds_the_arm\">\n      <skipped message=\""
              << results::xml_escape(refused) << "\"/>\n    </testcase>\n  </testsuite>\n";
          continue;
        }
        for (const std::string& check : conformance::check_names()) {
          const conformance::CheckResult r = conformance::run_check(check, subject, arm);
          ++suite_n;
          std::string status = r.status == "fail" ? "FAIL" : r.status;
          std::printf("%-28s %-14s %-24s %-10s %-10s %s%s\n", t.id.c_str(), arm.name.c_str(), check.c_str(),
                      format_number(r.residual).c_str(), format_number(r.bound).c_str(), status.c_str(),
                      r.detail.empty() || r.status == "pass" ? "" : ("  (" + brief(r.detail) + ")").c_str());
          cases << "    <testcase classname=\"conformance." << results::xml_escape(t.id) << "."
                << results::xml_escape(arm.name) << "\" name=\"" << check << "\">\n";
          if (!std::isnan(r.residual))
            cases << "      <properties><property name=\"residual\" value=\"" << format_number(r.residual)
                  << "\"/><property name=\"bound\" value=\"" << format_number(r.bound)
                  << "\"/><property name=\"engine_class\" value=\"" << results::xml_escape(r.engine_class)
                  << "\"/></properties>\n";
          if (r.status == "fail") {
            cases << "      <failure message=\"" << results::xml_escape(r.detail) << "\"/>\n";
            ++fail, ++suite_fail;
          } else if (r.status == "skip") {
            cases << "      <skipped message=\"" << results::xml_escape(r.detail) << "\"/>\n";
            ++skip, ++suite_skip;
          } else {
            ++pass;
          }
          cases << "    </testcase>\n";
        }
        xml << "  <testsuite name=\"conformance." << results::xml_escape(t.id) << "."
            << results::xml_escape(arm.name) << "\" tests=\"" << suite_n << "\" failures=\"" << suite_fail
            << "\" skipped=\"" << suite_skip << "\">\n"
            << cases.str() << "  </testsuite>\n";
      }
    std::printf("\n%d passed, %d failed, %d skipped (the engine's own reasons)\n", pass, fail, skip);
    if (!args->junit.empty())
      io::write_file_atomic(args->junit,
                            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"crossdyn "
                            "conformance\" tests=\"" +
                                std::to_string(pass + fail + skip) + "\" failures=\"" + std::to_string(fail) +
                                "\" skipped=\"" + std::to_string(skip) + "\">\n" + xml.str() +
                                "</testsuites>\n");
    if (fail > 0) g_exit_status = 1;
  });
}

}  // namespace crossdyn::cli
