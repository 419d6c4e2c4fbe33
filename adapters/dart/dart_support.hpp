// DART plumbing shared by the adapter and its tests: calls into DART that
// never end the process and never write on stdout.
//
// Aborts. Debian's libdart 6.12 is built with assertions on (3904 calls to
// __assert_fail in libdart.so.6.12.1), and finite input a user may give
// reaches them: a step under a torque of 1e300 N·m, or from a joint rate of
// 1e200 rad/s, fails `!math::isNan(beta)` or `math::verifyTransform(mT)`
// inside World::step and abort()s (measured in tests/engines/dart/
// errors_test.cpp). So `call_dart` arms a SIGABRT handler and siglongjmps
// back out of the failed call, as MuJoCo's own bindings longjmp out of
// mju_error. (Throwing from the handler instead would unwind through the
// signal frame, glibc's abort() and __assert_fail, which C++ declares
// noexcept: an exception reaching a DART call site of it that its function's
// exception table does not cover calls std::terminate.) DART's frames in
// between are abandoned without running their destructors (memory may
// leak; nothing else is shared), and the engine that made the call must be
// treated as unusable afterwards (DartEngine refuses every further call).
// glibc's abort() releases its lock before raising SIGABRT and supports a
// handler that does not return. Outside `call_dart`, SIGABRT goes to
// whatever handler was installed before (by default: the process ends).
//
// Stdout. DART's dtmsg (e.g. "[NameManager::issueNewName] ... is a
// duplicate, so it has been renamed") writes on std::cout, which carries
// crossdyn's CSV results. Inside `call_dart`, std::cout writes to std::cerr's
// buffer (dtwarn and dterr already go there). The harness runs every job in
// its own process and one thread, so the swap is not seen by other output.
#pragma once

#include <string>
#include <type_traits>

#include "crossdyn/engine.hpp"

namespace crossdyn::dart_adapter {

namespace detail {
// Calls fn(context) with std::cout sent to stderr and an abort trap armed.
// Returns false and fills `message` if DART aborted (an assertion failed) or
// threw.
bool call_guarded(void (*fn)(void*), void* context, std::string& message);
}  // namespace detail

// Runs `f` (calls into DART; it may be abandoned by a siglongjmp, so it must
// own no object with a destructor: write results into captured variables)
// and turns a DART abort or exception inside into
// EngineError("<what>: <why>").
template <class F>
void call_dart(const std::string& what, F&& f) {
  using Fn = std::remove_reference_t<F>;
  std::string message;
  if (!detail::call_guarded([](void* p) { (*static_cast<Fn*>(p))(); }, &f, message))
    throw EngineError(what + ": " + message);
}

// The same with the context "<who>: <what>", composed only on failure: no
// string is built on the way in (the adapter calls this once per step and
// per query, where a heap string cost 2 % of a step; bench/run_all.sh).
template <class F>
void call_dart(const char* who, const char* what, F&& f) {
  using Fn = std::remove_reference_t<F>;
  std::string message;
  if (!detail::call_guarded([](void* p) { (*static_cast<Fn*>(p))(); }, &f, message))
    throw EngineError(std::string(who) + ": " + what + ": " + message);
}

// "6.12.1": DART_VERSION of the headers the adapter was compiled against.
// DART 6.12 offers no run-time version query (no such function in
// libdart.so), so EngineInfo::version_source is "build".
std::string build_version();

// 17 significant digits, so that the number reads back exactly.
std::string format_exact(double x);

}  // namespace crossdyn::dart_adapter
