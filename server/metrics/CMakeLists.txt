# server/metrics: the papers' metrics as pure functions of recorded steps.
target_sources(clicker_server_core PRIVATE
  block_metrics.cpp
  map_task.cpp
  strategy_estimate.cpp
)
