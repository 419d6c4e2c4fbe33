#include "mujoco_support.hpp"

#include <csetjmp>
#include <cstdio>
#include <cstring>

namespace crossdyn::mujoco {
namespace {

// One armed trap per nested `trapped` call on this thread.
struct Trap {
  std::jmp_buf env;
  char message[1024];
};
thread_local Trap* active_trap = nullptr;
thread_local char warning_text[1024] = "";

[[noreturn]] void on_error(const char* msg) {
  if (Trap* t = active_trap) {
    std::snprintf(t->message, sizeof t->message, "%s", msg ? msg : "(no message)");
    std::longjmp(t->env, 1);
  }
  // Not inside `trapped`: unwind through MuJoCo's frames (see the header).
  throw EngineError(std::string("MuJoCo error: ") + (msg ? msg : "(no message)"));
}

void on_warning(const char* msg) {
  std::snprintf(warning_text, sizeof warning_text, "%s", msg ? msg : "");
  std::fprintf(stderr, "MuJoCo warning: %s\n", warning_text);
}

struct VfsDeleter {
  void operator()(mjVFS* vfs) const {
    mj_deleteVFS(vfs);  // frees the file buffers
    delete vfs;
  }
};

}  // namespace

void install_handlers() {
  // Also re-installed on every trapped call: a test binary may hold a second
  // copy of this file besides the plugin's, and each copy's traps are its own.
  mju_user_error = &on_error;
  mju_user_warning = &on_warning;
}

std::string last_warning() { return warning_text; }

namespace detail {

bool call_trapped(void (*fn)(void*), void* context, std::string& message) {
  install_handlers();
  Trap trap;
  trap.message[0] = '\0';
  Trap* volatile previous = active_trap;  // nested traps restore the outer one
  active_trap = &trap;
  if (setjmp(trap.env) == 0) {
    fn(context);
    active_trap = previous;
    return true;
  }
  active_trap = previous;
  message = trap.message;
  return false;
}

}  // namespace detail

ModelPtr load_mjcf(const std::string& xml) {
  static const char kFile[] = "crossdyn.xml";
  std::unique_ptr<mjVFS, VfsDeleter> vfs(new mjVFS);
  mj_defaultVFS(vfs.get());
  // The buffer holds the text without a terminating NUL: MuJoCo reads
  // filesize bytes.
  if (xml.empty()) throw InputError("mujoco: the MJCF text is empty");
  const int size = static_cast<int>(xml.size());
  int status = 0;
  trapped("mujoco: mj_makeEmptyFileVFS", [&] { status = mj_makeEmptyFileVFS(vfs.get(), kFile, size); });
  if (status != 0)
    throw EngineError("mujoco: mj_makeEmptyFileVFS failed (status " + std::to_string(status) + ")");
  const int id = mj_findFileVFS(vfs.get(), kFile);
  if (id < 0) throw EngineError("mujoco: the model file vanished from the VFS");
  std::memcpy(vfs->filedata[id], xml.data(), xml.size());

  char error[1024] = "";
  mjModel* m = nullptr;
  trapped("mujoco: mj_loadXML", [&] { m = mj_loadXML(kFile, vfs.get(), error, sizeof error); });
  if (!m)
    throw InputError(std::string("mujoco: MuJoCo rejected the model: ") + (error[0] ? error : "no message"));
  if (error[0]) std::fprintf(stderr, "MuJoCo warning while loading the model: %s\n", error);
  return ModelPtr(m);
}

DataPtr make_data(const mjModel* m) {
  mjData* d = nullptr;
  trapped("mujoco: mj_makeData", [&] { d = mj_makeData(m); });
  if (!d) throw EngineError("mujoco: mj_makeData returned no data");
  return DataPtr(d);
}

std::string library_version() {
  const int v = mj_version();  // e.g. 222 for 2.2.2
  return std::to_string(v / 100) + "." + std::to_string(v / 10 % 10) + "." + std::to_string(v % 10);
}

}  // namespace crossdyn::mujoco
