#pragma once
// The attacker's and the observer's tools for the fault-and-abuse suite:
// raw sockets from a chosen loopback address, the server process's CPU time
// from /proc, a /healthz probe with a deadline, and the test process's own
// open-file limit. Each fault test starts its own `clicker serve`
// (tests/integration/server_process.hpp) with its own database.

#include "server_process.hpp"

#include <boost/asio.hpp>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <sys/types.h>
#include <vector>

namespace clicker::fault {

using tcp = boost::asio::ip::tcp;

// Raises this process's soft open-file limit to its hard limit; returns the new soft limit.
std::size_t raise_own_open_file_limit();

// One TCP connection to 127.0.0.1:port from `source` (any 127.x.y.z: the
// loopback network, so one machine can be many client addresses).
[[nodiscard]] tcp::socket connect_from(boost::asio::io_context& ioc, unsigned short port,
                                       const std::string& source = "127.0.0.1");

// `n` connections that send nothing (sockets the server must hold or close).
// Stops early when connecting fails; returns what it holds.
[[nodiscard]] std::vector<tcp::socket> idle_connections(boost::asio::io_context& ioc, unsigned short port, std::size_t n,
                                                        const std::string& source = "127.0.0.1");

// User + system CPU seconds the process has used (/proc/PID/stat).
[[nodiscard]] double cpu_seconds(pid_t pid);

// GET /healthz on a fresh connection from `source`: the seconds it took to
// the full answer, or nullopt when it did not answer 200 within `timeout`.
[[nodiscard]] std::optional<double> healthz_seconds(unsigned short port, std::chrono::milliseconds timeout,
                                                    const std::string& source = "127.0.0.1");

// A researcher account in `db_file` (created if missing), through `clicker
// admin add-user` of the binary under test, so the schema is that binary's.
void add_researcher(const std::filesystem::path& db_file, const std::string& name, const std::string& password);

// Whether the server has closed `socket` (a read sees EOF or a reset)
// within `timeout`.
[[nodiscard]] bool closed_by_peer(boost::asio::io_context& ioc, tcp::socket& socket, std::chrono::milliseconds timeout);

} // namespace clicker::fault
