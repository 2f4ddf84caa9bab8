# learner/cleanup: the Cleanup world (BURLAP Sokoban2 as the 2015 study ran it).
target_sources(clicker_learner PRIVATE
  cleanup_world.cpp
  goal_task.cpp
  layout_json.cpp
  state_space.cpp
  ascii_map.cpp)
target_link_libraries(clicker_learner PRIVATE nlohmann_json::nlohmann_json)
