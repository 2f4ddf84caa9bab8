// The export from a synthetic database of 1,000,000 training steps (1,000
// blocks of 1,000 steps, each step drawn on the page, a press on every third
// step, task marginals and scoring on every step), streamed from a read-only
// connection into files. Prints rows, rows/s and MB written per file.
//   build/bin/server_export_bench --benchmark_min_time=1x
// The database is built once in the temp folder (clicker-export-bench-v2.sqlite).
#include "server/export/block_summary.hpp"
#include "server/export/study_export.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

namespace {

constexpr int blocks = 1000;
constexpr int steps_per_block = 1000;

std::string uuid(const char* kind, int i)
{
    return std::string("00000000-0000-4000-") + kind + "-" + std::to_string(100000000000LL + i);
}

std::filesystem::path synthetic_db()
{
    const auto file = std::filesystem::temp_directory_path() / "clicker-export-bench-v2.sqlite";
    if (std::filesystem::exists(file)) {
        return file;
    }
    const auto partial = std::filesystem::path(file.string() + ".partial");
    std::filesystem::remove(partial);
    {
        auto db = clicker::storage::open_database(partial, clicker::storage::Access::read_write);
        SQLite::Transaction tx(*db);
        SQLite::Statement participant(*db, "INSERT INTO participants (participant_id, token, study, source, seed, "
                                           "status, cell, cell_label, flow, created_us, assigned_us, last_active_us) "
                                           "VALUES (?, ?, 'need-for-speed', 'prolific', ?, 'completed', ?, ?, "
                                           "'{\"orders\":[]}', 0, 1, 2)");
        SQLite::Statement session(*db, "INSERT INTO training_sessions (session_id, participant_id, phase_index, attempt, "
                                       "phase_type, block, seed, protocol_version, created_us) VALUES (?, ?, 3, 0, "
                                       "'training', '{\"environment\":\"Move to the blue room\",\"learner\":{\"type\":"
                                       "\"goal_sabl\"},\"speed\":{\"model\":\"fixed\"},\"target_task\":\"blue\"}', ?, 1, 0)");
        SQLite::Statement step(*db, "INSERT INTO training_steps (session_id, step_index, state_before, action, "
                                    "state_after, entropy, num_applicable, top_probabilities, interval_ms, scheduled_us, "
                                    "sent_us, closed_us, paused_us, credited_value, beliefs, optimal) VALUES "
                                    "(?, ?, '1234', 'north', '{\"agent\":[3,4],\"blocks\":[[1,2],[5,6]]}', 0.5, 4, "
                                    "'[[\"north\",0.5],[\"south\",0.25]]', 500, ?, ?, ?, 0, ?, ?, ?)");
        SQLite::Statement press(*db, "INSERT INTO training_feedback (session_id, client_seq, shown_step, credited_step, "
                                     "value, input, client_time_ms, received_us, correct) VALUES (?, ?, ?, ?, ?, 'key', ?, ?, ?)");
        SQLite::Statement render(*db, "INSERT INTO training_renders VALUES (?, ?, ?, ?, ?)");
        SQLite::Statement clock(*db, "INSERT INTO training_clock_samples VALUES (?, 0, 0, 1000.0, 20000, 20000, -1700000000000.0)");
        for (int b = 0; b < blocks; ++b) {
            const std::string pid = uuid("8000", b);
            const std::string sid = uuid("9000", b);
            participant.bind(1, pid);
            participant.bind(2, "token-" + std::to_string(b));
            participant.bind(3, b);
            participant.bind(4, b % 2);
            participant.bind(5, b % 2 ? "slow" : "fast");
            participant.exec();
            participant.reset();
            session.bind(1, sid);
            session.bind(2, pid);
            session.bind(3, b);
            session.exec();
            session.reset();
            clock.bind(1, sid);
            clock.exec();
            clock.reset();
            int seq = 0;
            for (int i = 0; i < steps_per_block; ++i) {
                const std::int64_t due = 1'700'000'000'000'000LL + std::int64_t{i} * 500'000;
                const int value = i % 3 == 0 ? (i % 2 == 0 ? 1 : -1) : 0;
                const double blue = i < steps_per_block / 2 ? 0.4 : 0.6;
                step.bind(1, sid);
                step.bind(2, i);
                step.bind(3, due);
                step.bind(4, due + 150);
                step.bind(5, due + 500'000);
                step.bind(6, value);
                step.bind(7, "{\"blue\":" + std::to_string(blue) + ",\"green\":" + std::to_string(1 - blue) + "}");
                step.bind(8, i % 4 == 0 ? 0 : 1);
                step.exec();
                step.reset();
                render.bind(1, sid);
                render.bind(2, i);
                render.bind(3, 1000.0 + i * 500.0);
                render.bind(4, 1004.5 + i * 500.0);
                render.bind(5, due + 20'000);
                render.exec();
                render.reset();
                if (value != 0) {
                    press.bind(1, sid);
                    press.bind(2, seq++);
                    press.bind(3, i);
                    press.bind(4, i);
                    press.bind(5, value);
                    press.bind(6, 1300.5 + i * 500.0);
                    press.bind(7, due + 400'000);
                    press.bind(8, 1);
                    press.exec();
                    press.reset();
                }
            }
        }
        tx.commit();
    }
    std::filesystem::rename(partial, file);
    return file;
}

void export_one(benchmark::State& state, const char* name)
{
    const auto db_file = synthetic_db();
    const auto out_file = std::filesystem::temp_directory_path() / (std::string("clicker-export-bench-") + name);
    std::size_t rows = 0;
    std::vector<char> buffer(1 << 20);
    for (auto _ : state) {
        auto db = clicker::storage::open_database(db_file, clicker::storage::Access::read_only);
        std::ofstream out;
        out.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
        out.open(out_file, std::ios::binary | std::ios::trunc);
        rows = clicker::exporting::write_export_file(*db, *clicker::exporting::find_export_file(name),
                                                     clicker::exporting::ExportOptions{}, out);
    }
    state.counters["rows"] = static_cast<double>(rows);
    state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(rows) * static_cast<double>(state.iterations()),
                                                      benchmark::Counter::kIsRate);
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(out_file)) / 1e6;
    std::filesystem::remove(out_file);
}

void steps_csv(benchmark::State& state) { export_one(state, "steps.csv"); }
void blocks_csv(benchmark::State& state) { export_one(state, "blocks.csv"); }

// Every file of the export (steps, blocks, participants, ... codebook).
void whole_export(benchmark::State& state)
{
    const auto db_file = synthetic_db();
    const auto out_dir = std::filesystem::temp_directory_path() / "clicker-export-bench-out";
    std::size_t rows = 0;
    for (auto _ : state) {
        rows = 0;
        for (const auto& f : clicker::exporting::export_study(db_file, out_dir, clicker::exporting::ExportOptions{})) {
            rows += f.rows;
        }
    }
    state.counters["rows"] = static_cast<double>(rows);
    std::filesystem::remove_all(out_dir);
}

} // namespace

BENCHMARK(steps_csv)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(blocks_csv)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK(whole_export)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
