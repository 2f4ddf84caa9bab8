clicker_add_test(NAME learner_shaping_test
  SOURCES action_table_test.cpp q_shaping_test.cpp sokoban_session_test.cpp
  LIBS clicker::learner)
