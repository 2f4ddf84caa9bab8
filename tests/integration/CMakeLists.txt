# Integration tests: real `clicker serve` processes on 127.0.0.1 (ephemeral
# ports), real SQLite files, a Beast client; one executable, each area's
# files from its folder. server_process.* is shared by every area.
add_library(clicker_test_support STATIC quick_study.cpp server_process.cpp study_walk.cpp)
target_link_libraries(clicker_test_support
  PUBLIC clicker::server_core GTest::gtest
  PRIVATE clicker::warnings)
target_compile_definitions(clicker_test_support PRIVATE CLICKER_BINARY="$<TARGET_FILE:clicker>"
                                                   CLICKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(clicker_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} PRIVATE ${PROJECT_SOURCE_DIR}/tests)

clicker_test_executable(NAME integration_tests SERVER COST 4 LIBS clicker_test_support SQLiteCpp LABELS integration)
add_dependencies(integration_tests clicker)
target_sources(integration_tests PRIVATE
  fit_trainers_test.cpp
  http_test.cpp
  replay_burlap_test.cpp
  websocket_test.cpp)

foreach(area export net operations participants practice researcher simulate studies training)
  add_subdirectory(${area})
endforeach()
