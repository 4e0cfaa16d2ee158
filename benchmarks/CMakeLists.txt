# Benchmarks (not tests): cell updates per second and ratios against stock Palabos, measured in the same run.
add_executable(fluidOnlyBenchmark fluidOnlyBenchmark.cpp)
target_link_libraries(fluidOnlyBenchmark PRIVATE palabos_ibm benchmark::benchmark pibm_warnings)
include(ibm.cmake)
