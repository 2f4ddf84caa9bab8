// clicker simulate: N simulated participants through a study in virtual
// time, through the server's own code (docs/SIMULATE.md), into the same
// database a real study writes; or, with --connect, in real time against a
// running clicker serve (the load generator).
#include "server/app/commands.hpp"
#include "server/phases/kinds.hpp"
#include "server/simulate/learner_table.hpp"
#include "server/simulate/metrics_table.hpp"
#include "server/simulate/network_simulation.hpp"
#include "server/simulate/paper_comparison.hpp"
#include "server/simulate/simulation.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

namespace clicker::app {

namespace {

template <class T>
std::optional<T> whole_number(const std::string& text, T min, T max)
{
    T v{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size() || v < min || v > max) {
        return std::nullopt;
    }
    return v;
}

// A rate in participants per second, or nullopt.
std::optional<double> positive_number(const std::string& text)
{
    double v = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc{} || end != text.data() + text.size() || !(v > 0.0) || v > 1e6) {
        return std::nullopt;
    }
    return v;
}

void draw_bar(int done, int total)
{
    constexpr int width = 40;
    const int filled = total > 0 ? done * width / total : width;
    std::cerr << "\r  [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done << "/" << total
              << " participants" << std::flush;
}

void print_outcomes(const simulate::SimulationResult& result)
{
    std::cout << "outcomes:";
    for (const auto& [status, n] : result.statuses) {
        std::cout << " " << status << "=" << n;
    }
    std::cout << "\n";
}

void print_training(const simulate::SimulationResult& result)
{
    std::cout << "training: " << result.steps << " steps, " << result.presses << " presses, "
              << result.suggestions << " suggestions, " << result.acknowledged << " acknowledged, " << result.protocol_errors << " protocol errors"
              << (result.first_protocol_error.empty() ? "" : " (the first: " + result.first_protocol_error + ")") << "\n";
    if (result.practice_inputs > 0) {
        std::cout << "practice: " << result.practice_inputs << " moves and answers\n";
    }
}

std::string ms(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
}

std::string micros(std::int64_t us)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f ms", static_cast<double>(us) / 1000.0);
    return buf;
}

int run_connected(const cli::ParsedArgs& args, simulate::SimulationConfig& config, bool terminal)
{
    auto options = simulate::parse_connect_url(*args.get("connect"));
    if (!options) {
        std::cerr << "clicker simulate: --connect: expected ws://HOST:PORT (the address clicker serve listens on)\n";
        return 2;
    }
    // The participants are stored by the server, in its database.
    if (args.has("db") || args.has("table") || args.has("compare-paper")) {
        std::cerr << "clicker simulate: --" << (args.has("db") ? "db" : args.has("table") ? "table" : "compare-paper")
                  << " cannot be used with --connect: the participants go into the server's database (its --db); "
                     "read it with clicker export --db FILE\n";
        return 2;
    }
    if (args.has("speed")) {
        std::cerr << "clicker simulate: --speed cannot be used with --connect, which always runs in real time\n";
        return 2;
    }
    const double arrival_s = config.trainers.arrival_seconds;
    options->arrivals_per_second = arrival_s > 0 ? 1.0 / arrival_s : 0.0;
    if (const auto rate = args.get("rate")) {
        const auto r = positive_number(*rate);
        if (!r) {
            std::cerr << "clicker simulate: --rate must be a number of participants per second above 0\n";
            return 2;
        }
        options->arrivals_per_second = *r;
    }
    if (const auto name = args.get("researcher")) {
        const char* password = std::getenv("CLICKER_RESEARCHER_PASSWORD");
        if (password == nullptr || *password == '\0') {
            std::cerr << "clicker simulate: --researcher needs the password in CLICKER_RESEARCHER_PASSWORD\n";
            return 2;
        }
        options->researcher = *name;
        options->password = password;
    }
    simulate::NetworkSimulationResult result;
    try {
        result = simulate::run_network_simulation(config, *options, terminal ? std::function<void(int, int)>(draw_bar) : nullptr);
    } catch (const std::exception& e) {
        std::cerr << (terminal ? "\n" : "") << "clicker simulate: " << e.what() << "\n";
        return 1;
    }
    if (terminal) {
        std::cerr << "\r\033[K";
    }
    const auto& run = result.run;
    const auto& load = result.load;
    const double seconds = run.virtual_seconds > 0 ? run.virtual_seconds : 1.0;
    std::cout << "simulated " << config.participants << " participants of " << config.study_dir.string() << " (seed "
              << config.seed << ") against " << *args.get("connect") << " in real time: " << ms(run.wall_seconds)
              << " s; arrivals "
              << (options->arrivals_per_second > 0 ? ms(options->arrivals_per_second) + "/s" : std::string("all at once"))
              << "\n";
    print_outcomes(run);
    print_training(run);
    std::cout << "load: " << load.requests << " HTTP requests (" << ms(static_cast<double>(load.requests) / seconds)
              << "/s), " << load.ws_connections << " WebSockets (" << load.ws_reconnects
              << " reconnection attempts), " << load.ws_received << " messages received ("
              << ms(static_cast<double>(load.ws_received) / seconds) << "/s) and " << load.ws_sent << " sent ("
              << ms(static_cast<double>(load.ws_sent) / seconds) << "/s) over " << ms(seconds) << " s\n";
    const auto& h = load.http_latency_ms;
    std::cout << "HTTP latency (connect to full answer): p50 " << ms(h.p50) << " ms, p95 " << ms(h.p95) << " ms, p99 "
              << ms(h.p99) << " ms, max " << ms(h.max) << " ms\n";
    const auto& l = load.step_lateness_ms;
    std::cout << "step lateness seen by the pages (fixed-speed blocks, against each block's most punctual step): "
              << l.count << " steps, p50 " << ms(l.p50) << " ms, p95 " << ms(l.p95) << " ms, p99 " << ms(l.p99)
              << " ms, max " << ms(l.max) << " ms\n";
    if (result.server_side) {
        const auto& s = result.server_lateness;
        std::cout << "server send lateness (health report, due to sent): " << s.steps << " steps, p50 "
                  << micros(s.p50_us) << ", p99 " << micros(s.p99_us) << ", p99.9 " << micros(s.p999_us)
                  << " (each at most 6.25% high), max since start " << micros(s.max_us) << "\n";
        std::cout << "server: " << run.write_jobs << " write jobs in " << run.transactions << " transactions, "
                  << result.server_failed_writes << " failed writes, " << result.server_rejected_messages
                  << " rejected messages\n";
    } else {
        std::cout << "server: not read (its health report needs a researcher: --researcher NAME with the password "
                     "in CLICKER_RESEARCHER_PASSWORD)\n";
    }
    std::cout << "failures:";
    if (load.failures.empty()) {
        std::cout << " none";
    }
    for (const auto& [kind, n] : load.failures) {
        std::cout << " " << kind << "=" << n;
    }
    std::cout << "\n";
    for (const auto& p : run.problems) {
        std::cout << "problem: " << p << "\n";
    }
    return run.problems.empty() && load.failures.empty() ? 0 : 1;
}

int run_simulate(const cli::ParsedArgs& args)
{
    simulate::SimulationConfig config;
    config.trainers = simulate::default_trainers();
    config.study_dir = args.get_or("study", "studies/need-for-speed");
    config.db_file = args.get_or("db", "data/simulated.sqlite");
    const auto participants = whole_number<int>(args.get_or("participants", "100"), 1, 1'000'000);
    if (!participants) {
        std::cerr << "clicker simulate: --participants must be a whole number from 1 to 1000000\n";
        return 2;
    }
    config.participants = *participants;
    const auto seed = whole_number<std::uint64_t>(args.get_or("seed", "1"), 0, std::numeric_limits<std::uint64_t>::max());
    if (!seed) {
        std::cerr << "clicker simulate: --seed must be a whole number\n";
        return 2;
    }
    config.seed = *seed;
    if (!args.has("connect") && args.get_or("speed", "virtual") != "virtual") {
        std::cerr << "clicker simulate: --speed: only \"virtual\" runs in process; real time needs a running server "
                     "(--connect ws://HOST:PORT)\n";
        return 2;
    }
    if (!args.has("connect") && args.has("rate")) {
        std::cerr << "clicker simulate: --rate needs --connect (in virtual time, arrivals follow arrival_seconds of "
                     "--trainers)\n";
        return 2;
    }
    // The study's own trainers (its simulation.json), unless --trainers names others.
    std::string trainers_from = "the built-in defaults (docs/SIMULATE.md)";
    if (const auto file = args.get("trainers")) {
        if (const std::string error = simulate::apply_trainer_file(*file, config.trainers); !error.empty()) {
            std::cerr << "clicker simulate: --trainers " << error << "\n";
            return 2;
        }
        trainers_from = *file;
    } else {
        bool found = false;
        if (const std::string error = simulate::apply_study_trainers(config.study_dir, config.trainers, found); !error.empty()) {
            std::cerr << "clicker simulate: " << error << "\n";
            return 2;
        }
        if (found) {
            trainers_from = (config.study_dir / "simulation.json").string();
        }
    }
    // Session and flow errors are logged; the summary counts the problems.
    spdlog::set_level(spdlog::level::warn);
    const bool terminal = isatty(STDERR_FILENO) != 0 && !args.has("quiet");
    if (args.has("connect")) {
        return run_connected(args, config, terminal);
    }
    simulate::SimulationResult result;
    try {
        result = simulate::run_simulation(config, terminal ? std::function<void(int, int)>(draw_bar) : nullptr);
    } catch (const std::exception& e) {
        std::cerr << (terminal ? "\n" : "") << "clicker simulate: " << e.what() << "\n";
        return 1;
    }
    if (terminal) {
        std::cerr << "\r\033[K";
    }
    std::cout << "simulated " << config.participants << " participants of " << config.study_dir.string() << " (seed "
              << config.seed << ") in " << result.wall_seconds << " s; virtual time "
              << result.virtual_seconds / 3600.0 << " h\n";
    print_outcomes(result);
    std::cout << "cells (completed + active):";
    for (std::size_t i = 0; i < result.cell_fill.size(); ++i) {
        std::cout << " " << i << ":" << result.cell_fill[i];
    }
    std::cout << "\n";
    print_training(result);
    std::cout << "writes: " << result.write_jobs << " jobs in " << result.transactions << " transactions\n";
    std::cout << "trainers: " << trainers_from << "\n";
    std::cout << "database: " << config.db_file.string() << " (clicker export --db " << config.db_file.string()
              << " --out DIR)\n";
    for (const auto& p : result.problems) {
        std::cout << "problem: " << p << "\n";
    }
    if (args.has("table") || args.has("compare-paper")) {
        const study::StudyLoad loaded = study::load_study(config.study_dir, phases::standard_catalog());
        try {
            if (args.has("compare-paper")) {
                // The simulated trainers' statistics beside the paper's (simulation.json "compare").
                if (config.trainers.compare.empty()) {
                    std::cout << "\nno paper numbers to compare with (" << trainers_from << " has no \"compare\")\n";
                } else {
                    std::cout << "\nThe simulated trainers next to the paper's (" << trainers_from << "):\n\n"
                              << simulate::format_comparison(simulate::compare_with_paper(
                                     config.db_file, loaded.study->name, config.trainers.compare));
                }
            }
        }
        catch (const std::exception& e) {
            std::cerr << "clicker simulate: the comparison with the paper: " << e.what() << "\n";
            return 1;
        }
    }
    if (args.has("table")) {
        const study::StudyLoad loaded = study::load_study(config.study_dir, phases::standard_catalog());
        try {
            // Need-for-speed's metrics for Cleanup blocks, a per-learner table for chase and Sokoban blocks.
            const auto cleanup = simulate::metrics_table(config.db_file, *loaded.study);
            if (!cleanup.empty()) {
                std::cout << "\n" << simulate::format_metrics_table(cleanup);
            }
            const auto learners = simulate::learner_table(config.db_file);
            if (!learners.empty()) {
                std::cout << "\n" << simulate::format_learner_table(learners);
            }
        } catch (const std::exception& e) {
            std::cerr << "clicker simulate: the metrics table: " << e.what() << "\n";
            return 1;
        }
    }
    return result.problems.empty() ? 0 : 1;
}

} // namespace

Command simulate_command()
{
    return Command{
        cli::CommandSpec{"simulate",
                         "Run simulated participants through a study in virtual time, through the server's own "
                         "participant API and training sessions, into the database a real study writes; or, with "
                         "--connect, in real time over HTTP and WebSockets against a running clicker serve, as a "
                         "load test (docs/SIMULATE.md).",
                         {
                             {"study", "DIR", "the study folder (default: studies/need-for-speed)"},
                             {"participants", "N", "how many participants (default 100)"},
                             {"seed", "S", "the seed of the simulated participants (default 1)"},
                             {"db", "FILE", "the SQLite file to write (default data/simulated.sqlite; added to if it exists); not with --connect"},
                             {"speed", "MODE", "\"virtual\" (the default; --connect runs in real time)"},
                             {"connect", "ws://HOST:PORT", "run in real time against clicker serve at HOST:PORT (its database, its study: give --study the same folder)"},
                             {"rate", "P", "with --connect: participants arriving per second, Poisson (default 1 / arrival_seconds of the trainers, 0.5)"},
                             {"researcher", "NAME", "with --connect: sign in as this researcher (password in CLICKER_RESEARCHER_PASSWORD) to check the server's study and report its writer and lateness"},
                             {"trainers", "FILE", "a JSON file with the simulated trainers' settings, instead of the study's simulation.json (docs/SIMULATE.md)"},
                             {"compare-paper", "", "after the run, print the simulated trainers' statistics next to the paper's (the study's simulation.json \"compare\"); not with --connect"},
                             {"table", "", "also print the metrics per condition and environment (Cleanup blocks) and per learner (chase, Sokoban); not with --connect"},
                             {"quiet", "", "no progress bar"},
                         },
                         {},
                         {}},
        run_simulate};
}

} // namespace clicker::app
