# TCP_NODELAY: kept-alive requests and a step right after a ping arrive without Nagle's stall.
target_sources(integration_tests PRIVATE
  no_delay_test.cpp)
