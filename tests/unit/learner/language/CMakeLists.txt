clicker_add_test(NAME learner_language_test
  SOURCES tokenizer_test.cpp ibm2_test.cpp task_model_test.cpp language_model_test.cpp fixture_priors_test.cpp
  LIBS clicker::learner)
