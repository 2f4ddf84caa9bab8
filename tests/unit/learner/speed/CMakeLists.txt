clicker_add_test(NAME learner_speed_test
  SOURCES speed_test.cpp
  LIBS clicker::learner)
