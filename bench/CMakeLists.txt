# Google Benchmark is optional: without it the benchmarks are skipped, saying so.
find_package(benchmark QUIET)
if(NOT benchmark_FOUND)
  message(STATUS "airplane: benchmarks skipped: Google Benchmark not found (Debian: libbenchmark-dev)")
  return()
endif()
add_executable(airplane_bench airplane_bench.cpp)
target_link_libraries(airplane_bench PRIVATE airplane::report benchmark::benchmark
                      airplane_warnings)
