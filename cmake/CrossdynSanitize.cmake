# Sanitizer and fuzzing builds (docs/reliability.md).
#
# CROSSDYN_SANITIZE=ON: everything (library, CLI, plugins, tests) is built
# with AddressSanitizer and UndefinedBehaviorSanitizer; any undefined
# behaviour aborts the test (-fno-sanitize-recover). Engine libraries are
# not rebuilt: ASan sees their heap through the interceptors only.
#
# CROSSDYN_FUZZ=ON (clang only): everything also gets libFuzzer's coverage
# hooks (-fsanitize=fuzzer-no-link, harmless to ordinary programs), and
# tests/fuzz/ links one fuzzer per parser. scripts/test.sh --sanitize
# builds a GCC tree with CROSSDYN_SANITIZE (build-asan/), --fuzz a clang
# tree with CROSSDYN_FUZZ (build-fuzz/).
option(CROSSDYN_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(CROSSDYN_FUZZ "Build the libFuzzer targets (clang) in tests/fuzz/" OFF)

if(CROSSDYN_SANITIZE OR CROSSDYN_FUZZ)
  # -O1 -g1 after the build type's flags (the last -O wins): instrumented
  # -O2 -g compiled twice as slowly as the normal build (adapters/dart/
  # dart_engine.cpp: 22.1 s CPU against 12.1 s uninstrumented; 11.4 s at
  # -O1 -g1, measured 2026-12-15), which made the sanitizer pass the longest
  # part of CI. -O1 is what ASan's documentation recommends; -g1 keeps the
  # line tables a finding's stack trace needs.
  add_compile_options(-O1 -g1)
  # float-cast-overflow: clang's `undefined` has it, GCC's does not; a double
  # outside int's range cast to int is what the suite fuzzer found in CI
  # (jobs: 2e12, 2026-12-15) and the GCC tree had replayed it unnoticed.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
  # Eigen trusts glibc's malloc to be 16-byte aligned, and so frees with
  # plain free(), only when __SANITIZE_ADDRESS__ is not defined
  # (Eigen/src/Core/util/Memory.h); otherwise it uses its own over-aligned
  # handmade_aligned_malloc/free. libdart is built without ASan, so vectors
  # it allocates (MetaSkeleton::getPositions() and the like) came from
  # malloc, and our instrumented code freed them as handmade blocks:
  # heap-buffer-overflow in handmade_aligned_free, 48 DART tests
  # (2026-12-15). ASan's malloc aligns to 16 bytes on x86-64 as glibc's
  # does, so the uninstrumented choice is right for both sides.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    # clang links the sanitizer runtimes into executables only: a plugin's
    # hooks stay undefined until crossdyn (or a test) loads it.
    set(CROSSDYN_PLUGINS_ALLOW_UNDEFINED ON)
  endif()
endif()
if(CROSSDYN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CROSSDYN_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
