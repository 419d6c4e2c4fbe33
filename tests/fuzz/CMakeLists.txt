# Fuzz targets for the three parsers of outside input (docs/reliability.md):
# the model loader, the suite loader and the CSV reader.
#
# Every build: fuzz_replay_<target> runs the target over its seed corpus
# (committed files) and its regressions/ (inputs a fuzzer once crashed on),
# as ctest Fuzz.Replay.<target>; in build-asan/ that is under ASan/UBSan.
# CROSSDYN_FUZZ=ON (clang): fuzz_<target> is the libFuzzer binary that
# scripts/test.sh --fuzz runs for a bounded time.
set(CROSSDYN_FUZZ_TARGETS model_file suite_file csv)
set(CROSSDYN_FUZZ_SEEDS_model_file ${PROJECT_SOURCE_DIR}/models)
set(CROSSDYN_FUZZ_SEEDS_suite_file ${PROJECT_SOURCE_DIR}/suites ${PROJECT_SOURCE_DIR}/tests/harness/data)
set(CROSSDYN_FUZZ_SEEDS_csv ${PROJECT_SOURCE_DIR}/tests/data ${PROJECT_SOURCE_DIR}/reports/example/data)

foreach(t IN LISTS CROSSDYN_FUZZ_TARGETS)
  add_executable(fuzz_replay_${t} fuzz_${t}.cpp replay_main.cpp)
  target_compile_definitions(fuzz_replay_${t} PRIVATE CROSSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(fuzz_replay_${t} PRIVATE crossdyn_core crossdyn_warnings)
  add_dependencies(fuzz_replay_${t} crossdyn-analytic)
  add_test(NAME Fuzz.Replay.${t} COMMAND fuzz_replay_${t} ${CROSSDYN_FUZZ_SEEDS_${t}}
                                         ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t})
  if(CROSSDYN_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_compile_definitions(fuzz_${t} PRIVATE CROSSDYN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    target_link_libraries(fuzz_${t} PRIVATE crossdyn_core)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    add_dependencies(fuzz_${t} crossdyn-analytic)  # the suite loader checks engine ids against plugins
  endif()
endforeach()

# For scripts/test.sh --fuzz: one line per target, "name seed-dir...".
set(_lines "")
foreach(t IN LISTS CROSSDYN_FUZZ_TARGETS)
  list(JOIN CROSSDYN_FUZZ_SEEDS_${t} " " _seeds)
  string(APPEND _lines "${t} ${_seeds} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}\n")
endforeach()
file(WRITE ${CMAKE_BINARY_DIR}/fuzz-targets.txt "${_lines}")
