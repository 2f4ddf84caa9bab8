# server/training: what a training block is (its format) and what it runs on
# (environments, shared plans, learners built from the block).
target_sources(clicker_server_core PRIVATE
  block_spec.cpp
  cleanup_agent.cpp
  plan_cache.cpp
)
