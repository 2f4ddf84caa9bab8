target_sources(learner_tests PRIVATE
  action_table_test.cpp
  q_shaping_test.cpp
  sokoban_session_test.cpp)
