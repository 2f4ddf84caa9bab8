#pragma once
// A real writer under virtual time (clicker simulate, the session tests):
// every awaited write's completion comes back to the scheduler, in the order
// the writes were queued, and time waits for it; rows nobody waits for are
// written alongside, and run() returns only once they are written too. The
// writer thread thus works beside the scheduler without changing a run.

namespace clicker::storage {
class Writer;
}

namespace clicker::session {

class VirtualScheduler;

// Both must outlive the writer's last job: stop the writer first.
void route_to_virtual_time(storage::Writer& writer, VirtualScheduler& scheduler);

} // namespace clicker::session
