# Speed is measured here, never asserted in unit tests (docs/performance.md).
# The analytic model's dynamics against N, and the cost exponents:
#   ./build/bench_analytic --benchmark_repetitions=5 --benchmark_min_time=0.2 \
#       --benchmark_report_aggregates_only=true --benchmark_out=analytic.json --benchmark_out_format=json
#   python3 bench/fit_exponents.py analytic.json
# Raw mj_inverse/mj_forward beside the analytic model: adapters/mujoco/bench_raw_mujoco.cpp.
add_executable(bench_analytic bench_analytic.cpp)
target_link_libraries(bench_analytic PRIVATE crossdyn_core benchmark::benchmark crossdyn_warnings)

# Steps per second of every engine variant, side by side:
#   ./build/bench_engines --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
add_executable(bench_engines bench_engines.cpp)
target_link_libraries(bench_engines PRIVATE crossdyn_core benchmark::benchmark crossdyn_warnings)
foreach(adapter IN LISTS CROSSDYN_BUILT_ADAPTERS)
  add_dependencies(bench_engines crossdyn-${adapter})
endforeach()

# Step and inverse-dynamics time against the arm size, every engine, on
# models written by `crossdyn model` (docs/performance.md):
#   bench/run_scaling.sh build
add_executable(bench_engine_scaling bench_engine_scaling.cpp)
target_link_libraries(bench_engine_scaling PRIVATE crossdyn_core benchmark::benchmark crossdyn_warnings)
foreach(adapter IN LISTS CROSSDYN_BUILT_ADAPTERS)
  add_dependencies(bench_engine_scaling crossdyn-${adapter})
endforeach()
