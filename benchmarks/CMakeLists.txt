# Benchmarks (not tests): cell updates per second and ratios against stock Palabos, measured in the same run.
add_executable(fluidOnlyBenchmark fluidOnlyBenchmark.cpp)
target_link_libraries(fluidOnlyBenchmark PRIVATE palabos_ibm benchmark::benchmark pibm_warnings)
include(ibm.cmake)
include(contact.cmake)

# The accuracy-cost study: benchmarks/accuracyCost.sh runs the sweep, accuracy_cost_report.py (matplotlib)
# turns the runs into the CSV, the Markdown table and the plots. Its quick mode runs in CI (a 2-level
# filament sweep); tests/plots checks the report itself on synthetic runs.
if(PIBM_BUILD_TESTS AND PIBM_BUILD_SHOWCASES)
  add_test(NAME accuracyCost_quick
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/accuracyCost.sh --quick --build ${PROJECT_BINARY_DIR}
                   --out ${CMAKE_CURRENT_BINARY_DIR}/accuracyCostQuick --np 2)
  set_tests_properties(accuracyCost_quick PROPERTIES PROCESSORS 2 TIMEOUT 900 LABELS "benchmark;np2")
endif()

# The vessel's wall methods on circular Couette flow (benchmarks/circularCouette.sh, docs/vessel-walls.md).
add_executable(circularCouette circularCouette.cpp)
target_include_directories(circularCouette PRIVATE ${PROJECT_SOURCE_DIR}/tests/fluid)
target_link_libraries(circularCouette PRIVATE palabos_ibm pibm_warnings)

# The implicit solid alone, per point and step (docs/solid.md, docs/performance.md).
add_executable(solidBenchmark solidBenchmark.cpp)
target_link_libraries(solidBenchmark PRIVATE palabos_ibm pibm_warnings)
