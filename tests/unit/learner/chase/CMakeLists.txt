target_sources(learner_tests PRIVATE
  chase_task_test.cpp)
