// The single SQLite writer under the row mix of need-for-speed training, with
// the real Writer and the real row SQL (session/session_rows). Per step, as a
// 200-participant simulation of the shipped study stores it: one
// training_steps row (with beliefs JSON of the measured mean length, ~300
// bytes), one training_renders row, 0.16 feedback presses and 0.57 clock
// samples, each its own write job, as the session submits them; only the
// presses are awaited (the page's ack waits for their commit).
//   build/bin/bench_writer
// Burst/N/S: every job of N steps over S sessions queued at once, then
// drained (rows/s the writer sustains). Paced/R/S: R rows/s offered for S s,
// spread over 2,000 sessions (ack latency p50/p99/max of the presses, the
// queue's peak, and how long the writer took to catch up). docs/PERFORMANCE.md.
#include "server/session/session_rows.hpp"
#include "server/storage/database.hpp"
#include "server/storage/writer.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
namespace rows = clicker::session::rows;
using clicker::storage::WriteJob;
using clicker::storage::Writer;

constexpr int sessions = 2000;
// Of a 200-participant need-for-speed simulation (seed 1): per step.
constexpr double presses_per_step = 0.163;
constexpr double clock_samples_per_step = 0.571;
constexpr double rows_per_step = 1.0 + 1.0 + presses_per_step + clock_samples_per_step;

const std::string beliefs =
    R"j({"agentInRoom(agent0, room1)":0.021350275995672564,"agentInRoom(agent0, room2)":0.023329852494199856,)j"
    R"j("agentInRoom(agent0, room3)":0.02143517662622227,"blockInRoom(block0, room1)":0.07102414676120893,)j"
    R"j("blockInRoom(block0, room2)":0.791796568816222,"blockInRoom(block0, room3)":0.07106397930647448})j";

// User + system CPU of the whole process: the writer thread's, and the
// submitting thread's (which only builds rows and queues them).
double process_cpu_seconds()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) / 1e6; };
    return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

std::string session_id(int i) { return "00000000-0000-4000-9000-" + std::to_string(100000000000LL + i); }

// A fresh database with the participants and blocks the rows belong to.
std::filesystem::path fresh_database()
{
    const auto file = std::filesystem::temp_directory_path() / "clicker-writer-bench.sqlite";
    for (const char* suffix : {"", "-wal", "-shm"}) {
        std::filesystem::remove(file.string() + suffix);
    }
    auto db = clicker::storage::open_database(file, clicker::storage::Access::read_write);
    SQLite::Transaction tx(*db);
    SQLite::Statement participant(*db, "INSERT INTO participants (participant_id, token, study, source, seed, status, "
                                       "cell, cell_label, flow, created_us, assigned_us, last_active_us) VALUES (?, ?, "
                                       "'need-for-speed', 'prolific', 1, 'completed', 0, 'fast', '{}', 0, 1, 2)");
    SQLite::Statement session(*db, "INSERT INTO training_sessions (session_id, participant_id, phase_index, attempt, "
                                   "phase_type, block, seed, protocol_version, created_us) VALUES (?, ?, 7, 0, "
                                   "'training', '{}', 1, 1, 0)");
    for (int i = 0; i < sessions; ++i) {
        const std::string pid = "00000000-0000-4000-8000-" + std::to_string(100000000000LL + i);
        participant.bind(1, pid);
        participant.bind(2, "token-" + std::to_string(i));
        participant.exec();
        participant.reset();
        session.bind(1, session_id(i));
        session.bind(2, pid);
        session.exec();
        session.reset();
    }
    tx.commit();
    return file;
}

// Submits the jobs of step `k` (of session k % sessions); presses record
// their submit-to-commit time in `acks`.
class StepSource {
public:
    // Steps go round `spread` sessions (of the 2,000 the database holds).
    StepSource(Writer& writer, int spread = sessions) : writer_(writer), spread_(spread), next_index_(sessions, 0) {}

    void submit_step(std::int64_t k)
    {
        const int s = static_cast<int>(k % spread_);
        const std::int64_t index = next_index_[static_cast<std::size_t>(s)]++;
        const std::int64_t now =
            std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch())
                .count();
        rows::Step step;
        step.session_id = session_id(s);
        step.index = index;
        step.state_before = "0";
        step.action = "east";
        step.state_after = R"({"agent":{"direction":"south","x":3,"y":1},"blocks":[{"x":4,"y":2}]})";
        step.entropy = 0.58;
        step.num_applicable = 6;
        step.top_probabilities = R"([["east",0.4797343810603774],["west",0.2970394715036365],["pull",0.22]])";
        step.interval_ms = 1000;
        step.scheduled_us = now;
        step.sent_us = now;
        step.closed_us = now + 1'000'000;
        step.beliefs = beliefs;
        step.optimal = true;
        submit([step = std::move(step)](SQLite::Database& db) { rows::insert(db, step); }, false);
        rows::Render render{session_id(s), index, 16.7, 1000.0 + static_cast<double>(index), now};
        submit([render = std::move(render)](SQLite::Database& db) { rows::insert(db, render); }, false);
        // Fractional rates as exact long-run shares of the step sequence.
        if (share_due(k, clock_samples_per_step)) {
            rows::ClockSample c{session_id(s), index, now, 1000.0, now + 20'000, 20'000, -1.7e12};
            submit([c = std::move(c)](SQLite::Database& db) { rows::insert(db, c); }, false);
        }
        if (share_due(k, presses_per_step)) {
            rows::Feedback f{session_id(s),
                             clicker::session::Press{index, index, 1, clicker::protocol::InputDevice::key, 1000.0, now},
                             index, true};
            const auto queued = Clock::now();
            submit([f = std::move(f)](SQLite::Database& db) { rows::insert(db, f); }, true,
                   [this, queued](bool, const std::string&) {
                       const auto us = std::chrono::duration_cast<std::chrono::microseconds>(Clock::now() - queued);
                       std::lock_guard lock(mutex_);
                       acks_.push_back(us.count());
                   });
        }
    }

    std::int64_t jobs() const { return jobs_; }
    std::int64_t refused() const { return refused_; }

    // p in [0, 1] of the press acks so far, in ms.
    double ack_ms(double p)
    {
        std::lock_guard lock(mutex_);
        if (acks_.empty()) {
            return 0;
        }
        std::sort(acks_.begin(), acks_.end());
        const auto i = std::min(acks_.size() - 1, static_cast<std::size_t>(p * static_cast<double>(acks_.size())));
        return static_cast<double>(acks_[i]) / 1000.0;
    }

private:
    static bool share_due(std::int64_t k, double share)
    {
        return static_cast<std::int64_t>(static_cast<double>(k + 1) * share) >
               static_cast<std::int64_t>(static_cast<double>(k) * share);
    }

    void submit(
        std::function<void(SQLite::Database&)> apply, bool awaited,
        std::function<void(bool, const std::string&)> done = [](bool, const std::string&) {})
    {
        ++jobs_;
        if (!writer_.submit(WriteJob{std::move(apply), std::move(done), awaited})) {
            ++refused_;
        }
    }

    Writer& writer_;
    int spread_;
    std::vector<std::int64_t> next_index_;
    std::int64_t jobs_ = 0;
    std::int64_t refused_ = 0;
    std::mutex mutex_;
    std::vector<std::int64_t> acks_;
};

void Burst(benchmark::State& state)
{
    const std::int64_t steps = state.range(0);
    for (auto _ : state) {
        state.PauseTiming();
        const auto file = fresh_database();
        Writer writer(file, 1'000'000);
        StepSource source(writer, static_cast<int>(state.range(1)));
        state.ResumeTiming();
        const auto start = Clock::now();
        for (std::int64_t k = 0; k < steps; ++k) {
            source.submit_step(k);
        }
        writer.wait_idle();
        const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
        const auto stats = writer.stats();
        state.counters["rows_per_s"] = static_cast<double>(source.jobs()) / seconds;
        state.counters["steps_per_s"] = static_cast<double>(steps) / seconds;
        state.counters["transactions"] = static_cast<double>(stats.transactions);
        state.counters["refused"] = static_cast<double>(source.refused());
    }
}

void Paced(benchmark::State& state)
{
    const double offered_rows = static_cast<double>(state.range(0));
    const double steps_per_s = offered_rows / rows_per_step;
    const auto seconds = static_cast<double>(state.range(1));
    for (auto _ : state) {
        state.PauseTiming();
        const auto file = fresh_database();
        Writer writer(file, 100'000);
        StepSource source(writer);
        state.ResumeTiming();
        const auto start = Clock::now();
        const double cpu_before = process_cpu_seconds();
        std::int64_t k = 0;
        // Each millisecond, the steps due by then (the sessions' timers fire
        // spread over time, not in one burst).
        for (auto tick = start; tick < start + std::chrono::duration<double>(seconds);
             tick += std::chrono::milliseconds(1)) {
            std::this_thread::sleep_until(tick);
            const double elapsed = std::chrono::duration<double>(tick - start).count();
            for (; static_cast<double>(k) < elapsed * steps_per_s; ++k) {
                source.submit_step(k);
            }
        }
        const double offered_s = std::chrono::duration<double>(Clock::now() - start).count();
        writer.wait_idle();
        const double drained_s = std::chrono::duration<double>(Clock::now() - start).count();
        const double cpu_s = process_cpu_seconds() - cpu_before;
        const auto stats = writer.stats();
        state.counters["rows_per_s"] = static_cast<double>(source.jobs()) / drained_s;
        state.counters["cpu_us_per_step"] = cpu_s * 1e6 / static_cast<double>(k);
        state.counters["drain_after_ms"] = (drained_s - offered_s) * 1000.0;
        state.counters["ack_p50_ms"] = source.ack_ms(0.50);
        state.counters["ack_p99_ms"] = source.ack_ms(0.99);
        state.counters["ack_max_ms"] = source.ack_ms(1.0);
        state.counters["queue_max"] = static_cast<double>(stats.queued_max);
        state.counters["transactions"] = static_cast<double>(stats.transactions);
        state.counters["refused"] = static_cast<double>(source.refused());
    }
}

} // namespace

// Burst/steps/sessions: 20,000 and 80,000 steps over 2,000 sessions (how the
// rate holds as the tables grow), and 80,000 in one session (keys in order).
BENCHMARK(Burst)
    ->Args({20'000, sessions})
    ->Args({80'000, sessions})
    ->Args({80'000, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
// 2,000 and 10,000 sessions at one step a second, the issue's 50,000 rows/s, and beyond.
BENCHMARK(Paced)
    ->Args({5'500, 4})
    ->Args({5'500, 30})
    ->Args({27'300, 4})
    ->Args({50'000, 4})
    ->Args({100'000, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);
