#include "server/auth/password_hash.hpp"

#include <sodium.h>

#include <stdexcept>

namespace clicker::auth {

namespace {

void ensure_sodium()
{
    // sodium_init is thread-safe and idempotent (returns 1 when already done).
    if (sodium_init() < 0) {
        throw std::runtime_error("libsodium could not be initialised");
    }
}

} // namespace

std::string hash_password(std::string_view password)
{
    ensure_sodium();
    char out[crypto_pwhash_STRBYTES];
    if (crypto_pwhash_str_alg(out, password.data(), password.size(), crypto_pwhash_OPSLIMIT_INTERACTIVE,
                              crypto_pwhash_MEMLIMIT_INTERACTIVE, crypto_pwhash_ALG_ARGON2ID13) != 0) {
        throw std::runtime_error("password hashing ran out of memory");
    }
    return std::string(out);
}

bool verify_password(std::string_view password, const std::string& stored)
{
    ensure_sodium();
    if (password.size() > maximum_password_length || stored.size() >= crypto_pwhash_STRBYTES) {
        return false;
    }
    return crypto_pwhash_str_verify(stored.c_str(), password.data(), password.size()) == 0;
}

} // namespace clicker::auth
