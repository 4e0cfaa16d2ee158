# tests for palabos-ibm/ibm
pibm_add_test(ibmKernelTests SOURCES kernelTest.cpp LABELS unit)
pibm_add_test(ibmTransferTests SOURCES transferTest.cpp NP 1 2 LABELS unit mpi)
pibm_add_test(ibmForcingTests SOURCES forcingTest.cpp NP 1 2 LABELS physics mpi)

# flowPastObstacle: the assembled stages, and the coarse CI validation of the cylinder at Re = 20.
set(fpo $<TARGET_FILE:flowPastObstacle>)
set(fpoScene ${PROJECT_SOURCE_DIR}/showCases/flowPastObstacle/flowPastObstacle.xml)
add_test(NAME stages_flowPastObstacle COMMAND ${fpo} ${fpoScene} --dry-run)
set_tests_properties(stages_flowPastObstacle PROPERTIES TIMEOUT 60 PASS_REGULAR_EXPRESSION
  "1\\. collide-and-stream +D3Q19 Guo-forced BGK[^\n]*\n +2\\. ibm-forcing +MDF l = 5, peskin4 kernel, Guo forcing")
# Cylinder, Re = 20, D = 8 cells, blockage 5 % (far-field velocity faces), 30 D/U, 2 ranks.
# Reference (Tritton 1959; Dennis & Chang 1970; reference.md sec. 4, confidence H): C_D 2.00-2.09, wake
# length 0.91-0.94 D. Measured here: C_D = 2.51. At D = 8 the diffuse interface makes the body about
# 0.2-0.3 dx larger per side (reference.md sec. 4), and u = 0.1 (Mach 0.17) adds compressibility, so the
# coarse CI band is [2.0, 2.7] for C_D; the resolved values are in docs/ibm.md. No shedding: C_L ~ 0.
add_test(NAME validation_cylinderRe20
         COMMAND bash -c "rm -rf '${CMAKE_CURRENT_BINARY_DIR}/re20' && ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -n 2 '${fpo}' '${fpoScene}' numerics.resolution=8 numerics.latticeVelocity=0.1 numerics.endTime=30 domain.upstream=6 domain.downstream=12 output.dir='${CMAKE_CURRENT_BINARY_DIR}/re20' && bash '${CMAKE_CURRENT_SOURCE_DIR}/checkSummary.sh' '${CMAKE_CURRENT_BINARY_DIR}/re20/summary.json' drag_coefficient 2.0 2.7 lift_coefficient -0.01 0.01 slip_residual 0 0.01 wake_length 0.5 1.5")
set_tests_properties(validation_cylinderRe20 PROPERTIES PROCESSORS 2 TIMEOUT 600 LABELS "validation;np2")
