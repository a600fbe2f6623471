set(TEST_LIBRARIES spatula_core)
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

# Every scene shipped in parameters/ is valid and runs.
add_test(NAME spatula/shipped_scenes
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/shipped_scenes.sh $<TARGET_FILE:spatula> ${CMAKE_SOURCE_DIR})

# Without timings from an earlier run (a clean clone), ctest -j2 would start
# the longest tests last; these are their measured seconds.
set_tests_properties(tests/hard_peeling.release PROPERTIES COST 180)
set_tests_properties(tests/hard_material.release PROPERTIES COST 355)
set_tests_properties(tests/hard_friction.release PROPERTIES COST 190)
set_tests_properties(tests/loading_types.release PROPERTIES COST 42)
set_tests_properties(spatula/study_pipeline PROPERTIES COST 110)
set_tests_properties(spatula/path_following PROPERTIES COST 160)
set_tests_properties(tests/penalty.release PROPERTIES COST 82)
set_tests_properties(tests/direct_solvers.release PROPERTIES COST 174)
set_tests_properties(tests/adaptive_refinement.release PROPERTIES COST 74)
set_tests_properties(spatula/resume PROPERTIES COST 57)
set_tests_properties(spatula/fuzz PROPERTIES COST 117)

# ctest -j2 runs two tests at once; OpenBLAS threads would then fight over
# the two cores (one factorisation 7 x slower, doc/performance.md).
get_property(spatula_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${spatula_tests} PROPERTIES ENVIRONMENT "OPENBLAS_NUM_THREADS=1")
