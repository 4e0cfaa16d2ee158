# IBM cost: per marker per iteration, and the IBM share of the step in the cylinder case (ibmBenchmark.cpp).
add_executable(ibmBenchmark ${CMAKE_CURRENT_LIST_DIR}/ibmBenchmark.cpp)
target_link_libraries(ibmBenchmark PRIVATE palabos_ibm benchmark::benchmark pibm_warnings)
