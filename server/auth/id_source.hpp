#pragma once
// Where new participants and training sessions get their ids, tokens and
// seeds. clicker serve draws them from the system's random source (a token
// is a credential and must be unguessable); clicker simulate --seed S draws
// them from one generator seeded with S, so the same seed writes the same
// rows. Thread-safe.

#include <cstdint>
#include <mutex>
#include <optional>
#include <random>
#include <string>

namespace clicker::auth {

class IdSource {
public:
    // The system's random source.
    IdSource() = default;
    // A reproducible sequence, for simulations only.
    explicit IdSource(std::uint64_t seed) : rng_(std::in_place, seed) {}

    [[nodiscard]] std::string uuid();        // a version-4 UUID
    [[nodiscard]] std::string token();       // 32 hex digits
    [[nodiscard]] std::uint64_t seed();      // below 2^63 (a non-negative SQLite INTEGER)

    // The one clicker serve uses.
    [[nodiscard]] static IdSource& system();

private:
    [[nodiscard]] std::uint64_t draw();

    std::mutex mutex_;
    std::optional<std::mt19937_64> rng_; // empty: std::random_device
};

} // namespace clicker::auth
