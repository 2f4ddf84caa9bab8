# Live training over the wire: a scripted trainer against a real clicker
# serve with the small study in study/ (drop and reconnect, kill -9 and restart).
target_sources(integration_tests PRIVATE
  domains_over_the_wire_test.cpp
  live_training_test.cpp)
