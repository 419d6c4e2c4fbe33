# Speed is measured here, never asserted in unit tests. Run:
#   ./build/bench_analytic --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_analytic bench_analytic.cpp)
target_link_libraries(bench_analytic PRIVATE crossdyn_core benchmark::benchmark crossdyn_warnings)

# Steps per second of every engine variant, side by side:
#   ./build/bench_engines --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_engines bench_engines.cpp)
target_link_libraries(bench_engines PRIVATE crossdyn_core benchmark::benchmark crossdyn_warnings)
foreach(adapter IN LISTS CROSSDYN_BUILT_ADAPTERS)
  add_dependencies(bench_engines crossdyn-${adapter})
endforeach()
