#pragma once
// Deterministic seed derivation: every random choice of a participant's flow
// comes from their stored seed through these, so any flow can be rebuilt.

#include <cstdint>
#include <string_view>

namespace clicker::study {

// SplitMix64 finaliser: a well-mixed 64-bit value from any input.
[[nodiscard]] constexpr std::uint64_t mix64(std::uint64_t x)
{
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return x ^ (x >> 31);
}

// FNV-1a of a label, to derive a seed per purpose ("order:/phases/4", ...).
[[nodiscard]] constexpr std::uint64_t hash_label(std::string_view s)
{
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : s) {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ULL;
    }
    return h;
}

[[nodiscard]] constexpr std::uint64_t derive_seed(std::uint64_t seed, std::string_view purpose, std::uint64_t n = 0)
{
    return mix64(seed ^ mix64(hash_label(purpose) + n));
}

// Seeds stored in SQLite INTEGER columns stay below 2^63.
[[nodiscard]] constexpr std::int64_t storable(std::uint64_t seed) { return static_cast<std::int64_t>(seed >> 1); }

} // namespace clicker::study
