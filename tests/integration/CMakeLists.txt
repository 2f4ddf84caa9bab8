# Integration tests: a real `clicker serve` on 127.0.0.1 (ephemeral port), a
# real SQLite file, a Beast client. server_process.* is shared by every area.
add_library(clicker_test_support STATIC quick_study.cpp server_process.cpp)
target_link_libraries(clicker_test_support
  PUBLIC clicker::server_core GTest::gtest
  PRIVATE clicker::warnings)
target_compile_definitions(clicker_test_support PRIVATE CLICKER_BINARY="$<TARGET_FILE:clicker>"
  CLICKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(clicker_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

clicker_add_test(NAME integration_test
  SOURCES
    http_test.cpp
    replay_burlap_test.cpp
    websocket_test.cpp
  LIBS clicker_test_support SQLiteCpp
  LABELS integration)
add_dependencies(integration_test clicker)

# Each area may keep its own integration tests in a subfolder (link clicker_test_support).
foreach(area export flow operations participants practice session training researcher simulate studies)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
