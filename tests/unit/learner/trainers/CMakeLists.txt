clicker_add_test(NAME learner_trainers_test
  SOURCES trainers_test.cpp population_test.cpp
  LIBS clicker::learner)
