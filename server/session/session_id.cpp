#include "server/session/session_id.hpp"

#include <boost/uuid/random_generator.hpp>
#include <boost/uuid/uuid_io.hpp>

namespace clicker::session {

std::string new_session_id()
{
    // thread_local: the generator is not thread-safe, and sessions start on
    // several I/O threads.
    thread_local boost::uuids::random_generator generate;
    return boost::uuids::to_string(generate());
}

} // namespace clicker::session
