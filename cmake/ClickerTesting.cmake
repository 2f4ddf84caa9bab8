# clicker_add_test(NAME name SOURCES a.cpp ... LIBS lib ... [LABELS l ...])
# One GoogleTest executable; gtest_discover_tests makes every TEST a CTest case.
include(GoogleTest)
function(clicker_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest_main clicker::warnings)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${T_NAME} PRIVATE
    CLICKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    CLICKER_FIXTURES_DIR="${CLICKER_FIXTURES_DIR}"
    CLICKER_SHARED_FIXTURES_DIR="${CLICKER_SHARED_FIXTURES_DIR}"
    CLICKER_BINARY="$<TARGET_FILE:clicker>")
  set(labels unit)
  if(T_LABELS)
    set(labels ${T_LABELS})
  endif()
  gtest_discover_tests(${T_NAME} PROPERTIES LABELS "${labels}" DISCOVERY_TIMEOUT 60)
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
