# The plugin library: one static library per folder (one concern each), with its dependencies declared one
# way. Every .cpp of a folder belongs to its module. palabos_ibm (PalabosIBM::palabos_ibm) is all of them.
#
#   base (Palabos' headers, the vector type)   scene (XML scenes, keys, errors)
#   analysis (periods, cycles, wakes, window statistics of series; plain C++)
#   units <- scene                             io <- base
#   fluid <- base io scene units               ibm <- base fluid scene
#   rigid <- base fluid ibm                    solid <- io
#   fsi <- ibm io solid                        contact <- base fsi rigid
#   core <- fluid io scene units               runner <- all of the above
#
# tests/modules checks that no folder includes a header of a module it does not declare here, and that the
# graph has no cycle.

set(PIBM_MODULE_TARGETS "")

# pibm_add_module(<folder> [DEPENDS <modules...>] [LIBRARIES <public libraries...>]
#                 [PRIVATE_LIBRARIES <private libraries...>])
function(pibm_add_module name)
  cmake_parse_arguments(ARG "" "" "DEPENDS;LIBRARIES;PRIVATE_LIBRARIES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  set(target pibm_${name})
  set(deps "")
  foreach(dep IN LISTS ARG_DEPENDS)
    list(APPEND deps pibm_${dep})
  endforeach()
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} PUBLIC ${deps} ${ARG_LIBRARIES}
                                    PRIVATE $<BUILD_INTERFACE:pibm_warnings> ${ARG_PRIVATE_LIBRARIES})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${deps} ${ARG_LIBRARIES})
  endif()
  set(PIBM_MODULE_TARGETS ${PIBM_MODULE_TARGETS} ${target} PARENT_SCOPE)
endfunction()

pibm_add_module(base LIBRARIES Palabos::Palabos MPI::MPI_CXX Eigen3::Eigen)  # Palabos 1.5 includes Eigen
pibm_add_module(scene LIBRARIES Palabos::Palabos)
pibm_add_module(analysis)
pibm_add_module(units DEPENDS scene)
pibm_add_module(io DEPENDS base LIBRARIES nlohmann_json::nlohmann_json PRIVATE_LIBRARIES ${HDF5_C_LIBRARIES})
target_include_directories(pibm_io SYSTEM PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(pibm_io PRIVATE ${HDF5_C_DEFINITIONS})
pibm_add_module(fluid DEPENDS base io scene units)
pibm_add_module(ibm DEPENDS base fluid scene)
pibm_add_module(rigid DEPENDS base fluid ibm)
pibm_add_module(solid DEPENDS io LIBRARIES Eigen3::Eigen CHOLMOD::CHOLMOD)
pibm_add_module(fsi DEPENDS ibm io solid)
pibm_add_module(contact DEPENDS base fsi rigid)
pibm_add_module(core DEPENDS fluid io scene units)
pibm_add_module(runner DEPENDS analysis base contact core fluid fsi ibm io rigid scene solid units)

add_library(palabos_ibm INTERFACE)
add_library(PalabosIBM::palabos_ibm ALIAS palabos_ibm)
target_link_libraries(palabos_ibm INTERFACE ${PIBM_MODULE_TARGETS})
set(PIBM_MODULE_TARGETS ${PIBM_MODULE_TARGETS} PARENT_SCOPE)
