# palabos-ibm: immersed-boundary thin flexible structures for Palabos.
# SPDX-License-Identifier: AGPL-3.0-or-later
cmake_minimum_required(VERSION 3.18)
project(palabos-ibm VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(PalabosQuirks)

option(PIBM_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(PIBM_BUILD_SHOWCASES "Build the showCases" ${PROJECT_IS_TOP_LEVEL})
option(PIBM_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})

find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(CHOLMOD REQUIRED)          # cmake/FindCHOLMOD.cmake: Debian libsuitesparse-dev, the solid's solver
find_package(nlohmann_json 3.10 REQUIRED)   # Debian nlohmann-json3-dev: summary.json, checkpoints
find_package(Palabos REQUIRED)          # cmake/FindPalabos.cmake: Debian libplb-dev or -DPalabos_ROOT=<prefix>
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
if(NOT HDF5_IS_PARALLEL)
  message(FATAL_ERROR "palabos-ibm writes fields with parallel HDF5; found a serial HDF5 (${HDF5_C_LIBRARIES}). "
                      "On Debian install libhdf5-openmpi-dev.")
endif()

# Warnings for our own code; Palabos' headers come in as SYSTEM includes so that their
# warnings (auto_ptr, unused variables) do not drown ours.
add_library(pibm_warnings INTERFACE)
target_compile_options(pibm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wnon-virtual-dtor -Wshadow=local)

add_subdirectory(palabos-ibm)

if(PIBM_BUILD_SHOWCASES)
  add_subdirectory(showCases)
endif()
if(PIBM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PIBM_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  else()
    message(STATUS "Google Benchmark not found: benchmarks/ skipped")
  endif()
endif()

# Installed CMake package: find_package(PalabosIBM) then link PalabosIBM::palabos_ibm.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(TARGETS palabos_ibm ${PIBM_MODULE_TARGETS} EXPORT PalabosIBMTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY palabos-ibm/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/palabos-ibm FILES_MATCHING PATTERN "*.h" PATTERN "*.hh")
install(FILES cmake/FindPalabos.cmake cmake/FindCHOLMOD.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PalabosIBM)
install(EXPORT PalabosIBMTargets NAMESPACE PalabosIBM:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PalabosIBM)
configure_package_config_file(cmake/PalabosIBMConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/PalabosIBMConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PalabosIBM)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/PalabosIBMConfig.cmake DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/PalabosIBM)
