// steps.csv from a synthetic database of 1,000,000 steps (1,000 sessions of
// 1,000 steps, a press on every third step), streamed from a read-only
// connection into a file. Prints rows/s and MB written.
//   build-bench/bin/server_export_bench --benchmark_min_time=1x
#include "server/export/study_export.hpp"
#include "server/storage/database.hpp"

#include <SQLiteCpp/Database.h>
#include <SQLiteCpp/Statement.h>
#include <SQLiteCpp/Transaction.h>

#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>

namespace {

constexpr int sessions = 1000;
constexpr int steps_per_session = 1000;

std::filesystem::path synthetic_db()
{
    const auto file = std::filesystem::temp_directory_path() / "clicker-export-bench.sqlite";
    if (std::filesystem::exists(file)) {
        return file;
    }
    auto db = clicker::storage::open_database(file, clicker::storage::Access::read_write);
    SQLite::Transaction tx(*db);
    SQLite::Statement session(*db, "INSERT INTO sessions VALUES (?, 'need-for-speed', 'yellow-room', ?, 1, 500, 0)");
    SQLite::Statement step(*db, "INSERT INTO steps VALUES (?, ?, 'north', '{\"agent\":[3,4],\"blocks\":[[1,2],[5,6]]}', ?, ?)");
    SQLite::Statement press(*db, "INSERT INTO feedback VALUES (?, ?, ?, ?, 'key', ?, ?)");
    for (int s = 0; s < sessions; ++s) {
        const std::string id = "00000000-0000-4000-8000-" + std::to_string(100000000000LL + s);
        session.bind(1, id);
        session.bind(2, s);
        session.exec();
        session.reset();
        int seq = 0;
        for (int i = 0; i < steps_per_session; ++i) {
            const std::int64_t due = 1'700'000'000'000'000LL + std::int64_t{i} * 500'000;
            step.bind(1, id);
            step.bind(2, i);
            step.bind(3, due);
            step.bind(4, due + 150);
            step.exec();
            step.reset();
            if (i % 3 == 0) {
                press.bind(1, id);
                press.bind(2, seq++);
                press.bind(3, i);
                press.bind(4, i % 2 == 0 ? 1 : -1);
                press.bind(5, 1000.5 + i);
                press.bind(6, due + 400'000);
                press.exec();
                press.reset();
            }
        }
    }
    tx.commit();
    return file;
}

void steps_csv(benchmark::State& state)
{
    const auto db_file = synthetic_db();
    const auto out_file = std::filesystem::temp_directory_path() / "clicker-export-bench-steps.csv";
    std::size_t rows = 0;
    for (auto _ : state) {
        auto db = clicker::storage::open_database(db_file, clicker::storage::Access::read_only);
        std::ofstream out(out_file, std::ios::binary | std::ios::trunc);
        rows = clicker::exporting::write_export_file(*db, *clicker::exporting::find_export_file("steps.csv"),
                                                     std::nullopt, out);
    }
    state.counters["rows"] = static_cast<double>(rows);
    state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(rows) * static_cast<double>(state.iterations()),
                                                      benchmark::Counter::kIsRate);
    state.counters["MB"] = static_cast<double>(std::filesystem::file_size(out_file)) / 1e6;
}

} // namespace

BENCHMARK(steps_csv)->Unit(benchmark::kSecond)->Iterations(1);
