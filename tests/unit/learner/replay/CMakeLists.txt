target_sources(learner_tests PRIVATE
  java_double_test.cpp
  log_readers_test.cpp
  session_replay_test.cpp)
