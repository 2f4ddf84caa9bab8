target_sources(learner_tests PRIVATE
  environment_plans_test.cpp
  exact_planner_test.cpp
  value_iteration_test.cpp)
