# Live training over the wire: a scripted trainer against a real clicker
# serve with the small study in study/ (drop and reconnect, kill -9 and restart).
clicker_add_test(NAME training_integration_test
  SOURCES
    domains_over_the_wire_test.cpp
    live_training_test.cpp
  LIBS clicker_test_support SQLiteCpp
  LABELS integration)
add_dependencies(training_integration_test clicker)
