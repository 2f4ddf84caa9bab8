#pragma once
// The open-file limit decides how many connections a server can hold: every
// connection is a descriptor, and so are the database, its WAL, the files
// being sent and the log. At start-up `clicker serve` raises the soft limit
// to the hard one (systemd's default soft limit is 1024) and derives the
// connection cap from what it got, so the cap can never exceed what the
// process may open.

#include <cstddef>

namespace clicker::net {

struct DescriptorBudget {
    std::size_t soft_before = 0;     // RLIMIT_NOFILE's soft limit as the process started
    std::size_t open_files = 0;      // the soft limit now (raised to the hard limit where allowed)
    std::size_t max_connections = 0; // connections_for(open_files)
};

// What is left for connections under an open-file limit after reserving
// descriptors for everything else (limits::reserved_descriptors_*).
[[nodiscard]] std::size_t connections_for(std::size_t open_files);

// Raises the soft limit to the hard limit; never throws (a refusal leaves
// the limit as it was).
[[nodiscard]] DescriptorBudget raise_open_file_limit();

} // namespace clicker::net
