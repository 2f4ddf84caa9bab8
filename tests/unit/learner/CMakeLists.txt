# The learner's unit tests: one executable, each area's files from its folder.
clicker_test_executable(NAME learner_tests LIBS clicker::learner LABELS unit)

# learner/ must stay pure and server/ keeps its layers (cmake/CheckLayers.cmake).
add_test(NAME layering_rule
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayers.cmake)
set_tests_properties(layering_rule PROPERTIES LABELS unit)

foreach(area bandit baselines burlap2015 chase cleanup core language planning replay sabl shaping sokoban speed trainers)
  add_subdirectory(${area})
endforeach()
