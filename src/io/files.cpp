#include "io/files.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "crossdyn/engine.hpp"
#include "io/interrupt.hpp"

namespace crossdyn::io {

void write_file_atomic(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path parent = fs::path(path).parent_path();
  if (!parent.empty()) fs::create_directories(parent, ec);
  const std::string tmp = path + ".tmp-" + std::to_string(::getpid());
  // Interrupted before the rename, the handler removes the temporary file;
  // after it, `path` is whole (io/interrupt.hpp).
  install_interrupt_handler();
  register_temp_file(tmp);
  struct Unregister {
    const std::string& tmp;
    ~Unregister() { unregister_temp_file(tmp); }
  } unregister{tmp};
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      throw InputError(path + ": cannot write file");
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw InputError(path + ": cannot write file (" + ec.message() + ")");
  }
}

}  // namespace crossdyn::io
