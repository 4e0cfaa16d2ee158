# The stirred tank (showCases/stirredTank, the paper's Case 3) at CI cost: 24 cells per impeller diameter
# (the paper's grid is 72), 2.05 revolutions from rest, one rag entering after 1 revolution (rag2 enters
# after the end: left out).
set(tank $<TARGET_FILE:stirredTank>)
set(tankScene ${PROJECT_SOURCE_DIR}/showCases/stirredTank/stirredTank.xml)
set(tankCi numerics.resolution=24 numerics.endTime=0.82 numerics.settledFrom=0.45 rags.insertTime=0.4
    rag2.insertTime=100)

# Only the scene's stages: LES on D3Q27 in the curved-wall vessel with a free-slip lid, the impeller's
# motion, one forcing for impeller and rag, the rag's solid update; no gravity (Fr = 0), no solid core.
# Each runs the dry run through tools/expectOutput.sh: exit status 0 and the stages printed; the absent
# stages are checked in a whole printed stage list (pibm_stage_list).
add_test(NAME stages_stirredTank COMMAND ${PIBM_EXPECT} --match
  "rag2 enters at t = 100[^\n]*left out[^\n]*\n.*assembled stages \\(8\\):[^\n]*\n +1\\. collide-and-stream +D3Q27 Smagorinsky BGK \\(c_s = 0\\.14\\)[^\n]*vessel R [0-9.]+[^\n]*curved wall, bottom noSlip, lid freeSlip[^\n]*\n +2\\. blow-up-watch[^\n]*strain[^\n]*\n +3\\. rigid-motion +markers of impeller[^\n]*\n +4\\. ibm-forcing[^\n]*direct forcing[^\n]*markers on impeller, rag1[^\n]*\n +5\\. contact +1 structure, 1 rigid part, d_c 2 dx, mu 0, walls \\(vessel wall, bottom and lid\\), self-contact[^\n]*\n +6\\. solid-update[^\n]*1 structure"
  -- ${tank} ${tankScene} ${tankCi} --dry-run)
set_tests_properties(stages_stirredTank PROPERTIES TIMEOUT 60)
pibm_stage_list(tankStages collide-and-stream blow-up-watch rigid-motion ibm-forcing contact solid-update probes slices)
add_test(NAME stagesAbsent_stirredTank COMMAND ${PIBM_EXPECT} --match "${tankStages}"
  --reject "[0-9]\\. (gravity|solid-core|far-field) |Guo" -- ${tank} ${tankScene} ${tankCi} --dry-run)
set_tests_properties(stagesAbsent_stirredTank PROPERTIES TIMEOUT 60)
# A run that ends before the rags enter has no rag stage at all: both rags left out, the forcing on the impeller
# alone, no solid update.
pibm_stage_list(tankStagesSpinUp collide-and-stream blow-up-watch rigid-motion
                "ibm-forcing [^\n]* markers on impeller" "probes +impeller\\.csv, fluid\\.csv, tank\\.csv" slices)
add_test(NAME stages_stirredTankSpinUp COMMAND ${PIBM_EXPECT}
  --match "rag1 enters at t = 5[^\n]*left out of this run\nrag2 enters at t = 5[^\n]*left out of this run"
  --match "${tankStagesSpinUp}" --reject "solid-update|contact|rag1,"
  -- ${tank} ${tankScene} numerics.resolution=24 numerics.endTime=0.5 --dry-run)
set_tests_properties(stages_stirredTankSpinUp PROPERTIES TIMEOUT 60)
# Baffles: 4 standard ones of width T / 10 in the stage list.
add_test(NAME stages_stirredTankBaffles COMMAND ${PIBM_EXPECT} --match "lid freeSlip, 4 baffles 5\\.66"
  -- ${tank} ${tankScene} numerics.resolution=24 domain.baffles=4 --dry-run)
set_tests_properties(stages_stirredTankBaffles PROPERTIES TIMEOUT 60)

# impeller.retraction draws the blades' outline in; more than a quarter of the blade's width (4.8 cells at 24
# cells per D) is refused.
add_test(NAME badInput_stirredTankRetraction
         COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${tank} ${CMAKE_CURRENT_BINARY_DIR}/bad_retraction
                 "impeller.retraction.*quarter of the blade's width" @${tankScene} numerics.resolution=24
                 impeller.retraction=1.5)
set_tests_properties(badInput_stirredTankRetraction PROPERTIES TIMEOUT 60)

# The coarse run: stable to the end with the strain watch on, the rag inside the tank, and the power number.
# Np band: this is the start-up (revolution 2 of a tank at rest, where the torque also accelerates the
# fluid), on a grid where the blade is 4.8 cells wide and one marker sheet thick, so no literature value
# applies directly; the settled literature values for this turbine are 0.5-0.65 unbaffled (Kamei-Hiraoka
# correlation at D/T = 0.42, as used by Furukawa et al. 2012) and 1.1-1.7 with 4 baffles (Chapple et al.
# 2002). The band [0.5, 5] only excludes a broken torque (sign, units, a factor 2 pi); the regression band
# is +-10 % around the measured 3.1 (docs/validation.md, the stirred tank). Fl: the downward pumping must have started
# (Fl > 0.02; the settled baffled value is 0.75-0.8), regression band +-10 % around the measured 0.163.
set(dir ${CMAKE_CURRENT_BINARY_DIR}/coarse)
string(REPLACE ";" " " tankCiWords "${tankCi}")
add_test(NAME validation_stirredTankCoarse
         COMMAND bash -c "rm -rf '${dir}' && ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS_STRING} -n 2 '${tank}' '${tankScene}' ${tankCiWords} output.dir='${dir}' && bash '${PROJECT_SOURCE_DIR}/tests/tools/checkSummary.sh' '${dir}/summary.json' power_number 0.5 5 power_number 2.8 3.4 flow_number 0.02 1 flow_number 0.147 0.180 revolutions 2.0 2.1 max_strain 0 0.1 height_above_bottom 0.01 0.33 && grep -q '\"status\": *\"completed\"' '${dir}/summary.json'")
set_tests_properties(validation_stirredTankCoarse PROPERTIES PROCESSORS 2 TIMEOUT 400 LABELS "validation;np2")

# The spin-up once, the material runs from its checkpoint: the showCase's rags.insertTime may move after the
# checkpoint's time on a restart, and the continued run is the run from the start (spinUpRags.sh).
add_test(NAME restart_stirredTankSpinUp
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spinUpRags.sh ${tank} ${tankScene} ${CMAKE_CURRENT_BINARY_DIR}/spinUp
                 ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -- numerics.resolution=24 rag2.insertTime=100
                 output.probeEvery=0.003 output.fluidEvery=0.03)
set_tests_properties(restart_stirredTankSpinUp PROPERTIES PROCESSORS 2 TIMEOUT 300 LABELS "mpi;np2")
