clicker_add_test(NAME learner_replay_test
  SOURCES java_double_test.cpp log_readers_test.cpp session_replay_test.cpp
  LIBS clicker::learner)
