# Sanitizer and fuzzing builds (docs/reliability.md).
#
# CROSSDYN_SANITIZE=ON: everything (library, CLI, plugins, tests) is built
# with AddressSanitizer and UndefinedBehaviorSanitizer; any undefined
# behaviour aborts the test (-fno-sanitize-recover). Engine libraries are
# not rebuilt: ASan sees their heap through the interceptors only.
#
# CROSSDYN_FUZZ=ON (clang only): everything also gets libFuzzer's coverage
# hooks (-fsanitize=fuzzer-no-link, harmless to ordinary programs), and
# tests/fuzz/ links one fuzzer per parser. scripts/test.sh --sanitize and
# --fuzz share one such tree (build-asan/, both options on).
option(CROSSDYN_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(CROSSDYN_FUZZ "Build the libFuzzer targets (clang) in tests/fuzz/" OFF)

if(CROSSDYN_SANITIZE OR CROSSDYN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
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
