# The scene runner (palabos-ibm/runner): composed scenes of several parts, whole-program tests on the
# composedScene showCase and its scene (two sheets below a rotating impeller in a closed box).
set(cs $<TARGET_FILE:composedScene>)
set(csScene ${PROJECT_SOURCE_DIR}/showCases/composedScene/composedScene.xml)
set(work ${CMAKE_CURRENT_BINARY_DIR})

# Only the stages of the scene's parts: the rotating part's motion, one forcing for all markers, the solid
# update; no gravity at Fr = 0, no solid core, no LES, no far field.
# Each runs the dry run through tools/expectOutput.sh: exit status 0 and the stages printed; the absent
# stages are checked in a whole printed stage list (pibm_stage_list), so that a program that printed nothing
# cannot pass.
add_test(NAME stages_composedScene COMMAND ${PIBM_EXPECT} --match
  "assembled stages \\(7\\):[^\n]*\n +1\\. collide-and-stream +D3Q19 Guo-forced BGK[^\n]*\n +2\\. blow-up-watch[^\n]*\n +3\\. rigid-motion +markers of rotor[^\n]*\n +4\\. ibm-forcing[^\n]*markers on rotor, rag1, rag2[^\n]*\n +5\\. solid-update[^\n]*2 structure[^\n]*\n +6\\. probes +rotor.csv, rag1.csv, rag2.csv, fluid.csv[^\n]*\n +7\\. fields"
  -- ${cs} ${csScene} --dry-run)
set_tests_properties(stages_composedScene PROPERTIES TIMEOUT 60)
pibm_stage_list(composedStages collide-and-stream blow-up-watch rigid-motion ibm-forcing solid-update probes fields)
add_test(NAME stagesAbsent_composedScene COMMAND ${PIBM_EXPECT} --match "${composedStages}"
  --reject "[0-9]\\. (gravity|solid-core|far-field|contact) |Smagorinsky" -- ${cs} ${csScene} --dry-run)
set_tests_properties(stagesAbsent_composedScene PROPERTIES TIMEOUT 60)
# At Fr > 0 the sheets weigh: a gravity stage appears, and nothing else changes.
add_test(NAME stages_composedSceneGravity COMMAND ${PIBM_EXPECT} --match
  "4\\. ibm-forcing[^\n]*\n +5\\. gravity +weight drho G of rag1, rag2[^\n]*\n +6\\. solid-update"
  -- ${cs} ${csScene} flow.Fr=1 --dry-run)
set_tests_properties(stages_composedSceneGravity PROPERTIES TIMEOUT 60)

# CHOLMOD's OpenMP threads are held to one per rank also when the environment does not say so: the program
# sets OMP_THREAD_LIMIT and starts itself again (core/LibraryThreads.h), and the solid stage reports it.
add_test(NAME libraryThreads_composedScene COMMAND env -u OMP_THREAD_LIMIT ${PIBM_EXPECT} --match
  "5\\. solid-update[^\n]*solver threads per rank: 1 " -- ${cs} ${csScene} --dry-run)
set_tests_properties(libraryThreads_composedScene PROPERTIES TIMEOUT 60)

# 1 and 2 ranks: every series identical (max relative difference 0); a restart bit-identical to the
# uninterrupted run, also when the second half runs on 2 ranks; the fluid-only spin-up continued with the
# sheets added.
add_test(NAME rankIndependence_composedScene
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ranks.sh ${cs} ${csScene} ${work}/ranks ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS}
                 -- numerics.endTime=1 output.fieldsEvery=0 output.fluidEvery=0.1)
set_tests_properties(rankIndependence_composedScene PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS "mpi;np2")
foreach(np 1 2)
  add_test(NAME restart_composedScene_np${np}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart.sh ${cs} ${csScene} ${work}/restart${np} ${np} 0.5 1
                   ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -- output.fieldsEvery=0 output.fluidEvery=0.1)
  set_tests_properties(restart_composedScene_np${np} PROPERTIES TIMEOUT 300 PROCESSORS ${np} LABELS "mpi")
endforeach()
add_test(NAME restart_spinUpWithStructuresAdded
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/spinUp.sh ${cs} ${CMAKE_CURRENT_SOURCE_DIR}/rotorOnly.xml ${csScene}
                 ${work}/spinUp ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -- output.fieldsEvery=0 output.fluidEvery=0.1)
set_tests_properties(restart_spinUpWithStructuresAdded PROPERTIES TIMEOUT 300)

# Every part at every field-output time in fields.xmf and its HDF5 files (shapes, the rotor's markers turned
# by its prescribed motion, forces against the series), and a restart onto 2 ranks that keeps appending.
add_test(NAME fieldsParts_composedScene
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fieldsParts.sh ${cs} ${csScene} $<TARGET_FILE:compareFields> ${PIBM_PYTHON}
                 ${work}/fieldsParts ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS})
set_tests_properties(fieldsParts_composedScene PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS "mpi;np2;python")
# A filament in a 2D flow: one Polyline through its points, its force per L of span as in its series.
add_test(NAME fieldsParts_flappingFilament
         COMMAND bash -c "rm -rf '${work}/fieldsFilament' && '$<TARGET_FILE:flappingFilament>' '${PROJECT_SOURCE_DIR}/showCases/flappingFilament/flappingFilament.xml' numerics.resolution=10 numerics.endTime=2 output.fieldsEvery=0.5 output.dir='${work}/fieldsFilament' >'${work}/fieldsFilament.log' 2>&1 && '${PIBM_PYTHON}' '${CMAKE_CURRENT_SOURCE_DIR}/fieldsParts.py' flappingFilament '${work}/fieldsFilament' 1")
set_tests_properties(fieldsParts_flappingFilament PROPERTIES TIMEOUT 120 LABELS "python")

# Bad input of composed scenes: a clear error naming the part and the key, exit 1, nothing written.
function(pibm_bad_scene name regex)
  add_test(NAME badInput_${name} COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${cs} ${work}/bad_${name} "${regex}" ${ARGN})
  set_tests_properties(badInput_${name} PROPERTIES TIMEOUT 60)
endfunction()
set(box "<flow><Re>20</Re></flow><domain><lower>-1 -1 -1</lower><upper>1 1 1</upper></domain><numerics><endTime>1</endTime></numerics>")
set(sheet "<length>0.4</length><width>0.4</width><massRatio>1</massRatio><tension>100</tension>")
pibm_bad_scene(partUnknownKind "rag1.kind = 'towel': unknown part kind for the part rag1.*one of cylinder, sphere"
               "<scene>${box}<rag1><kind>towel</kind></rag1></scene>")
pibm_bad_scene(partNamedTwice "rag1.*two top-level elements named rag1"
               "<scene>${box}<rag1><kind>sheet</kind>${sheet}</rag1><rag1><kind>sheet</kind>${sheet}</rag1></scene>")
pibm_bad_scene(partWithoutKind "rag1.tension.*rag1 is not a section of this scene, and a part needs a rag1.kind"
               "<scene>${box}<rag1><tension>1</tension></rag1></scene>")
pibm_bad_scene(partOutside "rag1.centre.*puts rag1 .with its kernel support. partly outside the domain"
               "<scene>${box}<rag1><kind>sheet</kind>${sheet}<centre>0.8 0 0</centre></rag1></scene>")
pibm_bad_scene(pointsTooSparse "rag1.pointsPerCell.*places the points of rag1 [0-9.]+ lattice spacings apart, more than watch.maxSpacing = 1"
               "<scene>${box}<rag1><kind>sheet</kind>${sheet}<centre>0 0 0</centre><pointsPerCell>0.5</pointsPerCell></rag1></scene>")
pibm_bad_scene(partInsideRigid "rag1.centre.*puts rag1 partly inside the rigid part pole"
               "<scene>${box}<pole><kind>sphere</kind><diameter>0.6</diameter></pole><rag1><kind>sheet</kind>${sheet}<centre>0 0 0</centre></rag1></scene>")
pibm_bad_scene(releaseBeforeInsert "rag1.releaseTime.*is before rag1.insertTime"
               "<scene>${box}<rag1><kind>sheet</kind>${sheet}<centre>0 0 0</centre><insertTime>0.5</insertTime><releaseTime>0.2</releaseTime></rag1></scene>")
pibm_bad_scene(partReservedName "fluid.kind.*|fields.kind.*taken by an output"
               "<scene>${box}<fields><kind>sheet</kind>${sheet}</fields></scene>")
pibm_bad_scene(rotatingBounceBack "pole.method.*bounceBack is for fixed parts"
               "<scene>${box}<pole><kind>sphere</kind><diameter>0.4</diameter><method>bounceBack</method><motion>rotating</motion><omega>1</omega></pole></scene>")
pibm_bad_scene(rotatingWithoutRate "pole.omega.*missing: a rotating part needs its rate"
               "<scene>${box}<pole><kind>sphere</kind><diameter>0.4</diameter><motion>rotating</motion></pole></scene>")
pibm_bad_scene(overrideOfUnknownPart "rag9.tension.*rag9 is not a section of this scene" "@${csScene}" rag9.tension=3)
pibm_bad_scene(overrideTypoInPart "rag1.tensoin.*did you mean rag1.tension" "@${csScene}" rag1.tensoin=3)

# --help lists every key with its description, and the part kinds with theirs; docs/scene-keys.md is the
# same schema as Markdown (scripts/scene-keys.sh regenerates it; this test fails when it is out of date).
add_test(NAME help_listsPartKeys COMMAND ${PIBM_EXPECT} --match
  "kind pitchedImpeller \\(rigid\\)[^\n]*\n(  [^\n]*\n)*  <name>\\.pitch  \\(a real number in \\[-90, 90\\]; default 45\\)"
  -- ${cs} --help)
set_tests_properties(help_listsPartKeys PROPERTIES TIMEOUT 60)
add_test(NAME sceneKeysDocCurrent
         COMMAND bash -c "set -o pipefail; '${cs}' --keys-markdown | diff - '${PROJECT_SOURCE_DIR}/docs/scene-keys.md'")
set_tests_properties(sceneKeysDocCurrent PROPERTIES TIMEOUT 60)

# A structure's schedule: its pinned edge let go at releaseTime (release.xml, no fluid); the checkpoint of a
# released structure restores it released.
add_test(NAME release_pinnedSheet
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/release.sh ${cs} ${CMAKE_CURRENT_SOURCE_DIR}/release.xml ${work}/release)
set_tests_properties(release_pinnedSheet PROPERTIES TIMEOUT 120)
add_test(NAME restart_acrossRelease
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart.sh ${cs} ${CMAKE_CURRENT_SOURCE_DIR}/release.xml ${work}/restartRelease 1 0.75 1
                 ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} --)
set_tests_properties(restart_acrossRelease PROPERTIES TIMEOUT 120)

# Contact (runner/SceneContact.h): a stage between the forcing and the solid update, only with
# contact.enabled and parts that can touch; its bad input refused before anything is written.
set(ros $<TARGET_FILE:ragOnShaft>)
set(rosScene ${PROJECT_SOURCE_DIR}/showCases/ragOnShaft/ragOnShaft.xml)
add_test(NAME stages_contactComposedScene COMMAND ${PIBM_EXPECT} --match
  "4\\. ibm-forcing[^\n]*\n +5\\. contact +2 structures, 1 rigid part, d_c 2 dx, mu 0, walls \\(face xMin, face xMax, face yMin, face yMax, face zMin, face zMax\\), self-contact[^\n]*\n +6\\. solid-update[^\n]*\n +7\\. probes [^\n]*contact\\.csv"
  -- ${cs} ${csScene} contact.enabled=true --dry-run)
set_tests_properties(stages_contactComposedScene PROPERTIES TIMEOUT 60)
add_test(NAME stages_contactRagOnShaft COMMAND ${PIBM_EXPECT} --match
  "3\\. ibm-forcing[^\n]*\n +4\\. contact +1 structure, 1 rigid part, d_c 2 dx, mu 0\\.3, self-contact[^\n]*\n +5\\. solid-update"
  -- ${ros} ${rosScene} --dry-run)
set_tests_properties(stages_contactRagOnShaft PROPERTIES TIMEOUT 60)
# A lone sheet with self-contact still needs the stage; without it, nothing can touch: no stage. Nor with
# contact off, or a zero contact distance.
add_test(NAME stages_contactSelfOnly COMMAND ${PIBM_EXPECT} --match
  "[0-9]\\. contact +1 structure, 0 rigid parts, d_c 2 dx, mu 0\\.3, self-contact"
  -- ${ros} ${rosScene} shaft.contact=false --dry-run)
set_tests_properties(stages_contactSelfOnly PROPERTIES TIMEOUT 60)
# The whole list without contact: no contact stage and no contact series.
pibm_stage_list(ragOnShaftStages collide-and-stream blow-up-watch ibm-forcing solid-update
                "probes +shaft\\.csv, rag\\.csv, fluid\\.csv, wrap\\.csv" fields)
foreach(case IN ITEMS "nothingToTouch;shaft.contact=false;contact.selfContact=false" "disabled;contact.enabled=false"
                      "zeroDistance;contact.distance=0" "ragOptedOut;rag.contact=false")
  list(POP_FRONT case label)
  add_test(NAME stagesAbsent_contact_${label} COMMAND ${PIBM_EXPECT} --match "${ragOnShaftStages}"
           --reject "[0-9]\\. contact |contact\\.csv" -- ${ros} ${rosScene} ${case} --dry-run)
  set_tests_properties(stagesAbsent_contact_${label} PROPERTIES TIMEOUT 60)
endforeach()
function(pibm_bad_contact name regex)
  add_test(NAME badInput_contact_${name}
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/tools/badInput.sh ${ros} ${work}/badContact_${name} "${regex}" @${rosScene} ${ARGN})
  set_tests_properties(badInput_contact_${name} PROPERTIES TIMEOUT 60)
endfunction()
pibm_bad_contact(negativeDistance "contact.distance = '-1': too small .allowed: a real number >= 0" contact.distance=-1)
pibm_bad_contact(distanceAboveShaft "contact.distance = '6': is 6 lattice spacings, more than the smallest part in contact, the rigid part shaft .5 lattice spacings." contact.distance=6)
pibm_bad_contact(distanceAboveRag "contact.distance = '12': is 12 lattice spacings, more than the smallest part in contact, the structure rag .10 lattice spacings." contact.distance=12 shaft.contact=false)
pibm_bad_contact(distanceBelowSpacing "contact.distance = '0.2': is 0.2 lattice spacings, less than half the spacing of the points of rag" contact.distance=0.2)
pibm_bad_contact(negativeFriction "contact.friction = '-0.1': too small .allowed: a real number >= 0" contact.friction=-0.1)

# ragOnShaft on a coarser grid (16 cells per L: the shaft 4 dx; 1400 steps, about 35 s on 2 idle cores):
# the rag reaches the shaft at t = 2.3 and wraps. Contact must hold it off the shaft: no point ever inside
# it or closer than d_c / 2 = 1 dx (min_gap >= 1), no self-crossing. Regression bands around the values
# measured on 2 ranks (min_gap 1.947, shaft drag 0.4298 without the rag and 0.8695 with it, in rho U^2 L^2,
# of which the contact reaction 0.1156; wrapped fraction 0.849 at the end, 0.846 settled): +-3 % on the drag
# without the rag (a fixed cylinder), +-5 % with it, +-10 % on the contact reaction (which must push the shaft
# downstream: it is in the shaft's load), +-0.05 on the wrapped fraction.
set(rosCi numerics.resolution=16 rag.insertTime=2 rag.centre=-0.45,0,0 output.fieldsEvery=0 numerics.settledFrom=0.7)
list(JOIN rosCi " " rosCiString)
set(dir ${work}/ragOnShaft)
add_test(NAME validation_ragOnShaft
         COMMAND bash -c "rm -rf '${dir}' && ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS_STRING} -n 2 '${ros}' '${rosScene}' ${rosCiString} numerics.endTime=7 output.dir='${dir}' && bash '${PROJECT_SOURCE_DIR}/tests/tools/checkSummary.sh' '${dir}/summary.json' penetrations 0 0 self_crossings 0 0 min_gap 1.0 1e9 min_gap 1.90 2.0 shaft_drag_without_rag 0.417 0.443 shaft_drag_with_rag 0.826 0.913 shaft_contact_force_with_rag 0.104 0.127 wrapped_fraction 0.80 0.90 wrapped_fraction_settled_mean 0.80 0.90")
set_tests_properties(validation_ragOnShaft PROPERTIES PROCESSORS 2 TIMEOUT 600 LABELS "validation;contact;np2")
# With the rag on the shaft (t = 2.3 to 3): 1 and 2 ranks identical series; a restart at t = 2.6 on 2 ranks
# bit-identical to the uninterrupted run (contact.csv, the shaft's load with the contact reaction, the rag).
add_test(NAME rankIndependence_ragOnShaft
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/ranks.sh ${ros} ${rosScene} ${work}/ranksRag ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS}
                 -- ${rosCi} numerics.endTime=3)
set_tests_properties(rankIndependence_ragOnShaft PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS "mpi;contact;np2")
add_test(NAME restart_ragOnShaft_np2
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/restart.sh ${ros} ${rosScene} ${work}/restartRag 2 2.6 3
                 ${PIBM_MPIEXEC} ${PIBM_MPIEXEC_FLAGS} -- ${rosCi})
set_tests_properties(restart_ragOnShaft_np2 PROPERTIES TIMEOUT 300 PROCESSORS 2 LABELS "mpi;contact")

# The rigid parts' signed distances for contact describe the surfaces their markers sample.
pibm_add_test(contactShapesTest SOURCES contactShapesTest.cpp LABELS unit contact)
pibm_add_test(contactWallsTest SOURCES contactWallsTest.cpp LABELS unit contact)

# A rotating impeller catches a rag (composedScene at 12 cells per L, rag2 moved into the blades' sweep, 45
# degrees ahead of a blade): the contact reaction opposes the rotation (measured: torque_z from -4e-4 to
# -0.122 rho U^2 L^3 over the 27 samples in contact), and the rag stays 2 dx off the blade (min_gap 1.996 dx).
add_test(NAME contact_rotorPushesRag
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/contactTorque.sh ${cs} ${csScene} ${work}/rotorPushesRag
                 contact.enabled=true rag1.contact=false rotor.omega=2 rotor.rampTime=0.1 numerics.resolution=12
                 numerics.endTime=0.8 output.fieldsEvery=0 output.probeEvery=0.02 rag2.insertTime=0 rag2.length=0.2
                 rag2.width=0.25 rag2.centre=0.2475,0.2475,0.3 rag2.e1=0.7071,0.7071,0 rag2.e2=0,0,1)
set_tests_properties(contact_rotorPushesRag PROPERTIES TIMEOUT 120 LABELS contact)
