target_sources(learner_tests PRIVATE
  trainers_test.cpp)
