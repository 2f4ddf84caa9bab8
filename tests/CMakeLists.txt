find_package(GTest REQUIRED)
if(CLICKER_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The shared fixtures (the 2015 study logs) live beside the repository.
set(CLICKER_FIXTURES_DIR "${PROJECT_SOURCE_DIR}/../shared/fixtures" CACHE PATH
    "Folder holding lambdas-2015/ (the original study's logs)")

include(${PROJECT_SOURCE_DIR}/cmake/ClickerTesting.cmake)

add_subdirectory(unit)
add_subdirectory(integration)
add_subdirectory(browser)
add_subdirectory(bench)
