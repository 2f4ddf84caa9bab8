# The shipped studies: each passes `clicker check`, and simulated
# participants run need-for-speed end to end (virtual time) into a database
# that `clicker export` reads completely.
foreach(study
    need-for-speed
    need-for-speed-constant-speeds
    need-for-speed-adaptive-models
    learning-from-nothing
    learning-from-nothing-dog-vs-robot
    learning-from-nothing-four-sprites
    action-assignment)
  add_test(NAME study_check_${study} COMMAND clicker check ${PROJECT_SOURCE_DIR}/studies/${study})
  set_tests_properties(study_check_${study} PROPERTIES LABELS integration)
endforeach()

target_sources(integration_tests PRIVATE
  simulate_need_for_speed_test.cpp)
