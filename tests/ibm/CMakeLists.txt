# tests for palabos-ibm/ibm
pibm_add_test(ibmKernelTests SOURCES kernelTest.cpp LABELS unit)
pibm_add_test(ibmTransferTests SOURCES transferTest.cpp NP 1 2 LABELS unit mpi)
pibm_add_test(ibmForcingTests SOURCES forcingTest.cpp NP 1 2 LABELS physics mpi)

# flowPastObstacle: the assembled stages, and the coarse CI validation of the cylinder at Re = 20.
set(fpo $<TARGET_FILE:flowPastObstacle>)
set(fpoScene ${PROJECT_SOURCE_DIR}/showCases/flowPastObstacle/flowPastObstacle.xml)
set(fpoStl ${PROJECT_SOURCE_DIR}/showCases/flowPastObstacle/stl.xml)
# The stage tests run the dry run through tools/expectOutput.sh: exit status 0 and the stages printed.
add_test(NAME stages_flowPastObstacle COMMAND ${PIBM_EXPECT} --match
  "1\\. collide-and-stream +D3Q19 Guo-forced BGK[^\n]*\n +2\\. blow-up-watch[^\n]*\n +3\\. ibm-forcing +MDF l = 5, peskin4 kernel, Guo forcing"
  -- ${fpo} ${fpoScene} --dry-run)
set_tests_properties(stages_flowPastObstacle PROPERTIES TIMEOUT 60)
# The solid core is a stage of its own, before the forcing; the absorbing layers run inside collide-and-stream.
add_test(NAME stages_flowPastObstacleSolidCore COMMAND ${PIBM_EXPECT} --match
  "1\\. collide-and-stream +D3Q19 Guo-forced BGK, fused kernel, absorbing layers 20 cells[^\n]*\n +2\\. blow-up-watch[^\n]*\n +3\\. solid-core +[0-9]+ nodes reset to rest[^\n]*\n +4\\. ibm-forcing"
  -- ${fpo} ${fpoScene} obstacle.solidCore=true domain.absorbing=2 --dry-run)
set_tests_properties(stages_flowPastObstacleSolidCore PROPERTIES TIMEOUT 60)
# Coarse CI checks of the cylinder (each under ~2 min on 2 cores); the resolved runs are
# benchmarks/cylinderValidation.sh, results in docs/validation.md. All: D = 8 cells, u = 0.1 (Mach 0.17), inflow
# 5 D upstream, outflow 10 D downstream, far-field velocity faces 20 D apart (blockage 5 %), 2 ranks.
# Reference (unconfined; Tritton 1959, Dennis & Chang 1970; docs/references.md): Re = 20
# C_D 2.00-2.09, L_w 0.91-0.94 D; Re = 40 C_D 1.50-1.58, L_w 2.10-2.35 D; Re = 100 St 0.164-0.166.
# Coarse bands, stated before the runs: C_D may lie up to 30 % above the reference (the diffuse interface
# makes the body about 0.2-0.3 dx larger, i.e. 3-4 % of D at D = 8; the inflow only 5 D upstream and the
# far-field faces confine the flow; Mach 0.17), and the wake length within +-0.45 D (about +-3.5 dx) of the
# reference; St within 10 %. These catch broken physics, not accuracy (docs/validation.md has the resolved values).
set(fpoCi numerics.resolution=8 numerics.latticeVelocity=0.1 domain.lower=-5,-10,0 domain.upper=10,10,0)
# The steady checks run the retracted wall with a solid core (docs/method.md): a solid core inside the markers
# and the ring retracted by 0.6 dx. With plain markers the coarse wake is 1.5 x the reference (L_w 1.48 D at
# Re 20, 3.46 D at Re 40; the unretracted ring's wall sits about 1.2 dx outside the markers at R1 = 4) and fails
# its band. 0.6 dx was measured at R1 = 8; at this R1 = 4 and tau 0.56 it leaves the wall
# -0.017 dx from the surface (ibmCurvedWallOffsetAtRe40Tests, docs/method.md).
# Measured with the core (29 s and 44 s on 2 ranks in the suite): Re = 20 C_D 2.437, L_w 1.015 D; Re = 40
# C_D 1.825, L_w 2.489 D; slip 3e-6 and 3e-6. Each check has, besides its literature band, a regression band
# around today's value (C_D and St +-2 %, wake length +-3 %), so that a change of the method shows.
set(fpoCiWall obstacle.solidCore=true obstacle.retraction=0.6)
function(pibm_cylinder_test name)
  cmake_parse_arguments(arg "" "" "KEYS;CHECKS" ${ARGN})
  set(dir ${CMAKE_CURRENT_BINARY_DIR}/${name})
  list(JOIN arg_KEYS " " keys)
  list(JOIN arg_CHECKS " " checks)
  add_test(NAME ${name}
           COMMAND bash -c "rm -rf '${dir}' && ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS_STRING} -n 2 '${fpo}' '${fpoScene}' ${keys} output.dir='${dir}' && bash '${PROJECT_SOURCE_DIR}/tests/tools/checkSummary.sh' '${dir}/summary.json' ${checks}")
  set_tests_properties(${name} PROPERTIES PROCESSORS 2 TIMEOUT 600 LABELS "validation;np2")
endfunction()
pibm_cylinder_test(validation_cylinderRe20 KEYS ${fpoCi} ${fpoCiWall} flow.Re=20 numerics.endTime=20
  CHECKS drag_coefficient 2.0 2.72 drag_coefficient 2.389 2.486 wake_length 0.46 1.39 wake_length 0.985 1.046
         lift_coefficient -0.01 0.01 slip_residual 0 0.01)
pibm_cylinder_test(validation_cylinderRe40 KEYS ${fpoCi} ${fpoCiWall} flow.Re=40 numerics.endTime=30
  CHECKS drag_coefficient 1.5 2.05 drag_coefficient 1.788 1.861 wake_length 1.65 2.8 wake_length 2.415 2.564
         lift_coefficient -0.01 0.01 slip_residual 0 0.01)
# Re = 100 shedding, with 2 D absorbing layers on the inflow, lateral and outflow faces (domain.absorbing).
# Without them this run locked onto St 0.288: the shedding's lift radiates pressure waves, which the faces
# reflect into standing waves across the domain; the lowest lateral mode of a 20 D periodic box is at
# c_s / (20 D) = 5.77 U / 20 D, i.e. St 0.29 at this Mach number (docs/method.md). Reference
# St 0.164-0.166 (Williamson 1996), band +-10 %; C_D 1.33-1.36, band up to 30 % above
# it as for Re = 20 / 40. Lateral faces periodic (without the layers, far-field velocity faces diverged at
# the inflow corner on this coarse grid). Measured (2 ranks, in the suite): St 0.1618, C_D 1.690; regression bands
# +-2 % around them.
pibm_cylinder_test(validation_cylinderRe100 KEYS ${fpoCi} domain.yMin=periodic domain.yMax=periodic domain.absorbing=2 flow.Re=100
  flow.perturbation=0.5 numerics.endTime=60
  CHECKS strouhal 0.148 0.183 strouhal 0.1586 0.1650 drag_coefficient 1.33 1.77 drag_coefficient 1.656 1.724
         slip_residual 0 0.01)

# The impeller (4 flat blades, D = 12 cells, tip speed 0.05, Re = 50) in a closed box 2.5 D wide,
# 3 revolutions from rest: it must stay stable (finite, bounded energy) and the fluid must drag on it
# (torque against omega, T_z < 0; laminar and confined, so no literature power number applies: the stirred
# tank's validation has one), with a regression band of +-3 % around today's T_z = -0.1955 (lattice units), and
# slip below 5 % of the tip speed.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/impeller)
set(imp $<TARGET_FILE:impellerBox>)
set(impScene ${PROJECT_SOURCE_DIR}/showCases/impellerBox/impellerBox.xml)
add_test(NAME validation_impellerBox
         COMMAND bash -c "rm -rf '${dir}' && ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS_STRING} -n 2 '${imp}' '${impScene}' output.dir='${dir}' && bash '${PROJECT_SOURCE_DIR}/tests/tools/checkSummary.sh' '${dir}/summary.json' torque_z -1e9 0 torque_z -0.2014 -0.1896 slip_residual 0 0.05 && grep -q '\"stable\": *true' '${dir}/summary.json'")
set_tests_properties(validation_impellerBox PROPERTIES PROCESSORS 2 TIMEOUT 600 LABELS "validation;np2")

# Guo forcing with Smagorinsky LES is refused before anything is written (Palabos 1.5's Guo Smagorinsky
# dynamics is inconsistent with the IBM's velocity model; docs/method.md).
add_test(NAME badInput_guoForcingWithLes
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${fpo} ${CMAKE_CURRENT_BINARY_DIR}/badGuoLes
                 "ibm.forcing.*Guo forcing with fluid.les = true" @${fpoScene} fluid.les=true)
set_tests_properties(badInput_guoForcingWithLes PROPERTIES TIMEOUT 60)

# The solid core and the absorbing layers refuse what they cannot do, before anything is written.
add_test(NAME badInput_solidCoreOnStl
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${fpo} ${CMAKE_CURRENT_BINARY_DIR}/badSolidCoreStl
                 "obstacle.solidCore.*needs a fixed, immersed, closed part" @${fpoStl} obstacle.solidCore=true)
add_test(NAME badInput_absorbingTooThick
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${fpo} ${CMAKE_CURRENT_BINARY_DIR}/badAbsorbing
                 "domain.absorbing.*reaches the kernel support of obstacle" @${fpoScene} domain.absorbing=7.8)
add_test(NAME badInput_spanBelowKernel
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${fpo} ${CMAKE_CURRENT_BINARY_DIR}/badSpan
                 "domain.span.*narrower than the kernel's support" @${fpoScene} domain.span=2)
add_test(NAME badInput_absorbingMemoryWithoutLayers
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${fpo} ${CMAKE_CURRENT_BINARY_DIR}/badAbsorbingMemory
                 "domain.absorbingMemory.*has no layers to act on" @${fpoScene} domain.absorbingMemory=5)
set_tests_properties(badInput_solidCoreOnStl badInput_absorbingTooThick badInput_spanBelowKernel
                     badInput_absorbingMemoryWithoutLayers PROPERTIES TIMEOUT 60)

# Checkpoint and restart: N + restart + N against 2N, bit-identical on 1 rank, 1e-12 when the
# second half runs on 2; the cylinder (forces.csv) and the rotating impeller (torque.csv: its phase comes
# back with the step).
set(cylinderSmall numerics.resolution=8 domain.lower=-3,-3,0 domain.upper=5,3,0 output.probeEvery=0.05)
set(impellerSmall numerics.resolution=8 output.probeEvery=0.1)
foreach(np 1 2)
  add_test(NAME restart_cylinder_np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/obstacleRestart.sh ${fpo} ${fpoScene} ${CMAKE_CURRENT_BINARY_DIR}/restartCylinder${np}
                   ${np} forces.csv 160 2 ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -- ${cylinderSmall})
  add_test(NAME restart_impeller_np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/obstacleRestart.sh ${imp} ${impScene} ${CMAKE_CURRENT_BINARY_DIR}/restartImpeller${np}
                   ${np} impeller.csv 160 2 ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -- ${impellerSmall})
  # The Oseen far field follows the running mean of the drag, which a restart replays from the samples.
  add_test(NAME restart_cylinderOseen_np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/obstacleRestart.sh ${fpo} ${fpoScene} ${CMAKE_CURRENT_BINARY_DIR}/restartCylinderOseen${np}
                   ${np} forces.csv 160 2 ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -- ${cylinderSmall} domain.farField=oseen)
  # The absorbing layers' running means are part of the checkpoint.
  add_test(NAME restart_cylinderAbsorbingMemory_np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/obstacleRestart.sh ${fpo} ${fpoScene} ${CMAKE_CURRENT_BINARY_DIR}/restartCylinderMemory${np}
                   ${np} forces.csv 160 2 ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -- ${cylinderSmall} domain.absorbing=1 domain.absorbingMemory=0.5)
  set_tests_properties(restart_cylinder_np${np} restart_impeller_np${np} restart_cylinderOseen_np${np}
                       restart_cylinderAbsorbingMemory_np${np}
                       PROPERTIES TIMEOUT 300 PROCESSORS ${np} LABELS "mpi")
endforeach()

# Bad STL input: missing, empty, not an STL, and a surface too large for the domain. One clear
# message naming obstacle.file (or the domain key), a non-zero exit, nothing written.
function(pibm_bad_stl name regex)
  add_test(NAME badInput_${name}
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${fpo} ${CMAKE_CURRENT_BINARY_DIR}/bad_${name}
                   "${regex}" @${fpoStl} ${ARGN})
  set_tests_properties(badInput_${name} PROPERTIES TIMEOUT 60)
endfunction()
pibm_bad_stl(stlMissing "obstacle.file.*nowhere/body.stl.*cannot be opened" obstacle.file=/nowhere/body.stl)
pibm_bad_stl(stlEmpty "obstacle.file.*is empty" obstacle.file=/dev/null)
pibm_bad_stl(stlNotASurface "obstacle.file.*line 1: expected 'solid'" obstacle.file=${fpoScene})
add_test(NAME badInput_stlNoFileGiven
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${fpo} ${CMAKE_CURRENT_BINARY_DIR}/bad_stlNoFileGiven
                 "obstacle.file.*missing required element"
                 "<scene><flow><Re>20</Re></flow><domain><upper>4 4 4</upper></domain><obstacle><kind>stl</kind><centre>2 2 2</centre></obstacle><numerics><endTime>1</endTime></numerics></scene>")
set_tests_properties(badInput_stlNoFileGiven PROPERTIES TIMEOUT 60)
pibm_bad_stl(stlTooLarge "obstacle.centre.*outside the domain" obstacle.size=0 obstacle.fileUnit=100)
# The example surface (showCases/flowPastObstacle/cube.stl, found beside the scene) assembles the stages.
add_test(NAME stages_flowPastObstacleStl COMMAND ${PIBM_EXPECT} --match
  "2\\. blow-up-watch[^\n]*\n +3\\. ibm-forcing +MDF l = 5, peskin4 kernel, Guo forcing, [0-9]+ markers"
  -- ${fpo} ${fpoStl} --dry-run)
set_tests_properties(stages_flowPastObstacleStl PROPERTIES TIMEOUT 60)
pibm_add_test(ibmWallOffsetTests SOURCES wallOffsetTest.cpp LABELS physics)
# Its Re 40 rings run as a second entry (GoogleTest reads GTEST_FILTER), so that ctest can run the two halves
# side by side (352 s and 312 s in a clean-clone suite before the D = 24 ring, which adds about 30 s to the
# second, and the D = 12 and D = 20 rings and the two direct-forcing rings, about 30-60 s each). Both run through
# tools/expectOutput.sh: exit status 0 (every test passed), and exactly 6 and 7 tests passed, respectively, so
# that a renamed suite, which the filter would miss, fails instead of passing empty.
pibm_add_test(ibmCurvedWallOffsetTests SOURCES curvedWallOffsetTest.cpp LABELS physics TIMEOUT 1200
              EXPECT --match "^\\[  PASSED  \\] 6 tests\\.$")
set_tests_properties(ibmCurvedWallOffsetTests PROPERTIES ENVIRONMENT "GTEST_FILTER=-*AtRe40*")
add_test(NAME ibmCurvedWallOffsetAtRe40Tests
         COMMAND ${PIBM_EXPECT} --match "^\\[  PASSED  \\] 7 tests\\.$" --
                 ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} ${MPIEXEC_NUMPROC_FLAG} 1
                 $<TARGET_FILE:ibmCurvedWallOffsetTests>
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(ibmCurvedWallOffsetAtRe40Tests PROPERTIES ENVIRONMENT "GTEST_FILTER=*AtRe40*"
                     TIMEOUT 1200 PROCESSORS 1 LABELS "physics;np1")

# obstacle.retraction: only for the analytic shapes, and a fraction of the diameter.
pibm_bad_stl(retractionOnStl "obstacle.retraction.*cylinders, spheres and impellers. blades only" obstacle.retraction=0.5)
add_test(NAME badInput_retractionTooLarge
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${fpo} ${CMAKE_CURRENT_BINARY_DIR}/bad_retraction
                 "obstacle.retraction.*quarter of the diameter" @${fpoScene} obstacle.retraction=3)
set_tests_properties(badInput_retractionTooLarge PROPERTIES TIMEOUT 60)
