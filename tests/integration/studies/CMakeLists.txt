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

clicker_add_test(NAME studies_integration_test
  SOURCES simulate_need_for_speed_test.cpp ../simulate/simulate_test_support.cpp
  LIBS clicker_test_support SQLiteCpp
  LABELS integration)
add_dependencies(studies_integration_test clicker)
