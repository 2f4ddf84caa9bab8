# server/: the HTTP/WebSocket server, sessions, storage and export, as one
# static library (linked by the executable and the tests) plus `clicker`.
add_library(clicker_server_core STATIC)
add_library(clicker::server_core ALIAS clicker_server_core)

target_sources(clicker_server_core PRIVATE
  cli/command_line.cpp)

target_include_directories(clicker_server_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(clicker_server_core PUBLIC
  BOOST_ASIO_NO_DEPRECATED
  CLICKER_VERSION="${PROJECT_VERSION}")
target_link_libraries(clicker_server_core
  PUBLIC clicker::learner Boost::headers nlohmann_json::nlohmann_json SQLite::SQLite3
         spdlog::spdlog Threads::Threads
  PRIVATE clicker::warnings)

add_executable(clicker app/main.cpp)
target_link_libraries(clicker PRIVATE clicker::server_core clicker::warnings)
