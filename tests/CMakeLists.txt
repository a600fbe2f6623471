set(TEST_LIBRARIES spatula_core)
# A guard against a hang, not a measure of speed: on a busier machine the
# longest tests took 1.9 times as long as here, past deal.II's 600 s.
set(TEST_TIME_LIMIT 1500)
set(TEST_TARGET spatula)
deal_ii_pickup_tests()

# The command line itself: bad input must give one clear message and exit 2.
add_test(NAME spatula/bad_input
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input.sh $<TARGET_FILE:spatula>
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

# The study's sweep runner and report generator on a small sweep.
add_test(NAME spatula/study_pipeline
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/study_pipeline.sh ${CMAKE_SOURCE_DIR})

# SIGINT stops a run cleanly after its current step.
add_test(NAME spatula/interrupt
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/interrupt.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# A failed run says where and why.
add_test(NAME spatula/failure_report
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/failure_report.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# Killed or stopped runs resume from their checkpoint as if never stopped.
add_test(NAME spatula/resume
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/resume.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# Seeded random mutations of a valid scene: a clean error or a valid run, never a crash.
add_test(NAME spatula/fuzz
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/fuzz.py $<TARGET_FILE:spatula> --cases 200)

# Arc-length path following through the snap-off, against displacement control.
add_test(NAME spatula/path_following
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/path_following.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# Type III at 60 degrees on the accurate mesh: re-attached after the first
# limit point, d at the later snap-off.
add_test(NAME spatula/reattachment
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/reattachment.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# Write failures, damaged checkpoints, early signals, busy directories.
add_test(NAME spatula/faults
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/faults.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# The VTU/PVD files in real ParaView (pvbatch), and scripts/paraview_view.py;
# skipped where ParaView is not installed.
add_test(NAME spatula/paraview
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/paraview.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})
set_tests_properties(spatula/paraview PROPERTIES SKIP_RETURN_CODE 77)

# Every selection's documented values are the ones it accepts.
add_test(NAME spatula/documented_values
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/documented_values.py $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# Every scene shipped in parameters/ is valid and runs.
add_test(NAME spatula/shipped_scenes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_scenes.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# Without timings from an earlier run (a clean clone), ctest -j2 would start
# the longest tests last; these are their measured seconds.
set_tests_properties(tests/hard_peeling.release PROPERTIES COST 236)
set_tests_properties(tests/hard_material.release PROPERTIES COST 398)
set_tests_properties(tests/hard_friction.release PROPERTIES COST 235)
set_tests_properties(tests/loading_types.release PROPERTIES COST 100)
set_tests_properties(spatula/study_pipeline PROPERTIES COST 131)
set_tests_properties(spatula/path_following PROPERTIES COST 58)
set_tests_properties(tests/penalty.release PROPERTIES COST 138)
set_tests_properties(tests/direct_solvers.release PROPERTIES COST 181)
set_tests_properties(tests/adaptive_refinement.release PROPERTIES COST 86)
set_tests_properties(spatula/resume PROPERTIES COST 78)
set_tests_properties(spatula/fuzz PROPERTIES COST 77)
set_tests_properties(tests/snap_off.release PROPERTIES COST 130)
set_tests_properties(tests/continuation.release PROPERTIES COST 71)
set_tests_properties(tests/hard_geometry.release PROPERTIES COST 81)

# ctest -j2 runs two tests at once; OpenBLAS threads would then fight over
# the two cores (one factorisation 7 x slower, doc/performance.md).
# The test programs also assemble on one thread: two tests at once already
# fill both cores, and on the coarse test meshes a second thread saves a
# tenth at best. (The scripts' runs set --threads themselves.)
get_property(spatula_tests DIRECTORY PROPERTY TESTS)
set(program_tests ${spatula_tests})
list(FILTER program_tests INCLUDE REGEX "^tests/")
set(script_tests ${spatula_tests})
list(FILTER script_tests EXCLUDE REGEX "^tests/")
set_tests_properties(${script_tests} PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
set_tests_properties(${program_tests} PROPERTIES
  ENVIRONMENT "OPENBLAS_NUM_THREADS=1;DEAL_II_NUM_THREADS=1")

# `ctest -L quick`: the laws, the tangent, the command line and the faults,
# about 2.5 minutes on one core once the test programs are built (the
# seconds each took in ctest -j2 on the 2-core machine: 0.3-42 s).
set_tests_properties(
  tests/neo_hookean.release tests/adhesion_law.release tests/friction_law.release
  tests/energy_ledger.release tests/jacobian.release tests/initial_state.release
  tests/short_run.release tests/kendall.release
  spatula/bad_input spatula/faults spatula/failure_report spatula/interrupt
  spatula/shipped_scenes spatula/documented_values
  PROPERTIES LABELS quick)
