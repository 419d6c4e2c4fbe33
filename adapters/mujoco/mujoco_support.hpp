// MuJoCo plumbing shared by the adapter and its tests: error handling that
// never exits the process, RAII ownership, and loading MJCF from a string.
//
// Errors. MuJoCo reports fatal errors through mju_error: without a handler it
// prints "ERROR: ..." and exits the process; with mju_user_error set it calls
// that and, in Debian's 2.2.2, returns to the failing routine if the handler
// returns, which then goes on with an invalid result (measured in
// tests/engines/mujoco/errors_test.cpp). So the handler must not return. MuJoCo's
// own Python bindings and its model compiler do not throw C++ exceptions
// through MuJoCo's C frames (undefined behaviour); they setjmp before calling
// into MuJoCo and longjmp back from the handler. `trapped` does the same and
// then throws EngineError in C++ code. An error outside any `trapped` call
// (not expected: the adapter traps every call) falls back to throwing from
// the handler, which Debian's libmujoco (built with unwind tables) survives;
// tests/engines/mujoco checks both paths.
//
// Warnings (mju_user_warning) would be printed on stdout, where they would
// corrupt CSV output: they are written to stderr instead and remembered.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

#include "crossdyn/engine.hpp"

namespace crossdyn::mujoco {

// Points mju_user_error and mju_user_warning at crossdyn's handlers. Every
// `trapped` call does it, so no other setup is needed; idempotent.
void install_handlers();

// The last MuJoCo warning seen on this thread ("" if none).
std::string last_warning();

namespace detail {
// Calls fn(context) with an mju_error trap armed. Returns false and fills
// `message` if MuJoCo raised an error inside.
bool call_trapped(void (*fn)(void*), void* context, std::string& message);
}  // namespace detail

// Runs `f` (plain MuJoCo C calls only: a longjmp may leave it, so it must own
// no object with a destructor) and turns an mju_error inside into
// EngineError("<what>: MuJoCo error: <message>").
template <class F>
void trapped(const char* what, F&& f) {
  using Fn = std::remove_reference_t<F>;
  std::string message;
  if (!detail::call_trapped([](void* p) { (*static_cast<Fn*>(p))(); }, &f, message))
    throw EngineError(std::string(what) + ": MuJoCo error: " + message);
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

// Compiles MJCF text. The text goes through a heap-allocated mjVFS (about
// 2 MB, too big for the stack) because MuJoCo 2.2 has no loader for strings.
// Throws InputError with MuJoCo's message when the model is rejected.
ModelPtr load_mjcf(const std::string& xml);

DataPtr make_data(const mjModel* m);

// "2.2.2", from the library loaded at run time.
std::string library_version();

}  // namespace crossdyn::mujoco
