# `clicker export` as a process, on the unit tests' hand-built fixture.
target_sources(integration_tests PRIVATE
  export_command_test.cpp)
target_sources(integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/server/export/export_fixture.cpp)
target_include_directories(integration_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/unit/server/export)
