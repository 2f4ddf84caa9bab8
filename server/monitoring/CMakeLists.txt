# server/monitoring: GET /metrics (Prometheus text) on its own listener.
target_sources(clicker_server_core PRIVATE
  metrics_listener.cpp
  prometheus_text.cpp
  server_metrics.cpp
)
