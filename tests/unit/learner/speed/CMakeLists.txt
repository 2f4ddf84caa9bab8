target_sources(learner_tests PRIVATE
  speed_test.cpp)
