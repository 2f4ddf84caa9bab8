#include "server/session/virtual_writes.hpp"

#include "server/session/virtual_scheduler.hpp"
#include "server/storage/writer.hpp"

#include <utility>

namespace clicker::session {

void route_to_virtual_time(storage::Writer& writer, VirtualScheduler& scheduler)
{
    writer.route_completions({[&scheduler] { return scheduler.hold(); },
                              [&scheduler](std::uint64_t hold, std::function<void()> fn) {
                                  scheduler.post_held(hold, std::move(fn));
                              }});
    scheduler.set_drain([&writer] { writer.wait_idle(); });
}

} // namespace clicker::session
