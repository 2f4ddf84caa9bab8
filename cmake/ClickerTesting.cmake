# clicker_test_executable(NAME name [SERVER] [COST seconds] LIBS lib ... LABELS label ...)
# One GoogleTest executable per part of the tree: learner_tests (learner
# units), server_tests (server units), integration_tests (real processes),
# fault_tests (the fault-and-abuse suite).
# Each test folder adds its files with target_sources(<name> PRIVATE ...);
# gtest_discover_tests makes every TEST its own CTest case. Four links
# instead of one per folder, and one precompiled header each, keep the
# build short (docs/ARCHITECTURE.md, "Build and test time").
include(GoogleTest)
function(clicker_test_executable)
  cmake_parse_arguments(T "SERVER" "NAME;COST" "LIBS;LABELS" ${ARGN})
  if(NOT T_COST)
    set(T_COST 0)
  endif()
  add_executable(${T_NAME})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main clicker::warnings)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${T_NAME} PRIVATE
    CLICKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CLICKER_FIXTURES_DIR="${CLICKER_FIXTURES_DIR}"
    CLICKER_SHARED_FIXTURES_DIR="${CLICKER_SHARED_FIXTURES_DIR}"
    CLICKER_BINARY="$<TARGET_FILE:clicker>")
  # The server test executables share one precompiled header (the first
  # one's): the same headers, definitions and flags, built once per build
  # tree instead of once per executable (about 20 s each).
  get_property(server_pch GLOBAL PROPERTY CLICKER_SERVER_TEST_PCH)
  if(T_SERVER AND server_pch)
    target_precompile_headers(${T_NAME} REUSE_FROM ${server_pch})
  else()
    target_precompile_headers(${T_NAME} PRIVATE
      <gtest/gtest.h> <nlohmann/json.hpp> <Eigen/Dense>
      <algorithm> <filesystem> <functional> <map> <memory> <optional> <string> <vector>)
    if(T_SERVER)
      # Server tests include Beast/Asio, spdlog and SQLiteCpp in most files:
      # parsed once here, not once per file (each parse took 10-20 s).
      target_precompile_headers(${T_NAME} PRIVATE
        <boost/asio.hpp> <boost/beast/core.hpp> <boost/beast/http.hpp> <boost/beast/websocket.hpp>
        <spdlog/spdlog.h> <SQLiteCpp/Database.h> <SQLiteCpp/Statement.h> <chrono> <mutex> <string_view>)
      set_property(GLOBAL PROPERTY CLICKER_SERVER_TEST_PCH ${T_NAME})
    endif()
  endif()
  # COST: a clean clone has no CTest timings yet, and CTest then starts tests
  # in the order they were added; the slow suites (real processes, real
  # time) go first so that the quick units fill the cores at the end.
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${T_LABELS}" COST ${T_COST} DISCOVERY_TIMEOUT 120)
endfunction()

# clicker_add_benchmark(NAME name SOURCES a.cpp ... LIBS lib ...)
function(clicker_add_benchmark)
  if(NOT CLICKER_BUILD_BENCHMARKS)
    return()
  endif()
  cmake_parse_arguments(B "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${B_NAME} ${B_SOURCES})
  target_link_libraries(${B_NAME} PRIVATE ${B_LIBS} benchmark::benchmark_main clicker::warnings)
  target_compile_definitions(${B_NAME} PRIVATE
    CLICKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CLICKER_FIXTURES_DIR="${CLICKER_FIXTURES_DIR}")
endfunction()
