// `clicker replay-burlap [--priors log|language] --out DIR SESSION_DIR...`:
// replays July-2015 goal-directed SABL session logs with the emulated 2015
// BURLAP planner, writes the beliefs the agent would have logged, and
// reports how many episodes reproduce the logged ones. With
// `--priors language` each fresh episode's task prior is predicted by our
// command-language model trained along the session (learner/language)
// instead of being read from the log, and the report says how close the
// predicted priors are to the logged ones. The logic is in learner/replay;
// this file only maps arguments, files and exit codes.
#include "server/app/commands.hpp"
#include "server/app/folder_name.hpp"

#include "learner/replay/session_replay.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace clicker::app {

namespace {

namespace fs = std::filesystem;
namespace replay = clicker::learner::replay;

constexpr double tolerance = 1e-9;

int replay_usage_error(const std::string& message)
{
    std::cerr << "clicker replay-burlap: " << message << "\n";
    return 2;
}

int run_replay_burlap(const cli::ParsedArgs& args)
{
    const auto out = args.get("out");
    if (!out) {
        return replay_usage_error("--out DIR is required (see 'clicker replay-burlap --help')");
    }
    if (args.positionals().empty()) {
        return replay_usage_error("give at least one SESSION_DIR");
    }
    replay::ReplayOptions options;
    options.tolerance = tolerance;
    const std::string priors = args.get("priors").value_or("log");
    if (priors == "language") {
        options.priors = replay::PriorSource::language;
    } else if (priors != "log") {
        return replay_usage_error("--priors takes 'log' or 'language', not '" + priors + "'");
    }

    // Read every session first, so that a bad folder writes nothing.
    struct Session {
        std::string name;
        std::vector<replay::LoggedEpisode> episodes;
    };
    std::vector<Session> sessions;
    for (const std::string& dir : args.positionals()) {
        std::error_code ec;
        if (!fs::is_directory(dir, ec)) {
            return replay_usage_error("'" + dir + "' is not a readable folder");
        }
        try {
            sessions.push_back(Session{folder_name(dir), replay::read_session(dir)});
        } catch (const std::exception& e) {
            return replay_usage_error("'" + dir + "': " + e.what());
        }
    }

    std::size_t episodes = 0;
    std::size_t reproduced = 0;
    double worst = 0.0;
    std::size_t predicted = 0;     // fresh episodes whose prior the language model computed
    std::size_t close_priors = 0;  // ... with largest per-task difference <= 0.01
    double prior_mean_abs = 0.0;   // sum over them of the mean per-task |difference|
    double prior_worst = 0.0;
    for (const Session& s : sessions) {
        try {
            const std::vector<replay::EpisodeReplay> replays = replay::replay_session(s.episodes, options);
            replay::write_replay(fs::path(*out) / s.name, replays);
            for (std::size_t e = 0; e < replays.size(); ++e) {
                const replay::EpisodeReplay& r = replays[e];
                ++episodes;
                if (r.prior_predicted) {
                    ++predicted;
                    close_priors += r.prior_max_deviation <= 0.01 ? 1 : 0;
                    prior_mean_abs += r.prior_mean_abs_deviation;
                    prior_worst = std::max(prior_worst, r.prior_max_deviation);
                }
                worst = std::max({worst, r.max_task_deviation, r.max_strategy_deviation});
                if (r.reproduced) {
                    ++reproduced;
                } else {
                    std::cout << s.name << " episode " << e << ": differs from the log from block "
                              << r.first_bad_block.value_or(0) << " on (max deviation tasks "
                              << r.max_task_deviation << ", strategies " << r.max_strategy_deviation << ")\n";
                }
            }
        } catch (const std::exception& e) {
            std::cerr << "clicker replay-burlap: " << s.name << ": " << e.what() << "\n";
            return 1;
        }
    }
    char worst_text[32];
    std::snprintf(worst_text, sizeof worst_text, "%.3g", worst);
    std::cout << "largest deviation from the logged beliefs: " << worst_text << "\n";
    std::cout << "reproduced " << reproduced << " of " << episodes << " episodes within 1e-9\n";
    if (options.priors == replay::PriorSource::language) {
        // The predicted priors are not expected to match to 1e-9 (the 2015
        // code sampled the alignment sum), so only a failure to run is an error.
        char mean_text[32];
        char prior_worst_text[32];
        std::snprintf(mean_text, sizeof mean_text, "%.3g",
                      predicted == 0 ? 0.0 : prior_mean_abs / static_cast<double>(predicted));
        std::snprintf(prior_worst_text, sizeof prior_worst_text, "%.3g", prior_worst);
        std::cout << "language priors: " << predicted << " episodes computed a prior; " << close_priors
                  << " within 0.01 of the logged prior (largest per-task difference); mean absolute difference "
                  << mean_text << "; largest " << prior_worst_text << "\n";
        return 0;
    }
    return reproduced == episodes ? 0 : 1;
}

} // namespace

Command replay_burlap_command()
{
    Command c;
    c.spec.name = "replay-burlap";
    c.spec.summary = "replay 2015 goal-directed SABL study logs with the emulated BURLAP planner";
    c.spec.options = {
        cli::OptionSpec{"out", "DIR",
                        "required: write DIR/<session folder name>/beliefsNNN.tbeliefs and .sbeliefs there", false},
        cli::OptionSpec{"priors", "log|language",
                        "where a fresh episode's task prior comes from: the log's block 0 (default), or our "
                        "language model trained along the session as the 2015 agent's was",
                        false},
    };
    c.spec.positional_name = "SESSION_DIR...";
    c.spec.positional_help = "session folders of the 2015 logs (episodeNNN.episode, commandsNNN.commands, "
                             "beliefsNNN.tbeliefs/.sbeliefs); each is replayed from its first episode";
    c.run = run_replay_burlap;
    return c;
}

} // namespace clicker::app
