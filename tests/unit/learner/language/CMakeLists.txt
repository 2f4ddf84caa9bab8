target_sources(learner_tests PRIVATE
  fixture_priors_test.cpp
  ibm2_test.cpp
  language_model_test.cpp
  task_model_test.cpp
  tokenizer_test.cpp)
