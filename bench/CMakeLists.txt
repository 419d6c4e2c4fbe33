# Speed is measured here, never asserted in unit tests. Run:
#   ./build/bench_analytic --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_analytic bench_analytic.cpp)
target_link_libraries(bench_analytic PRIVATE crossdyn_core benchmark::benchmark crossdyn_warnings)
