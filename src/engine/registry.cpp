#include "engine/registry.hpp"

#include "engine/elf_check.hpp"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace crossdyn {
namespace fs = std::filesystem;

EngineId EngineId::parse(const std::string& text) {
  EngineId id;
  const auto colon = text.find(':');
  id.name = text.substr(0, colon);
  if (colon != std::string::npos) id.variant = text.substr(colon + 1);
  if (id.name.empty() || (colon != std::string::npos && id.variant.empty()))
    throw InputError("engine id '" + text + "' must be NAME or NAME:VARIANT");
  return id;
}

std::string executable_dir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string(".") : exe.parent_path().string();
}

Registry& Registry::instance() {
  static Registry* registry = [] {
    auto* r = new Registry;  // never destroyed: plugins stay loaded to the end
    // In a build tree the plugins sit in plugins/ beside the executable; in
    // an install (cmake --install) at lib/crossdyn/plugins, found relative
    // to bin/ so that a copied prefix still works.
    const fs::path exe_dir = executable_dir();
    r->scan((exe_dir / "plugins").string());
    r->scan((exe_dir / CROSSDYN_PLUGIN_DIR_FROM_BIN).lexically_normal().string());
    if (const char* extra = std::getenv("CROSSDYN_PLUGIN_PATH")) {
      std::stringstream dirs(extra);
      std::string dir;
      while (std::getline(dirs, dir, ':'))
        if (!dir.empty()) r->scan(dir);
    }
    return r;
  }();
  return *registry;
}

void Registry::scan(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return;
  std::vector<std::string> files;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string file = e.path().filename().string();
    if (file.rfind("crossdyn-", 0) == 0 && e.path().extension() == ".so") files.push_back(e.path().string());
  }
  std::sort(files.begin(), files.end());  // a stable order for `crossdyn engines`
  for (const auto& f : files) load_plugin(f);
}

const Plugin* open_plugin(const std::string& path) {
  // Before dlopen: a library cut short faults inside the loader (SIGBUS),
  // which no error return would report (elf_check.hpp).
  if (const auto why = elf_incomplete(path)) throw InputError(path + ": cannot load: " + *why);
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw InputError(path + ": cannot load: " + dlerror());
  auto factory = reinterpret_cast<crossdyn_plugin_fn>(dlsym(handle, CROSSDYN_PLUGIN_SYMBOL));
  if (!factory) {
    dlclose(handle);
    throw InputError(path + ": no " CROSSDYN_PLUGIN_SYMBOL " symbol (not a crossdyn plugin)");
  }
  int abi = -1;
  const Plugin* plugin = factory(&abi);
  // Not closed on a mismatch: its static plugin object may already be alive.
  if (abi != kPluginAbiVersion || !plugin)
    throw InputError(path + ": plugin ABI " + std::to_string(abi) + ", crossdyn expects " +
                     std::to_string(kPluginAbiVersion) + " (rebuild it against this crossdyn)");
  return plugin;
}

void Registry::load_plugin(const std::string& path) {
  const Plugin* plugin = nullptr;
  try {
    plugin = open_plugin(path);
  } catch (const InputError& e) {
    problems_.push_back(e.what());
    return;
  }
  for (const EngineEntry& e : plugin->engines()) {
    if (const LoadedEngine* other = find(e.name)) {
      problems_.push_back(path + ": engine '" + e.name + "' already provided by " + other->plugin_path +
                          "; ignored");
      continue;
    }
    engines_.push_back({e, path, plugin});
  }
}

const LoadedEngine* Registry::find(const std::string& name) const {
  for (const auto& e : engines_)
    if (e.entry.name == name) return &e;
  return nullptr;
}

std::string Registry::canonical(const EngineId& id) const {
  const LoadedEngine* e = find(id.name);
  if (!e) {
    std::string known;
    for (const auto& k : engines_) known += (known.empty() ? "" : ", ") + k.entry.name;
    throw InputError("unknown engine '" + id.name + "' (available: " + (known.empty() ? "none" : known) +
                     "; see `crossdyn engines`)");
  }
  const std::string variant = id.variant.empty() ? e->entry.default_variant : id.variant;
  const auto& vs = e->entry.variants;
  if (std::find(vs.begin(), vs.end(), variant) == vs.end()) {
    std::string list;
    for (const auto& v : vs) list += (list.empty() ? "" : ", ") + v;
    throw InputError("engine '" + id.name + "' has no variant '" + variant + "' (variants: " + list + ")");
  }
  return id.name + ":" + variant;
}

std::unique_ptr<Engine> Registry::create(const EngineId& id, const Arm& arm, EngineConfig config) const {
  const EngineId full = EngineId::parse(canonical(id));
  config.variant = full.variant;
  return find(full.name)->plugin->create(full.name, arm, config);
}

}  // namespace crossdyn
