target_sources(learner_tests PRIVATE
  coach_test.cpp
  credit_test.cpp
  tamer_test.cpp)
