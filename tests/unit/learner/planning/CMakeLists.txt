clicker_add_test(NAME learner_planning_test
  SOURCES exact_planner_test.cpp value_iteration_test.cpp
  LIBS clicker::learner)
