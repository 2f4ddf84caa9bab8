# learner/: the pure scientific core. No networking, no database, no logging
# framework; deterministic for a given seed. server/ depends on it, never the
# reverse (tests/unit/learner/dependency_rule checks the includes).
add_library(clicker_learner STATIC)
add_library(clicker::learner ALIAS clicker_learner)

target_sources(clicker_learner PRIVATE
  core/feedback_model.cpp)

# Includes are spelled from the repository root ("learner/core/types.hpp"), so
# every include names the library it comes from.
target_include_directories(clicker_learner PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clicker_learner
  PUBLIC Eigen3::Eigen
  PRIVATE clicker::warnings Boost::headers) # Boost.Math: the population fit's Beta masses and Brent minimisation

# Eigen and the standard headers, compiled once (learner/ stays pure: nothing else).
target_precompile_headers(clicker_learner PRIVATE
  <Eigen/Dense> <algorithm> <cmath> <map> <memory> <optional> <string> <vector>)

# The sanitizer build compiles everything else at -O0 to build fast; the
# learner's Eigen loops at -O0 were a fifth of its test time (the 2015 replays,
# the simulations), and -O1 is what AddressSanitizer recommends anyway.
if(CLICKER_SANITIZE)
  target_compile_options(clicker_learner PRIVATE -O1)
endif()

# Each area adds its own sources; one folder, one concept.
foreach(area cleanup planning sabl speed burlap2015 replay language
             chase sokoban bandit shaping baselines trainers)
  add_subdirectory(${area})
endforeach()
