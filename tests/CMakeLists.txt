find_package(GTest REQUIRED)
if(CLICKER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The 2015 study's layouts and five sessions are in the repository
# (tests/fixtures/lambdas-2015/README.md says where they come from), so every
# test runs from a clone. Larger data only some tests use (the 75 sessions of
# people/ for fitting trainers) stays beside the repository; those tests skip
# when it is missing, except under CI=true (tests/support/shared_fixtures.hpp).
set(CLICKER_FIXTURES_DIR "${PROJECT_SOURCE_DIR}/tests/fixtures")
set(CLICKER_SHARED_FIXTURES_DIR "${PROJECT_SOURCE_DIR}/../shared/fixtures" CACHE PATH
    "Folder holding lambdas-2015/people/ (the 2015 sessions for fitting trainers)")

include(${PROJECT_SOURCE_DIR}/cmake/ClickerTesting.cmake)

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(fault)
add_subdirectory(browser)
add_subdirectory(deploy)
add_subdirectory(schema)
add_subdirectory(bench)
