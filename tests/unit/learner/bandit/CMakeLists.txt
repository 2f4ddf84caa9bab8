target_sources(learner_tests PRIVATE
  contextual_sabl_test.cpp
  isabl_test.cpp
  numeric_baseline_test.cpp)
