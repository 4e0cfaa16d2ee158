# The water tunnel (showCases/waterTunnel, the paper's Case 2) at CI cost: 16 cells per L (3 mm; the paper's
# grid is 2 mm), to 0.6 L/U (0.06 s) after the release.
set(tunnel $<TARGET_FILE:waterTunnel>)
set(tunnelScene ${PROJECT_SOURCE_DIR}/showCases/waterTunnel/waterTunnel.xml)

# Only the scene's stages: LES on D3Q27, one forcing for pole and rag, the rag's weight (Fr > 0), contact
# of the rag with the pole, the solid update; no solid core.
# Each runs the dry run through tools/expectOutput.sh: exit status 0 and the stages printed; the absent
# stages are checked in a whole printed stage list (pibm_stage_list).
add_test(NAME stages_waterTunnel COMMAND ${PIBM_EXPECT} --match
  "1\\. collide-and-stream +D3Q27 Smagorinsky BGK[^\n]*\n +2\\. blow-up-watch[^\n]*strain[^\n]*\n +3\\. ibm-forcing[^\n]*direct forcing[^\n]*markers on pole, rag[^\n]*\n +4\\. gravity +weight drho G of rag[^\n]*\n +5\\. contact +1 structure, 1 rigid part[^\n]*\n +6\\. solid-update"
  -- ${tunnel} ${tunnelScene} numerics.resolution=16 --dry-run)
set_tests_properties(stages_waterTunnel PROPERTIES TIMEOUT 60)
pibm_stage_list(tunnelStages collide-and-stream blow-up-watch ibm-forcing gravity contact solid-update probes slices)
add_test(NAME stagesAbsent_waterTunnel COMMAND ${PIBM_EXPECT} --match "${tunnelStages}"
  --reject "[0-9]\\. (solid-core|far-field|rigid-motion) |Guo" -- ${tunnel} ${tunnelScene} numerics.resolution=16 --dry-run)
set_tests_properties(stagesAbsent_waterTunnel PROPERTIES TIMEOUT 60)
# No gravity stage at Fr = 0.
pibm_stage_list(tunnelStagesNoWeight collide-and-stream blow-up-watch ibm-forcing contact solid-update probes slices)
add_test(NAME stages_waterTunnelNoWeight COMMAND ${PIBM_EXPECT} --match "${tunnelStagesNoWeight}" --reject "[0-9]\\. gravity "
  -- ${tunnel} ${tunnelScene} numerics.resolution=16 flow.Fr=0 --dry-run)
set_tests_properties(stages_waterTunnelNoWeight PROPERTIES TIMEOUT 60)

# The coarse run, 0.3 s after the release (t = 2 + 2.8 L/U), at 16 cells per L (3 mm: the clamp, 7.7 mm behind
# the pole, must lie outside the contact distance of 2 dx, 8 mm at 4 mm): completes with the blow-up watch
# on, no rag point inside the pole or closer than half the contact distance, and the rag moved downstream (more
# than 1 mm: the stream carries it, the experiment's first second saw little travel, the paper's simulation
# more). Regression bands, +-20 % around today's values (no literature value applies to this grid and time):
# the centroid's travel 4.28 mm; the largest strain 0.203 (|T - T0| / T0: the light rag in the pole's wake); the
# pole's drag coefficient while the rag is clamped, 2.90 (a cylinder at Re 2e4 has about 1.0-1.2, Zdravkovich
# 1997; the pole is 3.3 cells across, where the diffuse wall widens it). Then the plots scripts/run.sh draws:
# displacements.png (the tracked points) and slices.png (the slice at the release).
set(dir ${CMAKE_CURRENT_BINARY_DIR}/coarse)
add_test(NAME validation_waterTunnelCoarse
         COMMAND bash -c "rm -rf '${dir}' && ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS_STRING} -n 2 '${tunnel}' '${tunnelScene}' numerics.resolution=16 numerics.endTime=4.8 output.dir='${dir}' && bash '${PROJECT_SOURCE_DIR}/tests/tools/checkSummary.sh' '${dir}/summary.json' penetrations 0 0 travel_final_mm 1 1000 travel_final_mm 3.42 5.13 max_strain 0.162 0.244 pole_drag_coefficient_clamped 2.32 3.48 && grep -q '\"status\": *\"completed\"' '${dir}/summary.json' && PIBM_PYTHON='${PIBM_PYTHON}' bash '${PROJECT_SOURCE_DIR}/scripts/plots/plot_run.sh' waterTunnel '${dir}' && test -s '${dir}/displacements.png' && test -s '${dir}/slices.png'")
set_tests_properties(validation_waterTunnelCoarse PROPERTIES PROCESSORS 2 TIMEOUT 400 LABELS "validation;np2;python")
