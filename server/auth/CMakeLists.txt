# server/auth: researcher accounts, password hashing (libsodium Argon2id),
# sign-in sessions, CSRF tokens and the sign-in rate limit.
find_library(SODIUM_LIBRARY sodium REQUIRED)
find_path(SODIUM_INCLUDE_DIR sodium.h REQUIRED)
target_include_directories(clicker_server_core PRIVATE ${SODIUM_INCLUDE_DIR})
target_link_libraries(clicker_server_core PUBLIC ${SODIUM_LIBRARY})
target_sources(clicker_server_core PRIVATE
  hash_queue.cpp
  id_source.cpp
  password_hash.cpp
  random_token.cpp
  researcher_accounts.cpp
  sign_in_limiter.cpp
  sign_in_refusals.cpp
  sign_in_sessions.cpp
)
