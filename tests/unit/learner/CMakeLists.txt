clicker_add_test(NAME learner_core_test
  SOURCES core/feedback_model_test.cpp
  LIBS clicker::learner)

# learner/ must stay pure: no networking, database, logging framework or server code.
add_test(NAME learner_dependency_rule
  COMMAND ${CMAKE_COMMAND} -DLEARNER_DIR=${PROJECT_SOURCE_DIR}/learner
          -P ${PROJECT_SOURCE_DIR}/cmake/CheckLearnerPurity.cmake)
set_tests_properties(learner_dependency_rule PROPERTIES LABELS unit)

# Each learner area keeps its tests in its own folder.
foreach(area cleanup planning sabl speed burlap2015 replay language
             chase sokoban bandit shaping baselines trainers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
