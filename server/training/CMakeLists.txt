# server/training: what a training block is (its format) and what it runs on
# (environments, shared plans, and the agents built from the block: one per
# domain behind the Agent interface the session drives).
target_sources(clicker_server_core PRIVATE
  agent.cpp
  block_spec.cpp
  chase_agent.cpp
  cleanup_agent.cpp
  make_agent.cpp
  plan_cache.cpp
  sokoban_agent.cpp
  state_json.cpp
)
