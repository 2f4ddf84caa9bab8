clicker_add_test(NAME learner_bandit_test
  SOURCES contextual_sabl_test.cpp isabl_test.cpp numeric_baseline_test.cpp
  LIBS clicker::learner)
