// Finds engine plugins, loads them and creates engines by id.
//
// In-tree plugins sit in plugins/ beside the crossdyn executable (a build
// tree) or in lib/crossdyn/plugins relative to bin/ (an install); more are
// searched in the directories of CROSSDYN_PLUGIN_PATH (colon-separated).
// Each plugin is dlopen'ed RTLD_NOW | RTLD_LOCAL, so two plugins linked
// against clashing builds of one library (Bullet float and double) coexist.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "crossdyn/engine.hpp"

namespace crossdyn {

// "name" or "name:variant".
struct EngineId {
  std::string name;
  std::string variant;  // empty: the engine's default
  static EngineId parse(const std::string& text);
  std::string str() const { return variant.empty() ? name : name + ":" + variant; }
};

// Opens one plugin file: the ELF completeness check (elf_check.hpp),
// dlopen(RTLD_NOW | RTLD_LOCAL), the factory symbol, the ABI check. Throws
// InputError with a one-line reason ("cannot load: truncated: ...",
// "cannot load", "no crossdyn_plugin_v1 symbol", "plugin ABI N, crossdyn
// expects M").
const Plugin* open_plugin(const std::string& path);

struct LoadedEngine {
  EngineEntry entry;
  std::string plugin_path;
  const Plugin* plugin = nullptr;
};

class Registry {
 public:
  // Loads every plugin found. Plugins that fail to load are remembered with
  // the reason (see problems()), never fatal.
  static Registry& instance();

  const std::vector<LoadedEngine>& engines() const { return engines_; }
  const std::vector<std::string>& problems() const { return problems_; }
  const LoadedEngine* find(const std::string& name) const;

  // Resolves the default variant, checks it, and creates the engine.
  // Throws InputError for an unknown engine or variant.
  std::unique_ptr<Engine> create(const EngineId& id, const Arm& arm, EngineConfig config) const;
  // Canonical "name:variant" for an id (default variant filled in).
  std::string canonical(const EngineId& id) const;

  // Loads one plugin file (public for tests).
  void load_plugin(const std::string& path);

 private:
  Registry() = default;
  void scan(const std::string& dir);
  std::vector<LoadedEngine> engines_;
  std::vector<std::string> problems_;
};

// Directory holding the running executable.
std::string executable_dir();

}  // namespace crossdyn
