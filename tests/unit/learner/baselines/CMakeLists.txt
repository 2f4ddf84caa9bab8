clicker_add_test(NAME learner_baselines_test
  SOURCES credit_test.cpp tamer_test.cpp coach_test.cpp
  LIBS clicker::learner)
