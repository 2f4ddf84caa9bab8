target_sources(learner_tests PRIVATE
  population_test.cpp
  trainers_test.cpp)
