# Sanitizer and fuzzing builds (docs/reliability.md).
#
# CROSSDYN_SANITIZE=ON: everything (library, CLI, plugins, tests) is built
# with AddressSanitizer and UndefinedBehaviorSanitizer; any undefined
# behaviour aborts the test (-fno-sanitize-recover). scripts/test.sh
# --sanitize builds it in its own tree (build-asan/). Engine libraries are
# not rebuilt: ASan sees their heap through the interceptors only.
#
# CROSSDYN_FUZZ=ON (clang only): the parsers are built with libFuzzer
# coverage plus ASan/UBSan, and tests/fuzz/ gives one fuzzer per parser
# (scripts/test.sh --fuzz).
option(CROSSDYN_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(CROSSDYN_FUZZ "Build the libFuzzer targets (clang) in tests/fuzz/" OFF)

if(CROSSDYN_SANITIZE OR CROSSDYN_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CROSSDYN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CROSSDYN_FUZZ needs clang (libFuzzer): configure with CXX=clang++ CC=clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
