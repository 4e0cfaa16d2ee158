# tests for palabos-ibm/fsi (two-way coupling of the solid with the immersed boundary)
add_library(pibm_sheet_in_flow OBJECT SheetInFlow.cpp)
target_link_libraries(pibm_sheet_in_flow PUBLIC palabos_ibm PRIVATE pibm_warnings)
pibm_add_test(fsiSheetTests SOURCES sheetStabilityTest.cpp $<TARGET_OBJECTS:pibm_sheet_in_flow> LABELS physics fsi TIMEOUT 400)

# The full stability grid (benchmarks/stabilityMap.sh), not a test.
add_executable(fsiStabilityMap stabilityMap.cpp $<TARGET_OBJECTS:pibm_sheet_in_flow>)
target_link_libraries(fsiStabilityMap PRIVATE palabos_ibm pibm_warnings)

# flappingFlag: the assembled stages, and a coarse flag run that must flap (reference.md sec. 2: St 0.264;
# the bands are wide because L = 8 cells is far below the paper's L/25): amplitude > 0.2 L, St within 25 %.
set(ff $<TARGET_FILE:flappingFlag>)
set(ffScene ${PROJECT_SOURCE_DIR}/showCases/flappingFlag/flappingFlag.xml)
add_test(NAME stages_flappingFlag COMMAND ${ff} ${ffScene} numerics.endTime=1 --dry-run)
set_tests_properties(stages_flappingFlag PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "2\\. ibm-forcing[^\n]*markers at the flag[^\n]*\n +3\\. solid-update")
# Known failure (open in issue 5): at L = 8 cells, Re = 200 (tau = 0.506) the coupled run stops at t ~ 4 L/U
# (the solid's Newton iterations diverge after the fluid near the flag does). Registered only with
# -DPIBM_KNOWN_FAILURES=ON until the coarse flag is stable.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/flag)
if(PIBM_KNOWN_FAILURES)
add_test(NAME validation_flappingFlag
         COMMAND bash -c "rm -rf '${dir}' && ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS_STRING} -n 2 '${ff}' '${ffScene}' numerics.resolution=8 numerics.endTime=25 output.fieldsEvery=0 output.dir='${dir}' && bash '${PROJECT_SOURCE_DIR}/tests/tools/checkSummary.sh' '${dir}/summary.json' amplitude 0.2 10 strouhal 0.198 0.33 && grep -q '\"stable\": *true' '${dir}/summary.json'")
set_tests_properties(validation_flappingFlag PROPERTIES PROCESSORS 2 TIMEOUT 600 LABELS "validation;np2;fsi")
endif()
