cmake_minimum_required(VERSION 3.25)
project(clicker VERSION 0.1.0 LANGUAGES CXX)

# One build tree for the learner library, the server and every test.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(CLICKER_BUILD_TESTS "Build the unit, integration and browser tests" ON)
option(CLICKER_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(CLICKER_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# jemalloc under the clicker binary: glibc's malloc was a quarter of a
# simulation's time (many short-lived JSON values and closures). The
# sanitizers bring their own allocator, so it is off with them.
option(CLICKER_USE_JEMALLOC "Link the clicker binary with jemalloc" ON)

include(cmake/ClickerOptions.cmake)

# ccache, when the machine has it, for rebuilds (a clean CI clone gains nothing
# from it and pays little). CMAKE_CXX_COMPILER_LAUNCHER on the command line wins.
find_program(CLICKER_CCACHE ccache)
if(CLICKER_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CLICKER_CCACHE})
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.81 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(spdlog REQUIRED)
find_package(Threads REQUIRED)
find_package(ZLIB REQUIRED)
if(CLICKER_USE_JEMALLOC AND NOT CLICKER_SANITIZE)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(JEMALLOC REQUIRED IMPORTED_TARGET jemalloc)
endif()

add_subdirectory(learner)
add_subdirectory(server)

if(CLICKER_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# `cmake --install build --prefix /usr/local` (deploy/install.sh): the binary,
# and the web front end and studies where `clicker serve` looks for them. The
# front end includes web/node_modules (the plotting library scripts/setup.sh
# installed from npm), which /vendor/ serves.
include(GNUInstallDirs)
install(TARGETS clicker RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY web studies DESTINATION ${CMAKE_INSTALL_DATADIR}/clicker)
