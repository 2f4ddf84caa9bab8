target_sources(learner_tests PRIVATE
  feedback_model_test.cpp)
