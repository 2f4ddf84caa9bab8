#include "server/auth/id_source.hpp"

#include <boost/uuid/random_generator.hpp>
#include <boost/uuid/uuid_io.hpp>

#include <array>

namespace clicker::auth {

IdSource& IdSource::system()
{
    static IdSource source;
    return source;
}

std::uint64_t IdSource::draw()
{
    const std::lock_guard lock(mutex_);
    if (rng_) {
        return (*rng_)();
    }
    thread_local std::random_device device;
    return (static_cast<std::uint64_t>(device()) << 32U) ^ device();
}

std::string IdSource::uuid()
{
    if (!rng_) {
        // thread_local: the generator is not thread-safe, and sessions start
        // on several I/O threads.
        thread_local boost::uuids::random_generator generate;
        return boost::uuids::to_string(generate());
    }
    static constexpr std::array<char, 17> hex{"0123456789abcdef"};
    std::array<std::uint64_t, 2> bits{draw(), draw()};
    // RFC 4122 version 4, variant 1.
    bits[0] = (bits[0] & ~0xF000ULL) | 0x4000ULL;
    bits[1] = (bits[1] & ~(0xC000ULL << 48U)) | (0x8000ULL << 48U);
    std::string out;
    for (int i = 0; i < 32; ++i) {
        const std::uint64_t word = bits[static_cast<std::size_t>(i / 16)];
        out += hex[static_cast<std::size_t>((word >> (60 - 4 * (i % 16))) & 15U)];
        if (i == 7 || i == 11 || i == 15 || i == 19) {
            out += '-';
        }
    }
    return out;
}

std::string IdSource::token()
{
    static constexpr std::array<char, 17> hex{"0123456789abcdef"};
    std::string t;
    for (int half = 0; half < 2; ++half) {
        const std::uint64_t word = draw();
        for (int i = 0; i < 16; ++i) {
            t += hex[static_cast<std::size_t>((word >> (4 * i)) & 15U)];
        }
    }
    return t;
}

std::uint64_t IdSource::seed() { return draw() >> 1U; }

} // namespace clicker::auth
