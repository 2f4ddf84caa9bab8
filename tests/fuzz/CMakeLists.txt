# libFuzzer targets (docs/SECURITY.md, "Fuzzing"): a project of its own,
# built with Debian's clang and -fsanitize=fuzzer,address,undefined by
# scripts/fuzz.sh (scripts/test.sh runs each target for a bounded time).
# Each target compiles only the sources it needs, not the server, so the
# fuzz build stays small: the parsers of what comes from outside (a
# WebSocket message, a query string, a cookie header, a request path) and
# the study loader with its checker and the rich-text parser (what a
# researcher's study folder holds).
cmake_minimum_required(VERSION 3.25)
project(clicker_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

find_program(CLICKER_CCACHE ccache)
if(CLICKER_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CLICKER_CCACHE})
endif()
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

find_package(nlohmann_json 3.11 REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

get_filename_component(CLICKER_ROOT ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
add_compile_options(-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
                    -g -O1 -Wall -Wextra)
add_link_options(-fsanitize=fuzzer,address,undefined)

# The study loader and its checker: study/ and what its phase checks read
# (block specs, practice and language blocks, the domains' layouts).
add_library(fuzz_study_sources STATIC
  ${CLICKER_ROOT}/learner/cleanup/cleanup_world.cpp
  ${CLICKER_ROOT}/learner/cleanup/layout_json.cpp
  ${CLICKER_ROOT}/learner/language/ibm2.cpp
  ${CLICKER_ROOT}/learner/language/language_model.cpp
  ${CLICKER_ROOT}/learner/language/task_model.cpp
  ${CLICKER_ROOT}/learner/language/tokenizer.cpp
  ${CLICKER_ROOT}/learner/sokoban/layout.cpp
  ${CLICKER_ROOT}/learner/sokoban/raza_layout.cpp
  ${CLICKER_ROOT}/learner/sokoban/solver.cpp
  ${CLICKER_ROOT}/learner/sokoban/world.cpp
  ${CLICKER_ROOT}/learner/speed/speed_model.cpp
  ${CLICKER_ROOT}/server/language/language_check.cpp
  ${CLICKER_ROOT}/server/phases/block_check.cpp
  ${CLICKER_ROOT}/server/phases/colour_plates.cpp
  ${CLICKER_ROOT}/server/phases/colour_vision.cpp
  ${CLICKER_ROOT}/server/phases/completion.cpp
  ${CLICKER_ROOT}/server/phases/consent.cpp
  ${CLICKER_ROOT}/server/phases/device_facts.cpp
  ${CLICKER_ROOT}/server/phases/instructions.cpp
  ${CLICKER_ROOT}/server/phases/plate_digits.cpp
  ${CLICKER_ROOT}/server/phases/plate_reader.cpp
  ${CLICKER_ROOT}/server/phases/practice.cpp
  ${CLICKER_ROOT}/server/phases/prompt.cpp
  ${CLICKER_ROOT}/server/phases/simulated_text.cpp
  ${CLICKER_ROOT}/server/phases/standard_catalog.cpp
  ${CLICKER_ROOT}/server/phases/survey.cpp
  ${CLICKER_ROOT}/server/phases/survey_rules.cpp
  ${CLICKER_ROOT}/server/phases/training.cpp
  ${CLICKER_ROOT}/server/phases/wording.cpp
  ${CLICKER_ROOT}/server/practice/practice_block.cpp
  ${CLICKER_ROOT}/server/study/checker.cpp
  ${CLICKER_ROOT}/server/study/design.cpp
  ${CLICKER_ROOT}/server/study/flow_resolver.cpp
  ${CLICKER_ROOT}/server/study/phase_kind.cpp
  ${CLICKER_ROOT}/server/study/requirements.cpp
  ${CLICKER_ROOT}/server/study/rich_text.cpp
  ${CLICKER_ROOT}/server/study/study.cpp
  ${CLICKER_ROOT}/server/study/substitution.cpp
  ${CLICKER_ROOT}/server/study/unknown_keys.cpp
  ${CLICKER_ROOT}/server/training/block_spec.cpp)
target_include_directories(fuzz_study_sources PUBLIC ${CLICKER_ROOT})
# The phase kinds write their rows through SQLiteCpp (never called here).
find_package(SQLiteCpp REQUIRED)
target_link_libraries(fuzz_study_sources PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen SQLiteCpp)

function(clicker_fuzz_target name)
  cmake_parse_arguments(F "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp ${F_SOURCES})
  target_include_directories(${name} PRIVATE ${CLICKER_ROOT})
  target_link_libraries(${name} PRIVATE nlohmann_json::nlohmann_json ${F_LIBS})
  target_compile_definitions(${name} PRIVATE CLICKER_SOURCE_DIR="${CLICKER_ROOT}")
endfunction()

clicker_fuzz_target(fuzz_client_message SOURCES ${CLICKER_ROOT}/server/protocol/client_message.cpp)
clicker_fuzz_target(fuzz_query_string SOURCES ${CLICKER_ROOT}/server/participants/query_string.cpp)
clicker_fuzz_target(fuzz_cookie SOURCES ${CLICKER_ROOT}/server/http/cookies.cpp)
clicker_fuzz_target(fuzz_static_path SOURCES ${CLICKER_ROOT}/server/http/static_files.cpp)
clicker_fuzz_target(fuzz_rich_text SOURCES ${CLICKER_ROOT}/server/study/rich_text.cpp)
clicker_fuzz_target(fuzz_study LIBS fuzz_study_sources)
