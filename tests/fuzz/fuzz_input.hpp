// Shared by the fuzz targets: a private scratch directory for inputs the
// parsers read from a path, and the rule for what a parser may throw.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace crossdyn::fuzz {

// /tmp/crossdyn-fuzz-PID/, created once, with models/ linked to the
// repository's models/ so a suite's "../models/arm3.yaml" resolves.
inline const std::filesystem::path& scratch_dir() {
  static const std::filesystem::path dir = [] {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / ("crossdyn-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(d / "suites");
    std::error_code ec;
    fs::create_directory_symlink(fs::path(CROSSDYN_SOURCE_DIR) / "models", d / "models", ec);
    return d;
  }();
  return dir;
}

// Writes the input to `name` inside the scratch directory; returns its path.
inline std::string write_input(const std::string& name, const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratch_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return p.string();
}

}  // namespace crossdyn::fuzz
