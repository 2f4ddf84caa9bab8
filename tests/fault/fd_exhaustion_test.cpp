// Finding 1: file-descriptor exhaustion. With the open-file limit at 1024
// (systemd's default) 1,100 idle TCP connections made accept() fail in a
// tight loop: 119% CPU, 2.9 M warning lines (188 MB) in 20 s, /healthz
// unanswered. Here a serve whose RLIMIT_NOFILE is 1024, soft and hard (so
// it cannot raise it), is sent 1,100 connections that say nothing. While
// they are held: /healthz answers within 2 s, the server uses less than
// half a core, and its log grows by less than 1 MB. Once with the cap the
// server derives from the limit, once with a cap above it (so accept()
// does run out of descriptors and must back off).
#include "fault_support.hpp"

#include <gtest/gtest.h>

#include <thread>

using namespace clicker::testing;
using namespace clicker::fault;
using namespace std::chrono_literals;

namespace {

constexpr std::size_t attackers = 1100;

struct Watched {
    double cores = 0;
    std::size_t log_bytes = 0;
    int probes = 0;
    int answered_in_2s = 0;
    double slowest_s = 0;
};

// Holds `attackers` idle connections for `window` while probing /healthz
// every half second; CPU and log from before the first connection.
Watched attack(ServerProcess& server, std::chrono::seconds window)
{
    boost::asio::io_context ioc;
    const double cpu_before = cpu_seconds(server.pid());
    const std::size_t log_before = server.output().bytes();
    const auto started = std::chrono::steady_clock::now();
    auto held = idle_connections(ioc, server.port(), attackers);
    EXPECT_EQ(held.size(), attackers) << "the kernel queues connections the server has not accepted";
    Watched w;
    const auto until = std::chrono::steady_clock::now() + window;
    while (std::chrono::steady_clock::now() < until) {
        const auto probe = healthz_seconds(server.port(), 2s);
        ++w.probes;
        if (probe) {
            ++w.answered_in_2s;
            w.slowest_s = std::max(w.slowest_s, *probe);
        }
        std::this_thread::sleep_for(500ms);
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    w.cores = (cpu_seconds(server.pid()) - cpu_before) / wall;
    w.log_bytes = server.output().bytes() - log_before;
    return w;
}

} // namespace

TEST(FdExhaustion, IdleConnectionsBeyondTheOpenFileLimitLeaveTheServerAnswering)
{
    ASSERT_GE(raise_own_open_file_limit(), attackers + 200) << "this test holds 1,100 sockets itself";
    const auto dir = temp_dir("fault-fd");
    ServerProcess server(dir / "db.sqlite", ServerOptions{{}, "127.0.0.1:0", 1024, {}});
    // The cap follows the limit: 1024 less the descriptors kept for the rest.
    EXPECT_NE(server.output().tail().find("connections:     at most 896, 64 per client address (open-file limit 1024)"),
              std::string::npos)
        << server.output().tail();
    const Watched w = attack(server, 4s);
    EXPECT_EQ(w.answered_in_2s, w.probes) << "slowest answer " << w.slowest_s << " s";
    EXPECT_LT(w.cores, 0.5);
    EXPECT_LT(w.log_bytes, 1024u * 1024u) << server.output().tail().substr(0, 2000);
}

TEST(FdExhaustion, AcceptOutOfDescriptorsBacksOffAndFreesIdleOnes)
{
#if defined(__SANITIZE_ADDRESS__)
    // Out of descriptors, the sanitizers' runtime fails too: UBSan's vptr
    // check reads memory through pipe(2) (sanitizer_common's
    // IsAccessibleMemoryRange), and with no descriptor left it reported a
    // valid object as having an invalid vptr and halted the server. The
    // build treats every UBSan finding as fatal (-fno-sanitize-recover), and
    // a suppression needs the type or a symbolised frame, both out of reach
    // then. The Release build runs this test.
    GTEST_SKIP() << "the sanitizer runtime itself needs file descriptors";
#endif
    ASSERT_GE(raise_own_open_file_limit(), attackers + 200) << "this test holds 1,100 sockets itself";
    const auto dir = temp_dir("fault-fd");
    // A cap the descriptors cannot back: accept() itself fails with EMFILE.
    ServerProcess server(dir / "db.sqlite",
                         ServerOptions{{"--max-connections", "5000"}, "127.0.0.1:0", 1024, {}});
    const Watched w = attack(server, 4s);
    EXPECT_EQ(w.answered_in_2s, w.probes) << "slowest answer " << w.slowest_s << " s";
    EXPECT_LT(w.cores, 0.5);
    EXPECT_LT(w.log_bytes, 1024u * 1024u) << server.output().tail().substr(0, 2000);
}
