# server/: the HTTP/WebSocket server, sessions, storage and export, as one
# static library (linked by the executable and the tests) plus `clicker`.
find_package(SQLiteCpp REQUIRED)

# The schema ships inside the binary: migrations/ is compiled in, in order.
set(CLICKER_MIGRATIONS
  0001_init.sql
  0002_participants.sql
  0003_training.sql
  0004_researchers.sql
  0005_step_scoring.sql
  0006_practice.sql
  0007_language_models.sql
  0008_inputs_after_end.sql
  0009_sign_in_refusals.sql
  0010_tutorial_and_finish.sql
  0011_participant_devices.sql
  0012_withdrawals.sql
  0013_preview.sql)
list(TRANSFORM CLICKER_MIGRATIONS PREPEND ${PROJECT_SOURCE_DIR}/migrations/ OUTPUT_VARIABLE migration_files)
set(embedded_migrations ${CMAKE_CURRENT_BINARY_DIR}/embedded_migrations.cpp)
add_custom_command(
  OUTPUT ${embedded_migrations}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_migrations} -DDIR=${PROJECT_SOURCE_DIR}/migrations
          "-DFILES=${CLICKER_MIGRATIONS}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedMigrations.cmake
  DEPENDS ${migration_files} ${PROJECT_SOURCE_DIR}/cmake/EmbedMigrations.cmake
  COMMENT "Embedding migrations/"
  VERBATIM)

add_library(clicker_server_core STATIC)
add_library(clicker::server_core ALIAS clicker_server_core)

target_sources(clicker_server_core PRIVATE ${embedded_migrations})

# Each folder adds its own sources; one folder, one concept.
foreach(part cli api app auth clock logging export flow http language metrics monitoring net participants phases practice protocol researcher session simulate storage study training withdrawal)
  add_subdirectory(${part})
endforeach()

target_include_directories(clicker_server_core PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(clicker_server_core PUBLIC
  BOOST_ASIO_NO_DEPRECATED
  CLICKER_VERSION="${PROJECT_VERSION}")
target_link_libraries(clicker_server_core
  PUBLIC clicker::learner Boost::headers nlohmann_json::nlohmann_json SQLiteCpp SQLite::SQLite3
         spdlog::spdlog Threads::Threads
  PRIVATE clicker::warnings ZLIB::ZLIB)

# The heavy third-party headers most files include (Beast/Asio alone take
# seconds to parse), compiled once per build instead of once per file.
target_precompile_headers(clicker_server_core PRIVATE
  <boost/asio.hpp> <boost/beast/core.hpp> <boost/beast/http.hpp> <boost/beast/websocket.hpp>
  <nlohmann/json.hpp> <spdlog/spdlog.h> <SQLiteCpp/Database.h> <SQLiteCpp/Statement.h> <Eigen/Dense>
  <algorithm> <chrono> <filesystem> <functional> <map> <memory> <mutex> <optional> <string> <string_view> <vector>)

add_executable(clicker app/main.cpp)
target_link_libraries(clicker PRIVATE clicker::server_core clicker::warnings)
if(TARGET PkgConfig::JEMALLOC)
  target_link_libraries(clicker PRIVATE PkgConfig::JEMALLOC)
endif()
