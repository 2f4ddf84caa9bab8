# clicker simulate end to end: simulated participants of the chase and
# Sokoban studies in virtual time, into a real SQLite file that `clicker
# export` reads completely (need-for-speed's is in ../studies), and
# --connect: simulated participants in real time against a real
# `clicker serve` over HTTP and WebSockets.
target_sources(integration_tests PRIVATE
  connect_test.cpp
  simulate_action_assignment_test.cpp
  simulate_learning_from_nothing_test.cpp
  simulate_test_support.cpp)
