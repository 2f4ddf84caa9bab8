#include "server/session/session_id.hpp"

#include <boost/uuid/random_generator.hpp>
#include <boost/uuid/uuid_io.hpp>

#include <limits>
#include <random>

namespace clicker::session {

std::string new_session_id()
{
    // thread_local: the generator is not thread-safe, and sessions start on
    // several I/O threads.
    thread_local boost::uuids::random_generator generate;
    return boost::uuids::to_string(generate());
}

std::uint64_t new_seed()
{
    thread_local std::random_device device;
    // SQLite integers are signed 64-bit: keep seeds in range.
    std::uniform_int_distribution<std::uint64_t> pick(0, static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()));
    return pick(device);
}

} // namespace clicker::session
