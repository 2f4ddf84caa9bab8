# `clicker export` as a process, on the unit tests' hand-built fixture.
clicker_add_test(NAME export_integration_test
  SOURCES
    export_command_test.cpp
    ${CMAKE_SOURCE_DIR}/tests/unit/server/export/export_fixture.cpp
  LIBS clicker_test_support SQLiteCpp
  LABELS integration)
target_include_directories(export_integration_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/server/export)
add_dependencies(export_integration_test clicker)
