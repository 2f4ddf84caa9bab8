# learner/replay: readers and writers of the 2015 study logs, and the session replay.
target_sources(clicker_learner PRIVATE
  java_double.cpp
  belief_log.cpp
  episode_log.cpp
  feedback_counts.cpp
  session_replay.cpp
  text_lines.cpp)
