clicker_add_test(NAME learner_sabl_test
  SOURCES goal_sabl_test.cpp logged_beliefs_test.cpp
  LIBS clicker::learner)
