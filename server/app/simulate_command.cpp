// clicker simulate: N simulated participants through a study in virtual
// time, through the server's own code (docs/SIMULATE.md), into the same
// database a real study writes.
#include "server/app/commands.hpp"
#include "server/simulate/learner_table.hpp"
#include "server/simulate/metrics_table.hpp"
#include "server/simulate/simulation.hpp"
#include "server/study/study.hpp"

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <charconv>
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

void draw_bar(int done, int total)
{
    constexpr int width = 40;
    const int filled = total > 0 ? done * width / total : width;
    std::cerr << "\r  [" << std::string(static_cast<std::size_t>(filled), '#')
              << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << done << "/" << total
              << " participants" << std::flush;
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
    if (args.get_or("speed", "virtual") != "virtual") {
        std::cerr << "clicker simulate: --speed: only \"virtual\" is available (real time against a running server, "
                     "--connect, is not built yet)\n";
        return 2;
    }
    if (const auto file = args.get("trainers")) {
        std::ifstream in(*file);
        const auto j = nlohmann::json::parse(in, nullptr, false);
        if (!in.good() && !in.eof()) {
            std::cerr << "clicker simulate: cannot read " << *file << "\n";
            return 2;
        }
        const std::string error = j.is_discarded() ? std::string("not valid JSON") : simulate::apply_trainer_json(j, config.trainers);
        if (!error.empty()) {
            std::cerr << "clicker simulate: " << *file << ": " << error << "\n";
            return 2;
        }
    }
    // Session and flow errors are logged; the summary counts the problems.
    spdlog::set_level(spdlog::level::warn);
    const bool terminal = isatty(STDERR_FILENO) != 0 && !args.has("quiet");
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
    std::cout << "outcomes:";
    for (const auto& [status, n] : result.statuses) {
        std::cout << " " << status << "=" << n;
    }
    std::cout << "\ncells (completed + active):";
    for (std::size_t i = 0; i < result.cell_fill.size(); ++i) {
        std::cout << " " << i << ":" << result.cell_fill[i];
    }
    std::cout << "\ntraining: " << result.steps << " steps, " << result.presses << " presses, "
              << result.suggestions << " suggestions, " << result.protocol_errors << " protocol errors"
              << (result.first_protocol_error.empty() ? "" : " (the first: " + result.first_protocol_error + ")") << "\n";
    if (result.practice_inputs > 0) {
        std::cout << "practice: " << result.practice_inputs << " moves and answers\n";
    }
    std::cout << "writes: " << result.write_jobs << " jobs in " << result.transactions << " transactions\n";
    std::cout << "database: " << config.db_file.string() << " (clicker export --db " << config.db_file.string()
              << " --out DIR)\n";
    for (const auto& p : result.problems) {
        std::cout << "problem: " << p << "\n";
    }
    if (args.has("table")) {
        const study::StudyLoad loaded = study::load_study(config.study_dir);
        try {
            // Need-for-speed's metrics for Cleanup blocks, a per-learner table for chase and Sokoban blocks.
            const auto cleanup = simulate::metrics_table(config.db_file, loaded.study->resources.environments);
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
                         "participant API and training sessions, into the database a real study writes "
                         "(docs/SIMULATE.md).",
                         {
                             {"study", "DIR", "the study folder (default: studies/need-for-speed)"},
                             {"participants", "N", "how many participants (default 100)"},
                             {"seed", "S", "the seed of the simulated participants (default 1)"},
                             {"db", "FILE", "the SQLite file to write (default data/simulated.sqlite; added to if it exists)"},
                             {"speed", "MODE", "\"virtual\" (the default and, for now, the only mode)"},
                             {"trainers", "FILE", "a JSON file with the simulated trainers' settings (docs/SIMULATE.md)"},
                             {"table", "", "also print the metrics per condition and environment (Cleanup blocks) and per learner (chase, Sokoban)"},
                             {"quiet", "", "no progress bar"},
                         },
                         {},
                         {}},
        run_simulate};
}

} // namespace clicker::app
