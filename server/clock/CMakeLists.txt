# server/clock: the wall clock, the one place that reads it.
target_sources(clicker_server_core PRIVATE
  wall_clock.cpp
)
